"""Type stubs of the native core module."""

import os
from typing import Any, Callable, Optional, Union

import numpy as np
import numpy.typing as npt

__version__: str

PathLike = Union[str, os.PathLike[str]]

class Error(RuntimeError): ...
class InvalidArgument(ValueError): ...
class ShapeError(InvalidArgument): ...
class ParseError(ValueError): ...
class IoError(OSError): ...
class NumericalError(RuntimeError): ...

def has_openmp() -> bool: ...
def available_threads() -> int: ...
def _raise(kind: str, message: str) -> None: ...

class SplitParams:
    splits: int
    test_size: float
    train_size: float
    seed: int
    def __init__(self, **kwargs: Any) -> None: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def describe() -> list[dict[str, Any]]: ...

def random_splits(n_sequences: int, **kwargs: Any) -> list[tuple[list[int], list[int]]]: ...
def rms_marker_error(
    predicted: npt.ArrayLike, truth: npt.ArrayLike, dims: int, first_frame: int = 0
) -> float: ...

class DtwParams:
    band: float
    open_end: bool
    derivative: bool
    def __init__(self, **kwargs: Any) -> None: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def describe() -> list[dict[str, Any]]: ...

def dtw(x: npt.ArrayLike, y: npt.ArrayLike, **kwargs: Any) -> dict[str, Any]:
    """DTW of x (n × #dims) against y (m × #dims): cost, normalised_cost, path (#steps × 2),
    time_map (n)."""

# --- motion and label files -------------------------------------------------------------------

class Motion:
    """One take of marker motion in mm; ``data`` is #frames × #markers × dims, NaN = gap."""

    fps: float
    marker_names: list[str]
    source: str
    def __init__(
        self,
        data: npt.ArrayLike,
        fps: float = 100.0,
        marker_names: Optional[list[str]] = None,
        source: str = "",
    ) -> None: ...
    @property
    def data(self) -> npt.NDArray[np.float64]:
        """#frames × #markers × dims float64 copy in mm (assign a new array to change it)."""
    @data.setter
    def data(self, value: npt.ArrayLike) -> None: ...
    @property
    def dims(self) -> int: ...
    @property
    def frames(self) -> int: ...
    @property
    def markers(self) -> int: ...
    def gap_count(self) -> int: ...
    def select(self, names: list[str]) -> Motion: ...

def read_motion(path: PathLike) -> Motion:
    """Reads .c3d, .trc or .csv (by extension); IoError (OSError) or ParseError (ValueError)."""

def write_motion(path: PathLike, motion: Motion) -> None:
    """Writes .c3d, .trc or .csv atomically; C3D and TRC need a 3D motion."""

def read_labels(path: PathLike) -> list[tuple[float, float, str]]:
    """(start_s, end_s, label) phones of a .TextGrid or timed .lab file, in time order."""

# --- corpora ------------------------------------------------------------------------------------

class Take:
    id: str
    speaker: str
    sentence_id: str
    sentence_text: str
    emotion: str
    intensity: float
    motion_file: str
    label_file: str
    ground_truth_file: str

class Corpus:
    root: str
    fps: float
    dims: int
    units: str
    takes: list[Take]
    @staticmethod
    def load(dir: PathLike) -> Corpus: ...
    @property
    def marker_names(self) -> list[str]: ...
    @property
    def metadata(self) -> dict[str, Any]: ...
    def take(self, id: str) -> Take: ...
    def path_of(self, file: str) -> str: ...
    def read_motion(self, take: Take) -> Motion: ...
    def pairs(self, from_emotion: str = "neutral", to_emotion: str = "happy") -> list[tuple[Take, Take]]: ...
    def __len__(self) -> int: ...

class SynthParams:
    sentences: int
    speakers: int
    emotions: str
    extra_sentences: int
    extra_emotions: str
    intensity: float
    fps: float
    dims: int
    seed: int
    noise_mm: float
    gap_rate: float
    swaps: bool
    head_motion: float
    spontaneous: float
    format: str
    threads: int
    def __init__(self, **kwargs: Any) -> None: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def describe() -> list[dict[str, Any]]: ...

def synth(out_dir: PathLike, preset: str = "tiny", **kwargs: Any) -> Corpus:
    """Generates a corpus (preset tiny, default or paper; keywords as SynthParams)."""

# --- transfer -----------------------------------------------------------------------------------

class TransferModel:
    def __init__(self, model: str = "iotrbm", **kwargs: Any) -> None: ...
    @staticmethod
    def describe() -> list[dict[str, Any]]: ...
    @property
    def kind(self) -> str: ...
    @property
    def params(self) -> dict[str, Any]: ...
    @property
    def fitted(self) -> bool: ...
    @property
    def pair(self) -> tuple[str, str]: ...
    @property
    def metadata(self) -> dict[str, Any]: ...
    def fit(
        self,
        corpus: Union[Corpus, PathLike],
        pair: tuple[str, str] = ("neutral", "happy"),
        progress: Optional[Callable[[dict[str, Any]], Optional[bool]]] = None,
    ) -> TransferModel: ...
    def transfer(self, motion: Motion, *, keep_head_motion: bool = False, seed: int = 1) -> Motion: ...
    def save(self, path: PathLike) -> None: ...
    def to_json(self) -> str: ...

def load(path: PathLike) -> TransferModel: ...
def evaluate(
    corpus: Union[Corpus, PathLike],
    models: str = "lr,ar,copy_input,zero_velocity",
    pair: tuple[str, str] = ("neutral", "happy"),
    **kwargs: Any,
) -> dict[str, Any]: ...

"""Type stubs of the native core module."""

import os
from typing import Any, Callable, Optional, Sequence, Union, overload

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

def dtw(x: npt.ArrayLike, y: npt.ArrayLike, params: Optional[DtwParams] = None, **kwargs: Any) -> dict[str, Any]:
    """DTW of x (n × #dims) against y (m × #dims): cost, normalised_cost, path (#steps × 2),
    time_map (n). Keywords (band, open_end, derivative) override params."""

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
    def stabilisation_markers(self) -> list[str]: ...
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

# --- preprocessing pieces ----------------------------------------------------------------------

Array = npt.NDArray[np.float64]

class PcaParams:
    n_components: int
    variance_fraction: float
    def __init__(self, **kwargs: Any) -> None: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def describe() -> list[dict[str, Any]]: ...

class Pca:
    """PCA by the eigendecomposition of the sample covariance (components sorted, signed)."""

    def __init__(self, params: Optional[PcaParams] = None, **kwargs: Any) -> None: ...
    def fit(self, X: npt.ArrayLike) -> Pca:
        """Fits on X (#frames × #dims); returns self."""
    def transform(self, X: npt.ArrayLike) -> Array:
        """#frames × #dims → #frames × #components."""
    def inverse_transform(self, Z: npt.ArrayLike) -> Array:
        """#frames × #components → #frames × #dims."""
    @property
    def fitted(self) -> bool: ...
    @property
    def params(self) -> PcaParams: ...
    @property
    def dims(self) -> int: ...
    @property
    def n_components(self) -> int: ...
    @property
    def mean(self) -> Array: ...
    @property
    def components(self) -> Array:
        """#dims × #components, orthonormal columns."""
    @property
    def explained_variance(self) -> Array: ...
    @property
    def total_variance(self) -> float: ...
    @property
    def retained_variance_fraction(self) -> float: ...
    def to_json(self) -> str: ...
    @staticmethod
    def from_json(text: str) -> Pca: ...

class StabiliseParams:
    stabilise_method: str
    reference_frame: int
    missing_pose: str
    def __init__(self, **kwargs: Any) -> None: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def describe() -> list[dict[str, Any]]: ...

class PoseFit:
    linear: Array
    translation: Array
    scale: float

def fit_pose(source: npt.ArrayLike, target: npt.ArrayLike, method: str = "rigid") -> PoseFit:
    """Least-squares target ≈ linear · source + translation (#points × dims each)."""

class HeadPose:
    """A marker at head coordinates y was captured at x = A_t · y + b_t."""

    dims: int
    translation: Array
    scale: Array
    @property
    def method(self) -> str: ...
    @property
    def frames(self) -> int: ...
    @property
    def linear(self) -> Array:
        """#frames × dims × dims: A_t."""
    @property
    def rotation(self) -> Array:
        """#frames × dims × dims: A_t / scale_t."""
    def linear_at(self, t: int) -> Array: ...
    def rotation_at(self, t: int) -> Array: ...

class StabiliseResult:
    clip: Motion
    pose: HeadPose
    residual: Array
    @property
    def interpolated(self) -> list[tuple[int, int]]: ...

class Stabiliser:
    """Head-motion removal against a reference frame of a neutral take."""

    def __init__(
        self,
        stable: list[str],
        upper_lip: list[str] = ...,
        lower_lip: list[str] = ...,
        params: Optional[StabiliseParams] = None,
        **kwargs: Any,
    ) -> None: ...
    def fit(self, neutral: Motion) -> Stabiliser: ...
    def apply(self, take: Motion) -> StabiliseResult: ...
    @property
    def fitted(self) -> bool: ...
    @property
    def params(self) -> StabiliseParams: ...
    @property
    def stable(self) -> list[str]: ...
    @property
    def upper_lip(self) -> list[str]: ...
    @property
    def lower_lip(self) -> list[str]: ...
    @property
    def reference_frame(self) -> int: ...
    @property
    def reference(self) -> Array:
        """#stable × dims."""
    def to_json(self) -> str: ...
    @staticmethod
    def from_json(text: str) -> Stabiliser: ...

def apply_head_motion(stabilised: Motion, pose: HeadPose) -> Motion:
    """x = A_t · y + b_t for every marker of every frame."""

# --- the IOTRBM -----------------------------------------------------------------------------------

Sequences = Union[npt.ArrayLike, Sequence[npt.ArrayLike]]

class IotrbmParams:
    hidden_units: int
    input_order: int
    output_order: int
    def __init__(self, **kwargs: Any) -> None: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def describe() -> list[dict[str, Any]]: ...

class CdParams:
    cd_steps: int
    learning_rate: float
    learning_rate_autoregressive: float
    weight_decay: float
    momentum: float
    momentum_warmup_epochs: int
    batch_size: int
    epochs: int
    history_noise: float
    init_scale: float
    hidden_bias_init: float
    ar_init: bool
    ar_ridge: float
    validation_fraction: float
    patience: int
    validation_steps: int
    divergence_epochs: int
    seed: int
    threads: int
    def __init__(self, **kwargs: Any) -> None: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def describe() -> list[dict[str, Any]]: ...

class GeneratorParams:
    gibbs_steps: int
    init_noise: float
    deterministic: bool
    runs: int
    seed: int
    def __init__(self, **kwargs: Any) -> None: ...
    def to_dict(self) -> dict[str, Any]: ...
    @staticmethod
    def describe() -> list[dict[str, Any]]: ...

class Iotrbm:
    """The IOTRBM; input_dims = 0 is the TRBM. W, C, P, D, Q, c, d are writable views."""

    max_exact_hidden: int
    W: Array
    C: Array
    P: Array
    D: Array
    Q: Array
    c: Array
    d: Array
    def __init__(
        self, input_dims: int, output_dims: int, params: Optional[IotrbmParams] = None, **kwargs: Any
    ) -> None: ...
    @property
    def params(self) -> IotrbmParams: ...
    @property
    def input_dims(self) -> int: ...
    @property
    def output_dims(self) -> int: ...
    @property
    def hidden_units(self) -> int: ...
    @property
    def input_order(self) -> int: ...
    @property
    def output_order(self) -> int: ...
    @property
    def history_dims(self) -> int: ...
    def dynamic_biases(self, X: npt.ArrayLike) -> Array: ...
    def hidden_probabilities(self, O: npt.ArrayLike, dhat: npt.ArrayLike) -> Array: ...
    def output_means(self, H: npt.ArrayLike, chat: npt.ArrayLike) -> Array: ...
    def free_energy(self, O: npt.ArrayLike, X: npt.ArrayLike) -> Array: ...
    def log_likelihood(self, O: npt.ArrayLike, X: npt.ArrayLike) -> Array: ...
    def sample_exact(self, X: npt.ArrayLike, seed: int = 1) -> Array: ...
    def first_non_finite(self) -> Optional[str]: ...
    def to_json(self) -> str: ...
    @staticmethod
    def from_json(text: str) -> Iotrbm: ...
    def copy(self) -> Iotrbm: ...

def history_rows(
    inputs: Optional[Sequences], outputs: Sequences, input_order: int, output_order: int
) -> tuple[Array, Array]:
    """(O, X) of the valid frames: o_t and [o_{t-1} … o_{t-M} | s_t … s_{t-N+1}]."""

class TrainingResult:
    model: Iotrbm
    epochs_run: int
    best_epoch: int
    reconstruction_error: list[float]
    validation_rms: list[float]
    @property
    def stop(self) -> str: ...

class CancelFlag:
    """Stops a CdTrainer.train (from any thread) after its current minibatch."""

    def __init__(self) -> None: ...
    def set(self) -> None: ...
    def is_set(self) -> bool: ...
    def clear(self) -> None: ...

class TrainingCheckpoint:
    epoch: int
    model: Iotrbm
    best_model: Iotrbm
    best_epoch: int
    reconstruction_error: list[float]
    validation_rms: list[float]
    elapsed_seconds: float
    @property
    def params(self) -> CdParams: ...
    def to_json(self) -> str: ...
    @staticmethod
    def from_json(text: str) -> TrainingCheckpoint: ...

class CdTrainer:
    def __init__(
        self, model_params: Optional[IotrbmParams] = None, params: Optional[CdParams] = None, **kwargs: Any
    ) -> None: ...
    @property
    def model_params(self) -> IotrbmParams: ...
    @property
    def params(self) -> CdParams: ...
    def train(
        self,
        inputs: Optional[Sequences],
        outputs: Sequences,
        progress: Optional[Callable[[dict[str, Any]], Optional[bool]]] = None,
        *,
        checkpoint_every: int = 0,
        checkpoint: Optional[Callable[[TrainingCheckpoint], None]] = None,
        resume_from: Optional[TrainingCheckpoint] = None,
        cancel: Optional[CancelFlag] = None,
    ) -> TrainingResult: ...

class GeneratorStream:
    def __init__(
        self,
        model: Iotrbm,
        initial: npt.ArrayLike,
        sequence_id: int = 0,
        params: Optional[GeneratorParams] = None,
        **kwargs: Any,
    ) -> None: ...
    def step(self, input_frame: Optional[npt.ArrayLike] = None) -> Array: ...
    @property
    def time(self) -> int: ...
    @property
    def seed_frames(self) -> int: ...

class Generator:
    def __init__(self, model: Iotrbm, params: Optional[GeneratorParams] = None, **kwargs: Any) -> None: ...
    @property
    def seed_frames(self) -> int: ...
    @property
    def model(self) -> Iotrbm: ...
    @property
    def params(self) -> GeneratorParams: ...
    @overload
    def generate(self, inputs: Array, initial: npt.ArrayLike) -> Array: ...
    @overload
    def generate(self, inputs: Sequence[npt.ArrayLike], initial: Sequence[npt.ArrayLike]) -> list[Array]: ...
    def stream(self, initial: npt.ArrayLike, sequence_id: int = 0) -> GeneratorStream: ...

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
        *,
        cancel: Optional[CancelFlag] = None,
        checkpoint_every: int = 0,
        checkpoint: Optional[PathLike] = None,
        resume_from: Optional[PathLike] = None,
    ) -> TransferModel: ...
    def transfer(
        self, motion: Motion, *, keep_head_motion: bool = False, seed: int = 1, intensity: float = 1.0
    ) -> Motion: ...
    def save(self, path: PathLike) -> None: ...
    def to_json(self) -> str: ...

class ModelBank:
    """One transfer model per target emotion, all from the same emotion, kept as one file."""

    def __init__(self, models: Sequence[TransferModel] = ...) -> None: ...
    @staticmethod
    def load(path: PathLike) -> ModelBank: ...
    def add(self, model: TransferModel) -> None: ...
    @property
    def from_emotion(self) -> str: ...
    @property
    def emotions(self) -> list[str]: ...
    @property
    def models(self) -> list[TransferModel]: ...
    @property
    def metadata(self) -> dict[str, Any]: ...
    @property
    def read_from_model_file(self) -> bool: ...
    def select(self, emotion: str = "") -> TransferModel: ...
    def __getitem__(self, emotion: str) -> TransferModel: ...
    def __contains__(self, emotion: str) -> bool: ...
    def __len__(self) -> int: ...
    def transfer(
        self,
        motion: Motion,
        emotion: str = "",
        *,
        keep_head_motion: bool = False,
        seed: int = 1,
        intensity: float = 1.0,
    ) -> Motion: ...
    def save(self, path: PathLike) -> None: ...
    def to_json(self) -> str: ...

def load(path: PathLike) -> Union[TransferModel, ModelBank]:
    """A TransferModel for a model file, a ModelBank for a bank file."""
def evaluate(
    corpus: Union[Corpus, PathLike],
    models: str = "lr,ar,copy_input,zero_velocity",
    pair: tuple[str, str] = ("neutral", "happy"),
    report: Optional[PathLike] = None,
    **kwargs: Any,
) -> dict[str, Any]: ...

# --- reports --------------------------------------------------------------------------------------

class TransferReport:
    """The HTML preview of one transfer; a notebook displays it inline."""

    @property
    def html(self) -> str: ...
    @property
    def title(self) -> str: ...
    @property
    def details(self) -> dict[str, Any]: ...
    @property
    def input(self) -> Motion: ...
    @property
    def output(self) -> Motion: ...
    @property
    def truth(self) -> Optional[Motion]: ...
    @property
    def frame_error(self) -> Array: ...
    @property
    def overall_error(self) -> float: ...
    def save(self, path: PathLike) -> None: ...
    def _repr_html_(self) -> str: ...

def report(
    model: Union[TransferModel, ModelBank, PathLike],
    input: Union[Motion, PathLike],
    out: Optional[PathLike] = None,
    *,
    labels: Optional[PathLike] = None,
    truth: Optional[Union[Motion, PathLike]] = None,
    truth_labels: Optional[PathLike] = None,
    seed: int = 1,
    intensity: float = 1.0,
    emotion: str = "",
) -> TransferReport:
    """The HTML preview `fetrans report` writes (written to out when given)."""

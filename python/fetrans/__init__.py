"""fetrans: emotional facial expression transfer for marker motion capture.

A thin Python front-end on the fetrans C++ library (the same library as the ``fetrans``
command-line tool): the same parameter names, and the same numbers for the same seed.

Example::

    import fetrans
    corpus = fetrans.synth("corpus", preset="tiny")
    model = fetrans.TransferModel(model="iotrbm", epochs=20).fit(corpus, pair=("neutral", "happy"))
    neutral = fetrans.read_motion("corpus/spk0_sen000_neutral.c3d")   # data: #frames × #markers × 3
    fetrans.write_motion("happy.c3d", model.transfer(neutral))
    model.save("model.json")            # fetrans.load("model.json"); the CLI reads it too
"""

from ._core import (
    Corpus,
    DtwParams,
    Error,
    InvalidArgument,
    IoError,
    Motion,
    NumericalError,
    ParseError,
    ShapeError,
    SplitParams,
    SynthParams,
    Take,
    TransferModel,
    __version__,
    available_threads,
    dtw,
    evaluate,
    has_openmp,
    load,
    random_splits,
    read_labels,
    read_motion,
    rms_marker_error,
    synth,
    write_motion,
)
from ._results import result_rows

__all__ = [
    "Corpus",
    "DtwParams",
    "Error",
    "InvalidArgument",
    "IoError",
    "Motion",
    "NumericalError",
    "ParseError",
    "ShapeError",
    "SplitParams",
    "SynthParams",
    "Take",
    "TransferModel",
    "__version__",
    "available_threads",
    "dtw",
    "evaluate",
    "has_openmp",
    "load",
    "random_splits",
    "read_labels",
    "read_motion",
    "result_rows",
    "rms_marker_error",
    "synth",
    "write_motion",
]

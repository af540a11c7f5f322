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
    fetrans.report(model, neutral, "preview.html")   # the HTML preview; shown inline in a notebook

fetrans.ModelBank holds one model per target emotion (fetrans.load returns one for a bank file);
Iotrbm, CdTrainer, Generator, Pca and Stabiliser are the pieces for a pipeline of your own.
"""

from ._core import (
    CancelFlag,
    CdParams,
    CdTrainer,
    Corpus,
    DtwParams,
    Error,
    Generator,
    GeneratorParams,
    GeneratorStream,
    HeadPose,
    InvalidArgument,
    IoError,
    Iotrbm,
    IotrbmParams,
    ModelBank,
    Motion,
    NumericalError,
    ParseError,
    Pca,
    PcaParams,
    PoseFit,
    ShapeError,
    SplitParams,
    StabiliseParams,
    Stabiliser,
    StabiliseResult,
    SynthParams,
    Take,
    TrainingCheckpoint,
    TrainingResult,
    TransferModel,
    TransferReport,
    apply_head_motion,
    available_threads,
    dtw,
    evaluate,
    fit_pose,
    has_openmp,
    history_rows,
    load,
    random_splits,
    read_labels,
    read_motion,
    report,
    rms_marker_error,
    synth,
    __version__,
    write_motion,
)
from ._results import result_rows

__all__ = [
    "CancelFlag",
    "CdParams",
    "CdTrainer",
    "Corpus",
    "DtwParams",
    "Error",
    "Generator",
    "GeneratorParams",
    "GeneratorStream",
    "HeadPose",
    "InvalidArgument",
    "IoError",
    "Iotrbm",
    "IotrbmParams",
    "ModelBank",
    "Motion",
    "NumericalError",
    "ParseError",
    "Pca",
    "PcaParams",
    "PoseFit",
    "ShapeError",
    "SplitParams",
    "StabiliseParams",
    "Stabiliser",
    "StabiliseResult",
    "SynthParams",
    "Take",
    "TrainingCheckpoint",
    "TrainingResult",
    "TransferModel",
    "TransferReport",
    "apply_head_motion",
    "available_threads",
    "dtw",
    "evaluate",
    "fit_pose",
    "has_openmp",
    "history_rows",
    "load",
    "random_splits",
    "read_labels",
    "read_motion",
    "report",
    "result_rows",
    "rms_marker_error",
    "synth",
    "__version__",
    "write_motion",
]

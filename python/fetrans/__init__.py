"""fetrans: emotional facial expression transfer for marker motion capture.

A thin Python front-end on the fetrans C++ library (the same library as the ``fetrans``
command-line tool): the same parameter names, and the same numbers for the same seed.
"""

from ._core import (
    Error,
    InvalidArgument,
    IoError,
    NumericalError,
    ParseError,
    ShapeError,
    SplitParams,
    __version__,
    available_threads,
    has_openmp,
    random_splits,
    rms_marker_error,
)

__all__ = [
    "Error",
    "InvalidArgument",
    "IoError",
    "NumericalError",
    "ParseError",
    "ShapeError",
    "SplitParams",
    "__version__",
    "available_threads",
    "has_openmp",
    "random_splits",
    "rms_marker_error",
]

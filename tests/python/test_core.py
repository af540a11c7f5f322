"""The package imports, reports its version, and maps library errors to Python exceptions."""

import re
from pathlib import Path

import pytest

import fetrans

ROOT = Path(__file__).resolve().parents[2]


def test_version_matches_the_header():
    header = (ROOT / "include/fetrans/core/version.hpp").read_text()
    expected = re.search(r'#define FETRANS_VERSION_STRING "([^"]+)"', header).group(1)
    assert fetrans.__version__ == expected


def test_threads_reported():
    assert isinstance(fetrans.has_openmp(), bool)
    assert fetrans.available_threads() >= 1


@pytest.mark.parametrize(
    "kind, python_base, message",
    [
        ("InvalidArgument", ValueError, "bad"),
        ("ShapeError", ValueError, "bad"),
        ("ParseError", ValueError, "take.c3d: byte 512: bad"),
        ("IoError", OSError, "/no/such/file: bad"),
        ("NumericalError", RuntimeError, "epoch 3: W: bad"),
        ("Error", RuntimeError, "bad"),
    ],
)
def test_errors_map_to_python_exceptions(kind, python_base, message):
    with pytest.raises(python_base) as info:
        fetrans._core._raise(kind, "bad")
    assert str(info.value) == message
    assert isinstance(info.value, getattr(fetrans, kind))


def test_shape_error_is_an_invalid_argument():
    with pytest.raises(fetrans.InvalidArgument):
        fetrans._core._raise("ShapeError", "x")


def test_every_public_name_has_a_docstring():
    missing = []
    for name in fetrans.__all__:
        obj = getattr(fetrans, name)
        if name == "__version__":
            continue
        if not (obj.__doc__ or "").strip():
            missing.append(name)
        if isinstance(obj, type):
            for attr, value in vars(obj).items():
                documented = isinstance(value, property) or callable(value)
                if not attr.startswith("_") and documented and not (value.__doc__ or "").strip():
                    missing.append(f"{name}.{attr}")
    assert missing == []


def test_every_native_name_has_a_stub():
    import ast

    stub = ast.parse((ROOT / "python/fetrans/_core.pyi").read_text())
    stubbed = {n.name for n in stub.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    stubbed |= {t.id for n in stub.body if isinstance(n, ast.AnnAssign) for t in [n.target]}
    native = {name for name in fetrans.__all__ if getattr(getattr(fetrans, name), "__module__", "") == "fetrans._core"}
    assert native and native - stubbed == set()

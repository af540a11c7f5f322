"""The C3D files fetrans writes, read by independent readers (ezc3d and py-c3d from PyPI).

data/fixtures/io/fetrans_*.c3d are the writer's output for a fixed clip, frozen by
tests/unit/io_golden_test.cpp. These readers are not project requirements: each test is skipped
when its reader is not installed (pip install ezc3d c3d).
"""

from pathlib import Path

import numpy as np
import pytest

FIXTURES = Path(__file__).resolve().parents[2] / "data" / "fixtures" / "io"
LABELS = ["Face:Nose", "Face:LipUpper", "Chin"]
FILES = [("fetrans_float.c3d", 1e-4), ("fetrans_integer.c3d", 0.05)]  # float32; scale 0.1 / 2


def expected_points():
    """#frames x #markers x 3 in mm, NaN where the marker is missing (see io_golden_test.cpp)."""
    p = np.empty((5, 3, 3))
    for t in range(5):
        for m in range(3):
            p[t, m] = [10.0 * m + t, -20.5 + 0.25 * t, 100.0 * (m + 1) - t]
    p[2, 1] = np.nan
    return p


@pytest.mark.parametrize("name, tolerance", FILES)
def test_ezc3d_reads_what_fetrans_writes(name, tolerance):
    ezc3d = pytest.importorskip("ezc3d")
    c = ezc3d.c3d(str(FIXTURES / name))
    assert list(c["parameters"]["POINT"]["LABELS"]["value"]) == LABELS
    assert c["parameters"]["POINT"]["RATE"]["value"][0] == 100
    points = c["data"]["points"][:3].transpose(2, 1, 0)  # frames x markers x xyz
    np.testing.assert_allclose(points, expected_points(), atol=tolerance)


@pytest.mark.parametrize("name, tolerance", FILES)
def test_py_c3d_reads_what_fetrans_writes(name, tolerance):
    c3d = pytest.importorskip("c3d")
    with open(FIXTURES / name, "rb") as handle:
        reader = c3d.Reader(handle)
        assert [label.strip() for label in reader.point_labels] == LABELS
        assert reader.point_rate == 100
        frames = [points for _, points, _ in reader.read_frames()]
    got = np.array([f[:, :3] for f in frames])
    residual = np.array([f[:, 3] for f in frames])
    want = expected_points()
    seen = ~np.isnan(want[:, :, 0])
    np.testing.assert_allclose(got[seen], want[seen], atol=tolerance)
    assert (residual[~seen] == -1).all()  # gaps: a negative 4th word
    np.testing.assert_allclose(residual[seen], 0.5, atol=1e-6)  # residual byte 5 x scale 0.1

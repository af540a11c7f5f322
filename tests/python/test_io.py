"""Motion and label files from Python: NumPy round trips through C3D, TRC and CSV with gaps, and
the library's errors as Python exceptions."""

import pickle

import numpy as np
import pytest

import fetrans

# Tolerances: CSV and TRC print shortest round-trip decimals (exact); C3D stores float32, whose
# relative precision 6e-8 on values up to 300 mm is below 2e-5 mm.
FORMATS = [("csv", 1e-12), ("trc", 1e-9), ("c3d", 2e-5)]


def sample_motion(dims=3, frames=7, markers=4):
    rng = np.random.default_rng(20141)
    data = rng.uniform(-300.0, 300.0, size=(frames, markers, dims))
    data[2, 1, :] = np.nan
    data[5, 3, :] = np.nan
    return fetrans.Motion(data, fps=120.0, marker_names=[f"Face:M{i}" for i in range(markers)])


def test_motion_holds_a_frames_markers_dims_copy():
    m = sample_motion()
    assert (m.frames, m.markers, m.dims, m.fps) == (7, 4, 3, 120.0)
    assert m.data.shape == (7, 4, 3)
    assert m.gap_count() == 2
    a = m.data
    a[0, 0, 0] = 1e6  # a copy: the motion is unchanged
    assert m.data[0, 0, 0] != 1e6
    m.data = a
    assert m.data[0, 0, 0] == 1e6
    assert fetrans.Motion(np.zeros((2, 3, 2))).marker_names == ["M1", "M2", "M3"]


def test_motion_column_layout_matches_the_library():
    # data[t, m, a] is column m * dims + a of the library's matrix: select() keeps the axes together.
    m = sample_motion()
    picked = m.select(["Face:M2", "Face:M0"])
    np.testing.assert_array_equal(picked.data, m.data[:, [2, 0], :])


@pytest.mark.parametrize("ext, tolerance", FORMATS)
def test_round_trip_keeps_values_gaps_names_and_fps(tmp_path, ext, tolerance):
    m = sample_motion()
    path = tmp_path / f"take.{ext}"
    fetrans.write_motion(path, m)
    back = fetrans.read_motion(path)
    assert back.data.shape == m.data.shape
    np.testing.assert_array_equal(np.isnan(back.data), np.isnan(m.data))
    np.testing.assert_allclose(back.data, m.data, atol=tolerance, rtol=0)
    assert back.fps == pytest.approx(120.0, rel=1e-6)
    assert [n.split(":")[-1] for n in back.marker_names] == [f"M{i}" for i in range(4)]
    assert back.source == str(path)


def test_two_dimensional_csv_round_trip(tmp_path):
    m = sample_motion(dims=2)
    fetrans.write_motion(tmp_path / "take.csv", m)
    back = fetrans.read_motion(tmp_path / "take.csv")
    assert back.dims == 2
    np.testing.assert_array_equal(back.data, m.data)  # exact: shortest round-trip decimals


def test_pickled_motion_is_equal():
    m = sample_motion()
    copy = pickle.loads(pickle.dumps(m))
    np.testing.assert_array_equal(copy.data, m.data)
    assert (copy.fps, copy.marker_names) == (m.fps, m.marker_names)


def test_missing_file_is_an_os_error_naming_it(tmp_path):
    path = tmp_path / "absent.c3d"
    with pytest.raises(OSError) as info:
        fetrans.read_motion(path)
    assert isinstance(info.value, fetrans.IoError)
    assert str(path) in str(info.value)


@pytest.mark.parametrize("ext", ["c3d", "trc", "csv"])
def test_corrupt_file_is_a_value_error_naming_it(tmp_path, ext):
    path = tmp_path / f"bad.{ext}"
    path.write_bytes(b"\x01\x02 not a motion file\n1,2\n")
    with pytest.raises(ValueError) as info:
        fetrans.read_motion(path)
    assert str(path) in str(info.value)


def test_unknown_extension_and_bad_shapes_are_value_errors(tmp_path):
    with pytest.raises(ValueError, match=r"\.xyz"):
        fetrans.write_motion(tmp_path / "take.xyz", sample_motion())
    with pytest.raises(fetrans.ShapeError, match="3 dimensions|dimensions"):
        fetrans.Motion(np.zeros((3, 6)))
    with pytest.raises(fetrans.ShapeError, match="must be 2 or 3"):
        fetrans.Motion(np.zeros((3, 2, 4)))
    with pytest.raises(ValueError):  # TRC needs 3D
        fetrans.write_motion(tmp_path / "take.trc", sample_motion(dims=2))


def test_read_labels_of_a_seconds_lab_file(tmp_path):
    path = tmp_path / "take.lab"
    path.write_text("0.00 0.25 sil\n0.25 0.40 HH\n0.40 0.61 AH0\n")
    assert fetrans.read_labels(path) == [(0.0, 0.25, "sil"), (0.25, 0.40, "HH"), (0.40, 0.61, "AH0")]


def test_untimed_lab_file_is_a_value_error(tmp_path):
    path = tmp_path / "take.lab"
    path.write_text("hello world\n")
    with pytest.raises(ValueError) as info:
        fetrans.read_labels(path)
    assert str(path) in str(info.value)

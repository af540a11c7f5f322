"""fetrans.dtw: known answers of the symmetric step pattern, parameters and errors."""

import numpy as np
import pytest

import fetrans


def test_repeated_frame_is_matched_twice_at_no_cost():
    r = fetrans.dtw(np.array([[0.0], [1.0], [2.0]]), np.array([[0.0], [0.0], [1.0], [2.0]]))
    assert r["cost"] == 0.0
    np.testing.assert_array_equal(r["path"], [[0, 0], [0, 1], [1, 2], [2, 3]])
    np.testing.assert_array_equal(r["time_map"], [0.5, 2.0, 3.0])


def test_diagonal_step_costs_twice_the_local_cost():
    # The last step is diagonal onto (2, 3) with c = (2 - 3)² = 1, weight 2; the path covers
    # 3 + 4 frames, so the normalised cost is 2 / 7.
    r = fetrans.dtw(np.array([[0.0], [1.0], [2.0]]), np.array([[0.0], [0.0], [1.0], [3.0]]))
    assert r["cost"] == pytest.approx(2.0, rel=1e-15)
    assert r["normalised_cost"] == pytest.approx(2.0 / 7.0, rel=1e-15)


def test_identical_sequences_align_on_the_diagonal():
    x = np.random.default_rng(7).normal(size=(20, 3))
    r = fetrans.dtw(x, x, band=0.1)
    assert r["cost"] == 0.0
    np.testing.assert_array_equal(r["time_map"], np.arange(20))


def test_bad_inputs_are_value_errors():
    with pytest.raises(ValueError, match="band"):
        fetrans.dtw(np.zeros((3, 2)), np.zeros((3, 2)), band=2.0)
    with pytest.raises(ValueError):
        fetrans.dtw(np.zeros((3, 2)), np.zeros((3, 3)))
    assert fetrans.DtwParams().to_dict() == {"band": 0.0, "open_end": False, "derivative": False}

"""Parameter classes generated from the C++ declarations, and the evaluation helpers."""

import math
import pickle

import numpy as np
import pytest

import fetrans


def test_defaults_and_keywords_use_the_cpp_names():
    p = fetrans.SplitParams()
    assert p.to_dict() == {"splits": 6, "test_size": 0.25, "train_size": 0.0, "seed": 2014}
    q = fetrans.SplitParams(splits=3, seed=9)
    assert (q.splits, q.seed, q.test_size) == (3, 9, 0.25)
    assert repr(q) == "SplitParams(splits=3, test_size=0.25, train_size=0, seed=9)"
    q.test_size = 10
    assert q.test_size == 10.0


def test_describe_lists_defaults_ranges_and_descriptions():
    rows = {row["name"]: row for row in fetrans.SplitParams.describe()}
    assert rows["splits"]["default"] == 6
    assert rows["splits"]["range"] == "[1, 1000]"
    assert "random" in rows["splits"]["description"]


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"splits": 0}, "SplitParams: splits (0) is below its minimum 1"),
        ({"splits": 2.5}, "SplitParams: splits: expected an integer, got 2.5"),
        ({"splits": True}, "SplitParams: splits: expected an integer, got true"),
        ({"split": 2}, "SplitParams: unknown parameter 'split' (known: splits, test_size, train_size, seed)"),
    ],
)
def test_bad_keywords_raise_value_error_with_the_library_message(kwargs, message):
    with pytest.raises(ValueError) as info:
        fetrans.SplitParams(**kwargs)
    assert str(info.value) == message


def test_attribute_assignment_is_validated():
    p = fetrans.SplitParams()
    with pytest.raises(ValueError, match="below its minimum"):
        p.splits = -1
    assert p.splits == 6


def test_pickle_round_trip():
    p = fetrans.SplitParams(splits=4, seed=1)
    assert pickle.loads(pickle.dumps(p)) == p


def test_random_splits_matches_its_params():
    splits = fetrans.random_splits(200, seed=3)
    assert len(splits) == 6
    for train, test in splits:
        assert len(train) == 150 and len(test) == 50
        assert not set(train) & set(test)
    assert fetrans.random_splits(200, seed=3) == splits


def test_rms_marker_error_hand_computed():
    truth = np.zeros((2, 6))
    pred = np.zeros((2, 6))
    pred[0, 0], pred[0, 1], pred[1, 2], pred[1, 5] = 3, 4, 1, -2
    assert fetrans.rms_marker_error(pred, truth, 3) == pytest.approx(math.sqrt(7.5), rel=1e-15)
    assert fetrans.rms_marker_error(pred, truth, 2) == pytest.approx(math.sqrt(5.0), rel=1e-15)
    with pytest.raises(ValueError, match="prediction is 2x6 but truth is 3x6"):
        fetrans.rms_marker_error(pred, np.zeros((3, 6)), 3)

"""fetrans.evaluate on a tiny corpus: the tables' shape, finite numbers, and properties of the
baselines."""

import math

import pytest

import fetrans

MODELS = ["lr", "copy_input", "zero_velocity"]


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    corpus = fetrans.synth(tmp_path_factory.mktemp("corpus") / "tiny", preset="tiny", sentences=4, extra_sentences=0)
    # Small protocol: 2 splits, one noise level on two targets (seconds, not minutes).
    return fetrans.evaluate(corpus.root, models=",".join(MODELS), pair=("neutral", "happy"), n_components=8,
                            splits=2, repeats=1, noise_levels="0.1", noise_targets="input,history")


def numbers(value):
    if isinstance(value, dict):
        for v in value.values():
            yield from numbers(v)
    elif isinstance(value, list):
        for v in value:
            yield from numbers(v)
    elif isinstance(value, (int, float)) and not isinstance(value, bool):
        yield value


def test_tables_have_one_cell_per_condition_model_and_split(results):
    assert results["models"] == MODELS
    assert [c["label"] for c in results["conditions"]] == ["clean", "input σ=0.1", "history σ=0.1"]
    assert len(results["splits"]) == 2
    assert len(results["rms"]) == 3
    for by_model in results["rms"]:
        assert sorted(by_model) == sorted(MODELS)
        for cell in by_model.values():
            assert len(cell["splits"]) == 2
            assert cell["mean_mm"] == pytest.approx(sum(s["rms_mm"] for s in cell["splits"]) / 2, rel=1e-12)
    assert results["pairs"] == 4 and results["pair"] == ["neutral", "happy"]
    assert results["parameters"]["n_components"] == 8


def test_every_number_is_finite_and_errors_positive(results):
    assert all(math.isfinite(x) for x in numbers(results))
    assert all(cell["mean_mm"] > 0 for by_model in results["rms"] for cell in by_model.values())


def test_zero_velocity_ignores_the_input_noise(results):
    clean, input_noise, _ = results["rms"]
    assert input_noise["zero_velocity"]["mean_mm"] == clean["zero_velocity"]["mean_mm"]
    assert input_noise["copy_input"]["mean_mm"] != clean["copy_input"]["mean_mm"]


def test_result_rows_flatten_the_tables(results):
    rows = fetrans.result_rows(results)
    assert len(rows) == 3 * len(MODELS) * 2
    first = rows[0]
    assert (first["condition"], first["model"], first["split"]) == ("clean", "lr", 0)
    assert first["rms_mm"] == results["rms"][0]["lr"]["splits"][0]["rms_mm"]


def test_bad_model_list_is_a_value_error(tmp_path):
    with pytest.raises(ValueError, match="rbm"):
        fetrans.evaluate(tmp_path, models="lr,rbm")
    with pytest.raises(ValueError, match="unknown parameter 'nope'"):
        fetrans.evaluate(tmp_path, nope=1)

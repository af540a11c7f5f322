"""fetrans.evaluate on a tiny corpus: the tables' shape, finite numbers, and properties of the
baselines."""

import math
import os
import re
import subprocess
from pathlib import Path

import pytest

import fetrans

MODELS = ["lr", "copy_input", "zero_velocity"]


# Small protocol: 2 splits, one noise level on two targets (seconds, not minutes).
PROTOCOL = {"n_components": 8, "splits": 2, "repeats": 1, "noise_levels": "0.1", "noise_targets": "input,history"}


@pytest.fixture(scope="module")
def corpus(tmp_path_factory):
    return fetrans.synth(tmp_path_factory.mktemp("corpus") / "tiny", preset="tiny", sentences=4, extra_sentences=0)


@pytest.fixture(scope="module")
def report_file(tmp_path_factory):
    return tmp_path_factory.mktemp("report") / "evaluation.html"


@pytest.fixture(scope="module")
def results(corpus, report_file):
    return fetrans.evaluate(corpus.root, models=",".join(MODELS), pair=("neutral", "happy"), report=report_file,
                            **PROTOCOL)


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


def test_the_html_report_shows_the_tables(results, report_file):
    page = report_file.read_text(encoding="utf-8")
    assert "<h1>fetrans evaluate: neutral -&gt; happy</h1>" in page
    assert all(model in page for model in MODELS)


def test_the_report_is_the_clis_file(corpus, results, report_file, tmp_path):
    cli = os.environ.get("FETRANS_CLI")
    if not cli or not Path(cli).is_file():
        pytest.skip("FETRANS_CLI is not set to the fetrans executable")
    if "--report" not in subprocess.run([cli, "evaluate", "--help"], capture_output=True, text=True).stdout:
        pytest.skip("this fetrans evaluate has no --report")
    args = ["evaluate", "--corpus", corpus.root, "--models", ",".join(MODELS), "--report", str(tmp_path / "cli.html")]
    for name, value in PROTOCOL.items():
        args += ["--" + name.replace("_", "-"), str(value)]
    result = subprocess.run([cli, *args], capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    # Byte for byte, but for the page's fit times (wall-clock seconds differ between any two runs).
    def deterministic(page):
        return re.sub(rb'"fit_seconds":\{[^}]*\}', b'"fit_seconds":{}', page)

    assert deterministic((tmp_path / "cli.html").read_bytes()) == deterministic(report_file.read_bytes())

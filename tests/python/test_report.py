"""fetrans.report: the HTML preview of a transfer, the same file as `fetrans report`, shown inline
in a notebook through _repr_html_."""

import html
import os
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

import fetrans


@pytest.fixture(scope="module")
def corpus(tmp_path_factory):
    return fetrans.synth(tmp_path_factory.mktemp("corpus") / "tiny", preset="tiny", sentences=4, extra_sentences=0)


@pytest.fixture(scope="module")
def model_file(corpus, tmp_path_factory):
    path = tmp_path_factory.mktemp("model") / "lr.json"
    fetrans.TransferModel("lr", n_components=8).fit(corpus).save(path)
    return str(path)


def take(corpus, emotion):
    """The first (neutral, happy) pair's take of `emotion`."""
    neutral, happy = corpus.pairs("neutral", "happy")[0]
    return neutral if emotion == "neutral" else happy


def test_report_with_a_truth_compares_the_output_with_it(corpus, model_file, tmp_path):
    neutral, happy = take(corpus, "neutral"), take(corpus, "happy")
    report = fetrans.report(model_file, corpus.path_of(neutral.motion_file), tmp_path / "page.html",
                            truth=corpus.path_of(happy.motion_file), seed=3)
    assert report.details["model file"] == model_file and report.details["seed"] == 3
    assert report.details["truth alignment"].startswith("dtw")
    frames = report.input.frames
    assert report.output.frames == frames and report.truth.frames == frames
    errors = report.frame_error
    assert errors.shape == (frames,) and np.isfinite(errors).all()
    # overall_error pools every frame and marker; with every marker in every frame (no gaps after
    # the pipeline) that is the RMS of the per-frame errors (the same sums: 1e-12 relative).
    assert report.overall_error == pytest.approx(np.sqrt(np.mean(errors**2)), rel=1e-12)
    assert (tmp_path / "page.html").read_text(encoding="utf-8") == report.html
    assert report.html.lstrip().lower().startswith("<!doctype html")


def test_report_of_a_fitted_model_needs_no_file(corpus, model_file, tmp_path):
    neutral = corpus.read_motion(take(corpus, "neutral"))
    report = fetrans.report(fetrans.load(model_file), neutral)
    assert "model file" not in report.details and report.truth is None
    # Without a truth the curve is how far the transfer moved each frame from the input.
    assert report.overall_error > 0
    report.save(tmp_path / "again.html")
    assert (tmp_path / "again.html").read_text(encoding="utf-8") == report.html


def test_repr_html_embeds_the_page_in_an_iframe(corpus, model_file):
    report = fetrans.report(model_file, corpus.read_motion(take(corpus, "neutral")))
    shown = report._repr_html_()
    match = re.fullmatch(r'<iframe srcdoc="([^"]*)" [^>]*></iframe>', shown, flags=re.S)
    assert match and html.unescape(match.group(1)) == report.html


def test_report_errors(corpus, model_file, tmp_path):
    neutral = corpus.path_of(take(corpus, "neutral").motion_file)
    with pytest.raises(ValueError, match="no model to 'sad'"):
        fetrans.report(model_file, neutral, emotion="sad")
    with pytest.raises(RuntimeError, match="not fitted"):
        fetrans.report(fetrans.TransferModel("lr"), neutral)
    with pytest.raises(OSError):
        fetrans.report(tmp_path / "missing.json", neutral)
    with pytest.raises(OSError):
        fetrans.report(model_file, tmp_path / "missing.c3d")


def test_same_file_as_the_cli(corpus, model_file, tmp_path):
    cli = os.environ.get("FETRANS_CLI")
    if not cli or not Path(cli).is_file():
        pytest.skip("FETRANS_CLI is not set to the fetrans executable")
    neutral, happy = take(corpus, "neutral"), take(corpus, "happy")
    assert neutral.label_file and happy.label_file  # the phones under the curve, and alignment by labels
    paths = {k: corpus.path_of(v) for k, v in [("input", neutral.motion_file), ("labels", neutral.label_file),
                                                ("truth", happy.motion_file), ("truth_labels", happy.label_file)]}
    args = ["--model", model_file, "--seed", "2", "--intensity", "0.7"]
    for key, path in paths.items():
        args += ["--" + key.replace("_", "-"), path]
    result = subprocess.run([cli, "report", *args, "--out", str(tmp_path / "cli.html")],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    report = fetrans.report(model_file, paths["input"], tmp_path / "python.html", labels=paths["labels"],
                            truth=paths["truth"], truth_labels=paths["truth_labels"], seed=2, intensity=0.7)
    assert report.details["truth alignment"] == "labels"
    assert (tmp_path / "python.html").read_bytes() == (tmp_path / "cli.html").read_bytes()

"""TransferModel from Python on a tiny generated corpus: fit, transfer, save/load, pickle, the
parameters, the progress callback, and the GIL released while training."""

import json
import pickle
import threading
import time

import numpy as np
import pytest

import fetrans

FAST = {"n_components": 8, "epochs": 2}  # enough to exercise every step in well under a second


@pytest.fixture(scope="module")
def corpus(tmp_path_factory):
    return fetrans.synth(tmp_path_factory.mktemp("corpus") / "tiny", preset="tiny", sentences=4, extra_sentences=0)


@pytest.fixture(scope="module")
def neutral(corpus):
    return corpus.read_motion(corpus.takes[0])


@pytest.fixture(scope="module")
def iotrbm(corpus):
    return fetrans.TransferModel(model="iotrbm", **FAST).fit(corpus, pair=("neutral", "happy"))


def test_fit_and_transfer_give_a_motion_of_the_take(iotrbm, neutral):
    assert iotrbm.fitted and iotrbm.kind == "iotrbm" and iotrbm.pair == ("neutral", "happy")
    out = iotrbm.transfer(neutral)
    assert out.data.shape == neutral.data.shape
    assert out.marker_names == neutral.marker_names and out.fps == neutral.fps
    assert np.isfinite(out.data).all()
    # The output is a face: within the span of the input's markers (a few hundred mm).
    assert np.nanmax(np.abs(out.data)) < 10 * np.nanmax(np.abs(neutral.data))


def test_metadata_is_plain_data(iotrbm):
    meta = iotrbm.metadata
    assert meta["pairs"] == 4
    assert meta["parameters"]["n_components"] == 8 and meta["parameters"]["epochs"] == 2
    assert meta["skipped"] == []


def test_generation_depends_on_the_seed_only(iotrbm, neutral):
    a = iotrbm.transfer(neutral, seed=7).data
    np.testing.assert_array_equal(a, iotrbm.transfer(neutral, seed=7).data)
    assert not np.array_equal(a, iotrbm.transfer(neutral, seed=8).data)


def test_save_load_gives_the_same_transfer(iotrbm, neutral, tmp_path):
    path = tmp_path / "model.json"
    iotrbm.save(path)
    loaded = fetrans.load(path)
    assert loaded.kind == "iotrbm" and loaded.pair == ("neutral", "happy")
    np.testing.assert_array_equal(loaded.transfer(neutral).data, iotrbm.transfer(neutral).data)
    assert loaded.to_json() == iotrbm.to_json()


def test_pickled_copy_transfers_identically(iotrbm, neutral):
    copy = pickle.loads(pickle.dumps(iotrbm))
    np.testing.assert_array_equal(copy.transfer(neutral, seed=3).data, iotrbm.transfer(neutral, seed=3).data)
    unfitted = pickle.loads(pickle.dumps(fetrans.TransferModel("lr", n_components=5)))
    assert not unfitted.fitted and unfitted.params["n_components"] == 5


def test_baselines_fit_from_a_folder(corpus, neutral):
    for kind in ["lr", "ar", "zero_velocity", "copy_input"]:
        model = fetrans.TransferModel(kind, n_components=8).fit(corpus.root)
        assert model.kind == kind
        assert np.isfinite(model.transfer(neutral).data).all()


def test_parameters_use_the_cli_names():
    model = fetrans.TransferModel("ar", input_order=3, variance_fraction=0.95, align="dtw")
    assert model.params["input_order"] == 3
    assert model.params["variance_fraction"] == 0.95 and model.params["align"] == "dtw"
    names = {row["name"] for row in fetrans.TransferModel.describe()}
    assert {"hidden_units", "epochs", "n_components", "max_gap", "align", "ridge_lambda"} <= names


@pytest.mark.parametrize(
    "args, kwargs, message",
    [
        (("rbm",), {}, "unknown model 'rbm'"),
        (("lr",), {"bogus": 1}, "unknown parameter 'bogus'"),
        (("lr",), {"epochs": 0}, "epochs"),
        (("lr",), {"align": "fourier"}, "align"),
    ],
)
def test_bad_arguments_are_value_errors(args, kwargs, message):
    with pytest.raises(ValueError, match=message):
        fetrans.TransferModel(*args, **kwargs)


def test_unfitted_model_refuses_to_transfer(neutral):
    with pytest.raises(RuntimeError, match="not fitted"):
        fetrans.TransferModel("lr").transfer(neutral)


def test_wrong_pair_is_a_value_error(corpus):
    with pytest.raises(ValueError):
        fetrans.TransferModel("lr").fit(corpus, pair=("neutral", "sad"))


def test_progress_sees_epochs_and_can_stop_or_cancel(corpus):
    seen = []
    fetrans.TransferModel("iotrbm", n_components=8, epochs=3).fit(corpus, progress=seen.append)
    assert [p["epoch"] for p in seen] == [1, 2, 3] and all(p["epochs"] == 3 for p in seen)

    stopped = []
    model = fetrans.TransferModel("iotrbm", n_components=8, epochs=5).fit(
        corpus, progress=lambda p: stopped.append(p) or False)
    assert len(stopped) == 1 and model.fitted  # stopped after the first epoch

    def cancel(p):
        raise KeyboardInterrupt("cancelled by the user")

    model = fetrans.TransferModel("iotrbm", n_components=8, epochs=5)
    with pytest.raises(KeyboardInterrupt, match="cancelled by the user"):
        model.fit(corpus, progress=cancel)
    assert not model.fitted


def test_training_leaves_other_python_threads_running(corpus):
    # The main thread stamps the time (every millisecond) while a worker fits. Were the GIL held
    # during fit, the main thread could run only around the call (a switch interval, 5 ms, at
    # either end), never in the middle half of it; with the GIL released it runs throughout.
    span = {}
    done = threading.Event()
    errors = []

    def work():
        try:
            span["start"] = time.perf_counter()
            fetrans.TransferModel("iotrbm", n_components=8, epochs=4).fit(corpus)
            span["end"] = time.perf_counter()
        except BaseException as e:  # reported by the main thread
            errors.append(e)
        finally:
            done.set()

    worker = threading.Thread(target=work)
    worker.start()
    stamps = [time.perf_counter()]
    while not done.is_set():
        now = time.perf_counter()
        if now - stamps[-1] > 1e-3:
            stamps.append(now)
    worker.join()
    assert not errors
    start, length = span["start"], span["end"] - span["start"]
    assert length > 0.05, "the fit is too short to tell"
    middle = [t for t in stamps if start + 0.25 * length < t < start + 0.75 * length]
    assert len(middle) >= 5


def test_checkpoint_then_resume_gives_the_same_model(corpus, tmp_path):
    params = {"n_components": 8, "epochs": 4, "validation_fraction": 0.0}
    path = tmp_path / "run.checkpoint.json"
    whole = fetrans.TransferModel("iotrbm", **params).fit(corpus, checkpoint_every=3, checkpoint=path)
    assert json.loads(path.read_text())["format"] == "fetrans-transfer-checkpoint"
    # The file holds epoch 3: the resumed fit trains epoch 4 only and ends with the same model.
    resumed = fetrans.TransferModel("iotrbm", **params).fit(corpus, resume_from=path)
    assert resumed.to_json() == whole.to_json()


def test_a_cancel_flag_stops_fitting(corpus):
    flag = fetrans.CancelFlag()
    flag.set()
    model = fetrans.TransferModel("iotrbm", n_components=8, epochs=3).fit(corpus, cancel=flag)
    assert model.fitted and model.metadata["training_stop"] == "cancelled"
    with pytest.raises(ValueError):
        fetrans.TransferModel("lr", n_components=8).fit(corpus, cancel=flag)  # an IOTRBM only

"""fetrans.ModelBank: several models from neutral, one file; fetrans.load returns a bank for a bank
file; transfer(..., emotion=, intensity=); the same numbers as the CLI's bank."""

import os
import pickle
import subprocess
from pathlib import Path

import numpy as np
import pytest

import fetrans

# The CLI and Python run the same library code on the same data: only the order of
# floating-point operations could differ, far below 1e-9 mm.
TOLERANCE_MM = 1e-9


@pytest.fixture(scope="module")
def corpus(tmp_path_factory):
    return fetrans.synth(tmp_path_factory.mktemp("corpus") / "tiny", preset="tiny", sentences=3, extra_sentences=3)


@pytest.fixture(scope="module")
def models(corpus):
    return {e: fetrans.TransferModel("lr", n_components=8).fit(corpus, pair=("neutral", e)) for e in ["happy", "sad"]}


@pytest.fixture(scope="module")
def neutral(corpus):
    return corpus.read_motion(corpus.pairs("neutral", "happy")[0][0])


def test_bank_picks_the_model_of_the_emotion(models, neutral):
    bank = fetrans.ModelBank([models["happy"], models["sad"]])
    assert len(bank) == 2 and bank.emotions == ["happy", "sad"] and bank.from_emotion == "neutral"
    assert "sad" in bank and "angry" not in bank
    assert bank["sad"].pair == ("neutral", "sad") and bank.select("happy").pair == ("neutral", "happy")
    np.testing.assert_array_equal(bank.transfer(neutral, "sad").data, models["sad"].transfer(neutral).data)
    with pytest.raises(ValueError, match="no model to 'angry'"):
        bank.transfer(neutral, "angry")
    with pytest.raises(ValueError, match="has 2 models"):
        bank.select()
    with pytest.raises(KeyError):
        bank["angry"]
    with pytest.raises(ValueError):
        bank.add(models["sad"])  # a second model to sad


def test_intensity_scales_the_change_linearly(models, neutral):
    model = models["happy"]
    none, half, full = (model.transfer(neutral, intensity=a).data for a in (0.0, 0.5, 1.0))
    np.testing.assert_array_equal(full, model.transfer(neutral).data)
    # input + a · (generated − input) per frame: the midpoint to rounding (1e-9 mm).
    np.testing.assert_allclose(half, (none + full) / 2, atol=1e-9, rtol=0)
    assert not np.allclose(none, full)
    with pytest.raises(ValueError, match="intensity"):
        model.transfer(neutral, intensity=3.0)


def test_load_returns_a_bank_for_a_bank_file(models, neutral, tmp_path):
    bank = fetrans.ModelBank(list(models.values()))
    bank.save(tmp_path / "bank.json")
    loaded = fetrans.load(tmp_path / "bank.json")
    assert isinstance(loaded, fetrans.ModelBank) and not loaded.read_from_model_file
    assert loaded.to_json() == bank.to_json()
    np.testing.assert_array_equal(loaded.transfer(neutral, "happy", seed=2).data,
                                  bank.transfer(neutral, "happy", seed=2).data)
    models["sad"].save(tmp_path / "sad.json")
    assert isinstance(fetrans.load(tmp_path / "sad.json"), fetrans.TransferModel)
    single = fetrans.ModelBank.load(tmp_path / "sad.json")
    assert single.read_from_model_file and single.select().pair == ("neutral", "sad")
    copy = pickle.loads(pickle.dumps(bank))
    assert copy.to_json() == bank.to_json()
    assert len(pickle.loads(pickle.dumps(fetrans.ModelBank()))) == 0


def test_same_numbers_as_the_cli_bank(corpus, models, neutral, tmp_path):
    cli = os.environ.get("FETRANS_CLI")
    if not cli or not Path(cli).is_file():
        pytest.skip("FETRANS_CLI is not set to the fetrans executable")

    def run(*args):
        result = subprocess.run([cli, *map(str, args)], capture_output=True, text=True, timeout=120)
        assert result.returncode == 0, result.stderr

    take = corpus.path_of(corpus.pairs("neutral", "happy")[0][0].motion_file)
    run("train", "--corpus", corpus.root, "--model", "lr", "--n-components", 8, "--pair", "neutral,happy,sad",
        "--out", tmp_path / "cli_bank.json")
    run("transfer", "--model", tmp_path / "cli_bank.json", "--emotion", "sad", "--intensity", 0.5,
        "--input", take, "--out", tmp_path / "cli.csv")
    bank = fetrans.load(tmp_path / "cli_bank.json")
    assert isinstance(bank, fetrans.ModelBank) and bank.emotions == ["happy", "sad"]
    python_out = bank.transfer(fetrans.read_motion(take), "sad", intensity=0.5)
    fetrans.write_motion(tmp_path / "python.csv", python_out)
    np.testing.assert_allclose(fetrans.read_motion(tmp_path / "python.csv").data,
                               fetrans.read_motion(tmp_path / "cli.csv").data, atol=TOLERANCE_MM, rtol=0)
    # A bank written by Python is read by the CLI.
    fetrans.ModelBank([models["happy"], models["sad"]]).save(tmp_path / "python_bank.json")
    run("transfer", "--model", tmp_path / "python_bank.json", "--emotion", "happy", "--input", take,
        "--out", tmp_path / "from_python_bank.csv")
    fetrans.write_motion(tmp_path / "python_happy.csv", models["happy"].transfer(fetrans.read_motion(take)))
    np.testing.assert_allclose(fetrans.read_motion(tmp_path / "from_python_bank.csv").data,
                               fetrans.read_motion(tmp_path / "python_happy.csv").data, atol=TOLERANCE_MM, rtol=0)

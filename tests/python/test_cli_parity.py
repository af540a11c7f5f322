"""The same numbers from Python and from the CLI: an lr model trained on the same tiny corpus by
`fetrans train` and by fetrans.TransferModel transfers a take to the same motion.

The CLI executable comes from the FETRANS_CLI environment variable (e.g. build/release/fetrans);
the test is skipped when it is unset or missing.
"""

import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import fetrans

# Both sides run the same library code on the same data; only the order of floating-point
# operations could differ (threads), which stays far below 1e-9 mm.
TOLERANCE_MM = 1e-9


@pytest.fixture(scope="module")
def cli():
    path = os.environ.get("FETRANS_CLI")
    if not path:
        pytest.skip("FETRANS_CLI is not set (point it at the fetrans executable, e.g. build/release/fetrans)")
    if not Path(path).is_file():
        pytest.skip(f"FETRANS_CLI={path} does not exist (build the CLI first)")
    return path


def run(cli, *args):
    result = subprocess.run([cli, *map(str, args)], capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    return result


def test_python_and_cli_transfer_the_same(cli, tmp_path):
    corpus = fetrans.synth(tmp_path / "tiny", preset="tiny", sentences=4, extra_sentences=0)
    take = corpus.path_of(corpus.takes[0].motion_file)

    run(cli, "train", "--corpus", corpus.root, "--model", "lr", "--n-components", 8, "--out", tmp_path / "cli.json")
    run(cli, "transfer", "--model", tmp_path / "cli.json", "--input", take, "--out", tmp_path / "cli.csv")

    model = fetrans.TransferModel(model="lr", n_components=8).fit(corpus.root)
    python_out = model.transfer(fetrans.read_motion(take))
    fetrans.write_motion(tmp_path / "python.csv", python_out)

    cli_out = fetrans.read_motion(tmp_path / "cli.csv")
    python_back = fetrans.read_motion(tmp_path / "python.csv")
    assert cli_out.marker_names == python_back.marker_names
    np.testing.assert_allclose(python_back.data, cli_out.data, atol=TOLERANCE_MM, rtol=0)

    # The CLI's model file, loaded in Python, gives the Python model's output too.
    cli_model = fetrans.load(tmp_path / "cli.json")
    np.testing.assert_allclose(cli_model.transfer(fetrans.read_motion(take)).data, python_out.data,
                               atol=TOLERANCE_MM, rtol=0)

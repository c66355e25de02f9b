"""Shared set-up of the Python module's tests: the module from the build (PYTHONPATH), the `tdbn`
tool to compare against (TDBN_CLI), the source folder (TDBN_SOURCE_DIR) and the CMU data
(TDBN_CMU_DIR) and the Bandai Namco data (TDBN_BANDAI_DIR; missing data skips, or fails with
TDBN_REQUIRE_DATA=1). ctest sets them all."""
import csv
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("TDBN_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
MODELS = SOURCE / "assets" / "models"
FIXTURES = SOURCE / "tests" / "fixtures"


@pytest.fixture(scope="session")
def cli():
    """Runs `tdbn` with the given arguments; returns the completed process (no check)."""
    exe = os.environ.get("TDBN_CLI")
    if not exe:
        pytest.fail("TDBN_CLI is not set (run through ctest)")

    def run(*args):
        return subprocess.run([exe, *map(str, args)], capture_output=True, text=True)

    return run


def data_folder(variable, default, probe, name):
    """The folder `variable` names (else `default`) when it holds `probe`; else a skip, or a failure
    with TDBN_REQUIRE_DATA=1."""
    d = pathlib.Path(os.environ.get(variable, default))
    if not (d / probe).is_file():
        if os.environ.get("TDBN_REQUIRE_DATA") == "1":
            pytest.fail(f"{name} data not found in {d} (TDBN_REQUIRE_DATA=1)")
        pytest.skip(f"{name} data not found in {d}")
    return d


@pytest.fixture(scope="session")
def cmu():
    """The CMU data folder (subject 35 in cmu/35)."""
    return data_folder("TDBN_CMU_DIR", SOURCE.parent / "shared" / "data" / "cmu", "35/35.asf", "CMU")


@pytest.fixture(scope="session")
def bandai():
    """The Bandai Namco data folder (dataset-2 in bandai/dataset-2)."""
    return data_folder("TDBN_BANDAI_DIR", SOURCE.parent / "shared" / "data" / "bandai",
                       "dataset-2/dataset-2_walk_normal_001.bvh", "Bandai")


def read_csv(path):
    """(header, rows of strings)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def cli_error(process):
    """The message `tdbn` printed after 'tdbn: error: '."""
    assert process.returncode == 1, process
    line = process.stderr.strip().splitlines()[-1]
    prefix = "tdbn: error: "
    assert line.startswith(prefix), line
    return line[len(prefix):]

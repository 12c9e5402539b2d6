"""Fixtures of the Python module's tests: the source tree, the `simspace` program (its outputs
are what the module must reproduce) and a flight of it. ctest sets SIMSPACE_SOURCE_DIR,
SIMSPACE_CLI and PYTHONPATH (tests/CMakeLists.txt)."""

import csv
import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("SIMSPACE_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))
SLV3 = SOURCE_DIR / "examples" / "slv3" / "mission.yaml"


@pytest.fixture(scope="session")
def slv3():
    return SLV3


def cli_run(args, out_dir):
    """Runs `simspace run ARGS -q -o OUT_DIR`; returns (summary dict, csv header, csv rows)."""
    cli = os.environ.get("SIMSPACE_CLI")
    if not cli:
        pytest.skip("SIMSPACE_CLI names no simspace program")
    subprocess.run([cli, "run", *map(str, args), "-q", "-o", str(out_dir)], check=True)
    summary = json.loads((out_dir / "summary.json").read_text())
    with open(out_dir / "trajectory.csv", newline="") as f:
        rows = list(csv.reader(f))
    return summary, rows[0], rows[1:]


@pytest.fixture(scope="session")
def cli_slv3_6dof(tmp_path_factory):
    return cli_run([SLV3, "--dof", "6"], tmp_path_factory.mktemp("cli6"))


@pytest.fixture(scope="session")
def cli_slv3_3dof(tmp_path_factory):
    return cli_run([SLV3, "--dof", "3", "--set", "launch.azimuth=140 deg"],
                   tmp_path_factory.mktemp("cli3"))

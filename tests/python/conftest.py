"""Shared fixtures of the Python module's tests: the sptune binary they compare
with, the repository, and small scenarios written to a temporary folder."""

import json
import os
import pathlib
import subprocess

import pytest

import sptune

SOURCE_DIR = pathlib.Path(os.environ.get("SPTUNE_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="session")
def cli():
    """Runs the sptune binary of the same build; returns the completed process."""
    binary = os.environ.get("SPTUNE_CLI", str(SOURCE_DIR / "build" / "release" / "cli" / "sptune"))

    def run(*args, check=True):
        return subprocess.run([binary, "-q", *map(str, args)], capture_output=True, text=True, check=check)

    return run


def write_scenario(folder, name, doc):
    path = pathlib.Path(folder) / name
    path.write_text(json.dumps(doc, indent=2))
    return path


@pytest.fixture
def short_simulation(tmp_path):
    """The default simulation scenario (ch5_fast, 200 kg, task ISMC) cut to 0.3 s, as a file."""
    doc = sptune.Scenario.preset("simulate").to_dict()
    doc["simulation"]["horizon"] = 0.3
    return write_scenario(tmp_path, "short.json", doc)


@pytest.fixture
def small_design(tmp_path):
    """The two-case task-ISMC design cut to 0.2 s, population 8, 2 generations, no refinement."""
    doc = json.loads((SOURCE_DIR / "scenarios" / "examples" / "robust_task_ismc.json").read_text())
    doc["simulation"]["horizon"] = 0.2
    for case in doc["cases"]:
        case.pop("horizon", None)
    doc["design"]["ga"].update({"population": 8, "generations": 2})
    doc["design"]["refine"] = {"enabled": False}
    return write_scenario(tmp_path, "design.json", doc)

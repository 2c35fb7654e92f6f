"""Bad input raises sptune.InputError, a ValueError, with the CLI's message:
the file, the key and what is wrong."""

import json

import numpy as np
import pytest

import sptune


def test_input_error_is_a_value_error():
    assert issubclass(sptune.InputError, ValueError)


def test_a_missing_file_names_it(tmp_path):
    with pytest.raises(sptune.InputError, match="nowhere.json"):
        sptune.Scenario(tmp_path / "nowhere.json")


def test_a_misspelt_key_is_named_with_its_path(cli, short_simulation, tmp_path):
    doc = json.loads(short_simulation.read_text())
    doc["simulation"]["horizn"] = doc["simulation"].pop("horizon")
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(doc))
    with pytest.raises(sptune.InputError) as python_error:
        sptune.Scenario(bad)
    assert '/simulation: unknown key "horizn" (did you mean "horizon"?)' in str(python_error.value)
    command = cli("validate", bad, check=False)
    assert command.returncode == 2
    assert str(python_error.value) in command.stderr  # the same message


def test_an_out_of_range_value_names_the_limit(short_simulation, tmp_path):
    doc = json.loads(short_simulation.read_text())
    doc["simulation"]["sample_period"] = -1
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(doc))
    with pytest.raises(sptune.InputError, match="/simulation/sample_period"):
        sptune.Scenario(bad)


def test_unknown_case_preset_and_missing_design(short_simulation):
    s = sptune.Scenario(short_simulation)
    with pytest.raises(sptune.InputError, match='unknown case "loaded_200k" \\(did you mean "loaded_200kg"'):
        sptune.simulate(s, case="loaded_200k")
    with pytest.raises(sptune.InputError, match="unknown embedded scenario"):
        sptune.Scenario.preset("desing")
    with pytest.raises(sptune.InputError, match='no "design" section'):
        sptune.DesignProblem(s)


def test_a_bad_controller_and_a_badly_shaped_batch(short_simulation, small_design):
    s = sptune.Scenario(short_simulation)
    with pytest.raises(sptune.InputError, match="/params/kp: value -1 out of range"):
        sptune.simulate(s, controller={"type": "task_ismc", "params": {"kp": -1}})
    problem = sptune.DesignProblem(sptune.Scenario(small_design))
    with pytest.raises(sptune.InputError, match=f"one row of {problem.dimension} genes"):
        problem.evaluate(np.zeros((2, problem.dimension + 1)))
    with pytest.raises(sptune.InputError, match="one row of"):
        problem.evaluate(np.float64(1.0))  # a scalar
    with pytest.raises(sptune.InputError, match="one row of"):
        problem.evaluate(np.zeros((1, 1, problem.dimension)))

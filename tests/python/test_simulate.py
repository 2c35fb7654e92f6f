"""A simulation through Python is the CLI's: the same metrics exactly, and a
trace whose arrays are consistent with them."""

import json

import numpy as np
import pytest

import sptune
from conftest import SOURCE_DIR


def test_metrics_equal_those_of_sptune_simulate(cli, short_simulation, tmp_path):
    out = tmp_path / "cli"
    cli("simulate", short_simulation, "--seed", 7, "--out", out)
    record = json.loads((out / "metrics.json").read_text())
    run = sptune.simulate(sptune.Scenario(short_simulation), seed=7)
    (case,) = record["cases"]
    assert run.case == case["name"]
    assert run.case_seed == case["case_seed"]
    assert run.status == case["status"]
    assert run.samples == case["samples"]
    assert run.metrics == case["metrics"]


def test_a_gains_file_drives_the_simulation_as_on_the_command_line(cli, short_simulation, tmp_path):
    gains = str(SOURCE_DIR / "results" / "two-case-design" / "gains.json")
    out = tmp_path / "cli"
    cli("simulate", short_simulation, "-c", gains, "--allow-other-scenario", "--out", out)
    record = json.loads((out / "metrics.json").read_text())
    with pytest.warns(UserWarning, match="designed on"):
        run = sptune.simulate(sptune.Scenario(short_simulation), controller=gains)
    assert run.metrics == record["cases"][0]["metrics"]
    as_dict = json.loads(open(gains).read())["controller"]
    assert sptune.simulate(sptune.Scenario(short_simulation), controller=as_dict).metrics == run.metrics


def test_trace_arrays_are_read_only_views_consistent_with_the_metrics(short_simulation):
    run = sptune.simulate(sptune.Scenario(short_simulation))
    trace = run.trace
    n = run.samples
    assert trace["time"].shape == (n,)
    for key in ("reference", "pose", "leg_forces", "sliding"):
        assert trace[key].shape == (n, 6), key
        assert not trace[key].flags.writeable
        assert not trace[key].flags.owndata  # a view of the recording, not a copy
    assert trace["pose_estimate"] is None  # ideal measurement
    ts = trace["time"][1] - trace["time"][0]
    np.testing.assert_allclose(np.diff(trace["time"]), ts, rtol=1e-9)
    settled = trace["time"] >= sptune.Scenario(short_simulation).to_dict()["simulation"]["metrics"]["settle_time"]
    worst = np.max(np.abs(trace["reference"] - trace["pose"])[settled], axis=0)
    names = ["x", "y", "z", "alpha", "beta", "gamma"]
    np.testing.assert_allclose(worst, [run.metrics["max_abs_error"][k] for k in names], rtol=1e-12)
    assert np.max(np.abs(trace["leg_forces"])) == pytest.approx(run.metrics["effort"]["peak_force"], rel=1e-12)


def test_the_trace_outlives_its_simulation(short_simulation):
    pose = sptune.simulate(sptune.Scenario(short_simulation)).trace["pose"]
    assert np.isfinite(pose).all() and pose.shape[1] == 6


def test_decimation_keeps_every_nth_sample_and_leaves_the_metrics(short_simulation):
    s = sptune.Scenario(short_simulation)
    full, thin = sptune.simulate(s), sptune.simulate(s, decimation=5)
    assert thin.metrics == full.metrics
    np.testing.assert_array_equal(thin.trace["pose"], full.trace["pose"][::5])

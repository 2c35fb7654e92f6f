"""A design run and a verification through Python give what the CLI writes:
the same pareto.json, gains.json and certificate; the same failures,
interval, statistics and per-sample metrics."""

import csv
import json

import numpy as np

import sptune
from conftest import SOURCE_DIR, write_scenario


def test_design_returns_what_sptune_design_writes(cli, small_design, tmp_path):
    out = tmp_path / "run"
    cli("design", small_design, "--seed", 3, "--threads", 2, "--out", out)
    run = sptune.design(sptune.Scenario(small_design), seed=3, threads=1)
    assert run.feasible
    assert run.pareto == json.loads((out / "pareto.json").read_text())
    assert run.gains == json.loads((out / "gains.json").read_text())
    record = json.loads((out / "run.json").read_text())
    certificate = dict(run.fixed_step_certificate)
    expected = dict(record["fixed_step_certificate"])
    certificate.pop("wall_seconds"), expected.pop("wall_seconds")
    assert certificate == expected
    assert run.front_objectives.shape == (len(run.front_genes), 2)
    assert run.out_of_sample == []  # no design samples, no proof
    # The archive: every candidate the GA evaluated, with the values the problem gives it.
    assert len(run.evaluated_genes) == run.evaluations == 8 * 3
    F, G = sptune.DesignProblem(sptune.Scenario(small_design), seed=3).evaluate(run.evaluated_genes)
    assert F.tolist() == run.evaluated_objectives.tolist() and G.tolist() == run.evaluated_constraints.tolist()
    evaluated = {tuple(x) for x in run.evaluated_genes.tolist()}
    assert all(tuple(row["genes"]) in evaluated for row in run.pareto["population"])


def test_a_sampled_design_is_proved_out_of_sample(tmp_path):
    doc = json.loads((SOURCE_DIR / "scenarios" / "examples" / "sampled_task_ismc.json").read_text())
    doc["simulation"]["horizon"] = 0.1
    doc["design"]["ga"].update({"population": 8, "generations": 1})
    doc["design"]["refine"]["enabled"] = False
    doc["design"]["uncertainty"].update({"samples": 2, "verify_samples": 10})
    doc["design"]["constraints"] = [{"type": "max_failure_rate", "limit": 0.5}]
    run = sptune.design(sptune.Scenario(write_scenario(tmp_path, "sampled.json", doc)), certify=False)
    assert run.feasible
    final = run.out_of_sample[0]
    assert final["design"] == "final" and final["samples"] == 10
    assert final["design_samples"] == 2 + 1  # the draws and the lightest-platform corner


def test_verify_returns_what_sptune_verify_writes(cli, tmp_path):
    doc = json.loads((SOURCE_DIR / "scenarios" / "thesis" / "verify_task_ismc.json").read_text())
    doc.setdefault("simulation", {})["horizon"] = 0.2
    for case in doc["cases"]:
        case.pop("horizon", None)
    path = write_scenario(tmp_path, "verify.json", doc)
    out = tmp_path / "verify"
    cli("verify", path, "--samples", 30, "--seed", 4, "--delay", 1, "--no-sensitivity", "--out", out, check=False)
    record = json.loads((out / "verify.json").read_text())
    v = sptune.verify(sptune.Scenario(path), samples=30, seed=4, delay=1)
    assert v.samples == 30
    assert v.failures == record["failure_probability"]["failures"]
    assert list(v.failure_interval) == record["failure_probability"]["interval"]
    assert v.statistics == record["statistics"]
    with open(out / "samples.csv") as f:
        rows = list(csv.DictReader(f))
    expected = np.array([[float(r[k]) if r[k] else np.nan for k in v.metric_names] for r in rows])
    np.testing.assert_array_equal(v.metrics, expected)
    assert v.failed == [r["failed"] == "1" for r in rows]


def test_a_study_returns_the_record_sptune_reproduce_writes(cli, tmp_path):
    cli("reproduce", "ch5-step", "--quick", "--no-plots", "--out", tmp_path / "cli")
    record = sptune.reproduce("ch5-step", tmp_path / "python", quick=True)
    assert record == json.loads((tmp_path / "cli" / "ch5-step" / "study.json").read_text())
    assert json.loads((tmp_path / "python" / "study.json").read_text()) == record
    names = [name for name, _, _ in sptune.studies()]
    assert "ch5-step" in names and "ch6-moga" in names


def test_an_unknown_study_is_an_input_error_with_a_suggestion(tmp_path):
    import pytest

    with pytest.raises(sptune.InputError, match='did you mean "ch5-step"'):
        sptune.reproduce("ch5-stp", tmp_path)

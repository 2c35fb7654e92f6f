"""The design problem through Python is the one `sptune design` optimises: the
same objectives and constraints for the same genes, for any thread count."""

import json

import numpy as np
import pytest

import sptune


def test_evaluate_gives_exactly_the_objectives_of_the_cli_design(cli, small_design, tmp_path):
    out = tmp_path / "run"
    cli("design", small_design, "--seed", 3, "--threads", 2, "--no-certificate", "--out", out)
    pareto = json.loads((out / "pareto.json").read_text())
    problem = sptune.DesignProblem(sptune.Scenario(small_design), seed=3)
    assert problem.gene_names == pareto["gene_names"]
    assert problem.objective_names == pareto["objective_names"]
    assert problem.constraint_names == pareto["constraint_names"]
    X = np.array([row["genes"] for row in pareto["population"]])
    F, G = problem.evaluate(X)
    assert F.shape == (len(X), problem.num_objectives) and G.shape == (len(X), problem.num_constraints)
    assert F.tolist() == [row["objectives"] for row in pareto["population"]]
    assert G.tolist() == [row["constraints"] for row in pareto["population"]]
    f, g = problem.evaluate(X[0])  # one row
    assert f.tolist() == F[0].tolist() and g.tolist() == G[0].tolist()


def test_one_and_two_threads_give_identical_arrays(small_design):
    scenario = sptune.Scenario(small_design)
    one = sptune.DesignProblem(scenario, seed=5, threads=1)
    two = sptune.DesignProblem(scenario, seed=5, threads=2)
    rng = np.random.default_rng(1)
    X = np.exp(rng.uniform(np.log(one.lower), np.log(one.upper), size=(6, one.dimension)))
    F1, G1 = one.evaluate(X)
    F2, G2 = two.evaluate(X)
    assert F1.tobytes() == F2.tobytes() and G1.tobytes() == G2.tobytes()


def test_genes_bounds_and_decoded_parameters(small_design):
    problem = sptune.DesignProblem(sptune.Scenario(small_design))
    assert problem.dimension == len(problem.gene_names) == len(problem.lower) == len(problem.upper)
    assert (problem.lower < problem.upper).all()
    assert set(problem.gene_kinds) <= {"real", "log", "integer"}
    x = np.sqrt(problem.lower * problem.upper)
    params = problem.decode(x)
    for name, value in zip(problem.gene_names, x):
        assert params[name] == pytest.approx(value, rel=1e-15), name
    # The decoded parameters are a controller sptune.simulate runs.
    run = sptune.simulate(sptune.Scenario(small_design), case=sptune.Scenario(small_design).cases[0],
                          controller={"type": problem.controller_type, "params": params})
    assert run.completed


def test_the_default_design_problem_carries_its_design_samples():
    problem = sptune.DesignProblem(sptune.Scenario.preset("design"))
    assert problem.design_samples == 13  # 12 draws and the lightest-platform corner
    assert problem.dimension == 15
    assert problem.constraint_names == ["no_divergence", "max_failure_rate", "max_chattering"]

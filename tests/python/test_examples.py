"""Every example under examples/python runs, on small settings, and prints or
writes what it says."""

import os
import subprocess
import sys

from conftest import SOURCE_DIR

EXAMPLES = SOURCE_DIR / "examples" / "python"


def run(name, *args):
    done = subprocess.run([sys.executable, str(EXAMPLES / name), *map(str, args)], capture_output=True, text=True,
                          env=dict(os.environ), timeout=300)
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_simulate_and_plot(tmp_path):
    out = run("simulate_and_plot.py", tmp_path)
    assert "loaded_200kg: completed" in out
    assert (tmp_path / "trace.png").stat().st_size > 10_000


def test_sweep_gain():
    rows = run("sweep_gain.py", "kd", 0.3).splitlines()[1:]
    assert len(rows) == 5 and all(row.endswith("completed") for row in rows)
    kd = [float(row.split()[0]) for row in rows]
    assert kd == sorted(kd) and kd[-1] / kd[0] == 16


def test_optuna_drives_the_design_problem(small_design):
    out = run("optuna_design.py", small_design, 16, 8)
    assert "16 trials" in out
    assert "worst rms_error[x,y,z] = " in out  # at least one feasible Pareto-optimal design


def test_pareto_front(small_design, tmp_path):
    out = run("pareto_front.py", small_design, 24, tmp_path)
    assert "24 candidates" in out and (tmp_path / "front.png").exists()
    assert "lowest first objective: {" in out


def test_the_race_runs_every_optimiser_and_writes_its_table(small_design, tmp_path):
    import json

    doc = json.loads(small_design.read_text())
    doc["design"]["reference_point"] = [0.01, 1e9]
    small_design.write_text(json.dumps(doc))
    done = subprocess.run([sys.executable, str(SOURCE_DIR / "bench" / "python" / "race.py"), "--scenario",
                           str(small_design), "--budgets", "16,24", "--seeds", "1", "--out", str(tmp_path)],
                          capture_output=True, text=True, env=dict(os.environ), timeout=300)
    assert done.returncode == 0, done.stderr
    summary = (tmp_path / "summary.md").read_text()
    for name in ("sptune NSGA-II", "Optuna NSGA-II", "Optuna TPE", "DEAP NSGA-II"):
        assert name in summary
    assert len((tmp_path / "runs.csv").read_text().splitlines()) == 1 + 4 * 2


def test_the_race_hypervolume_against_known_areas():
    sys.path.insert(0, str(SOURCE_DIR / "bench" / "python"))
    import numpy as np
    from race import hypervolume

    ref = np.array([10.0, 10.0])
    ok = np.zeros((3, 1))
    # (2, 5) and (5, 2) in a 10 x 10 box: 1 - (0.2·0.5 + 0.5·0.2 ... ) computed as the union of two rectangles.
    union = (1 - 0.2) * (1 - 0.5) + (1 - 0.5) * (1 - 0.2) - (1 - 0.5) * (1 - 0.5)
    assert hypervolume([[2, 5], [5, 2], [6, 6]], ok, ref) == union  # (6, 6) is dominated
    assert hypervolume([[2, 5], [5, 2]], [[0], [1]], ref) == (1 - 0.2) * (1 - 0.5)  # the infeasible one left out
    assert hypervolume([[11, 1]], [[0]], ref) == 0.0  # beyond the reference point

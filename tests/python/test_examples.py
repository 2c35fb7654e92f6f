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

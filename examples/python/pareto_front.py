"""Sample a design problem's search space, keep the feasible non-dominated
candidates and plot them: a first look at the trade-off before a design run.

    PYTHONPATH=build/release/python python3 examples/python/pareto_front.py [SCENARIO] [CANDIDATES] [OUT_DIR]
"""

import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import sptune  # noqa: E402


def non_dominated(F):
    keep = []
    for i, f in enumerate(F):
        dominated = np.any(np.all(F <= f, axis=1) & np.any(F < f, axis=1))
        if not dominated:
            keep.append(i)
    return np.array(keep, dtype=int)


def main(path=None, n=60, out=pathlib.Path("runs/python-front")):
    scenario = sptune.Scenario(path) if path else sptune.Scenario.preset("examples/robust_task_ismc")
    problem = sptune.DesignProblem(scenario, seed=1)
    rng = np.random.default_rng(1)
    log = np.array([k == "log" for k in problem.gene_kinds])
    lo = np.where(log, np.log(problem.lower), problem.lower)
    hi = np.where(log, np.log(problem.upper), problem.upper)
    U = rng.uniform(lo, hi, size=(n, problem.dimension))
    X = np.where(log, np.exp(U), U)
    F, G = problem.evaluate(X)
    feasible = np.all(G <= 0, axis=1) & np.all(np.isfinite(F), axis=1)
    front = np.flatnonzero(feasible)[non_dominated(F[feasible])]
    out.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.loglog(F[feasible, 0], F[feasible, 1], ".", color="0.6", label="feasible samples")
    ax.loglog(F[front, 0], F[front, 1], "o", label="non-dominated")
    ax.set_xlabel(problem.objective_names[0])
    ax.set_ylabel(problem.objective_names[1])
    ax.legend()
    fig.savefig(out / "front.png", dpi=100)
    print(f"{n} candidates, {feasible.sum()} feasible, {len(front)} non-dominated; wrote {out / 'front.png'}")
    best = front[np.argmin(F[front, 0])]
    print("lowest first objective:", problem.decode(X[best]))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else None, int(sys.argv[2]) if len(sys.argv) > 2 else 60,
         pathlib.Path(sys.argv[3]) if len(sys.argv) > 3 else pathlib.Path("runs/python-front"))

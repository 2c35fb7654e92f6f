"""Drive sptune's design problem with Optuna's NSGA-II: Optuna proposes the
gains, sptune evaluates each generation as one parallel batch, and the
constraints (g <= 0 feasible) go to Optuna's constrained dominance.

    PYTHONPATH=build/release/python python3 examples/python/optuna_design.py [SCENARIO] [TRIALS] [BATCH]

SCENARIO defaults to the two-case task-ISMC design (scenarios/examples/robust_task_ismc.json).
"""

import sys

import numpy as np
import optuna

import sptune


def optimise(problem, trials, batch, seed=1):
    sampler = optuna.samplers.NSGAIISampler(
        population_size=batch, seed=seed, constraints_func=lambda t: t.user_attrs["constraints"])
    study = optuna.create_study(directions=["minimize"] * problem.num_objectives, sampler=sampler)
    kinds = problem.gene_kinds
    while len(study.trials) < trials:
        asked = [study.ask() for _ in range(min(batch, trials - len(study.trials)))]
        X = np.array([[trial.suggest_int(name, int(np.ceil(lo)), int(np.floor(hi))) if kind == "integer" else
                       trial.suggest_float(name, lo, hi, log=(kind == "log"))
                       for name, lo, hi, kind in zip(problem.gene_names, problem.lower, problem.upper, kinds)]
                      for trial in asked])
        F, G = problem.evaluate(X)  # the whole batch at once, on every core
        for trial, f, g in zip(asked, F, G):
            trial.set_user_attr("constraints", g.tolist())
            study.tell(trial, f.tolist() if np.isfinite(f).all() else None,
                       state=None if np.isfinite(f).all() else optuna.trial.TrialState.FAIL)
    return study


def main(path=None, trials=80, batch=20):
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    scenario = sptune.Scenario(path) if path else sptune.Scenario.preset("examples/robust_task_ismc")
    problem = sptune.DesignProblem(scenario, seed=1)
    study = optimise(problem, trials, batch)
    feasible = [t for t in study.best_trials if max(t.user_attrs["constraints"]) <= 0]
    print(f"{problem!r}: {len(study.trials)} trials, {len(feasible)} feasible Pareto-optimal")
    for t in sorted(feasible, key=lambda t: t.values[0])[:10]:
        print("  " + ", ".join(f"{n} = {v:.4g}" for n, v in zip(problem.objective_names, t.values)))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else None,
         int(sys.argv[2]) if len(sys.argv) > 2 else 80, int(sys.argv[3]) if len(sys.argv) > 3 else 20)

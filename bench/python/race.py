"""sptune's NSGA-II against Optuna (NSGA-II and multi-objective TPE) and DEAP's
NSGA-II on one design problem through the Python module, at equal evaluation
budgets and several seeds: hypervolume of each run's feasible non-dominated
set (one reference point, one hypervolume code, below) and wall time.

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python/race.py \\
        [--scenario FILE] [--budgets 400,1200,2400] [--seeds 5] [--out results/python-peers]

Every optimiser meets the same problem: the scenario's design problem with its
design samples drawn for seed 1; only the optimiser's seed changes. Budgets are
candidate evaluations; populations are the scenario's (40 for the default
design). Every optimiser runs once to the largest budget and is judged at each
budget on everything it evaluated up to it (an archive; sptune's comes from
DesignRun.evaluated_*). sptune's wall time at a smaller budget is its run's,
prorated by evaluations.
Writes OUT/runs.csv (one row per optimiser, seed and budget) and
OUT/summary.md (median and spread per budget, and who wins).
"""

import argparse
import csv
import io
import json
import math
import pathlib
import statistics
import time

import numpy as np

import sptune

OPTIMISERS = ["sptune NSGA-II", "Optuna NSGA-II", "Optuna TPE", "DEAP NSGA-II"]


# --- the one hypervolume code: exact in two objectives --------------------------------------
def hypervolume(F, G, reference):
    """Area dominated by the feasible points of F (n, 2) within `reference`, objectives
    divided by the reference (so the box is the unit square)."""
    F, G = np.asarray(F, float), np.asarray(G, float)
    keep = np.all(G <= 0, axis=1) & np.all(np.isfinite(F), axis=1) & np.all(F < reference, axis=1)
    P = F[keep] / reference
    if len(P) == 0:
        return 0.0
    P = P[np.argsort(P[:, 0])]
    # The staircase of points each better in the second objective than all to its left.
    stairs = []
    best_second = 1.0
    for a, b in P:
        if b < best_second:
            stairs.append((a, b))
            best_second = b
    area = 0.0
    for i, (a, b) in enumerate(stairs):
        right = stairs[i + 1][0] if i + 1 < len(stairs) else 1.0
        area += (right - a) * (1.0 - b)
    return area


# --- sptune -----------------------------------------------------------------------------------
def run_sptune(doc, budgets, seed):
    population = doc["design"]["ga"]["population"]
    d = json.loads(json.dumps(doc))
    d["design"]["ga"]["generations"] = max(1, -(-max(budgets) // population) - 1)  # the initial population counts
    d["design"]["refine"] = {"enabled": False}
    start = time.perf_counter()
    run = sptune.design(sptune.Scenario.from_dict(d, source="race"), seed=1, ga_seed=seed, certify=False, prove=False)
    wall = time.perf_counter() - start
    F, G = run.evaluated_objectives, run.evaluated_constraints
    # Wall time at a smaller budget: the run's, prorated by evaluations.
    return {b: (F[:b], G[:b], wall * min(b, len(F)) / len(F), min(b, len(F))) for b in budgets}


# --- Optuna -----------------------------------------------------------------------------------
def suggest(trial, problem):
    x = []
    for name, lo, hi, kind in zip(problem.gene_names, problem.lower, problem.upper, problem.gene_kinds):
        if kind == "integer":
            x.append(trial.suggest_int(name, int(math.ceil(lo)), int(math.floor(hi))))
        else:
            x.append(trial.suggest_float(name, lo, hi, log=(kind == "log")))
    return x


def run_optuna(problem, sampler, budgets, batch):
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    study = optuna.create_study(directions=["minimize"] * problem.num_objectives, sampler=sampler)
    Fs, Gs, out, start = [], [], {}, time.perf_counter()
    while len(Fs) < max(budgets):
        trials = [study.ask() for _ in range(min(batch, max(budgets) - len(Fs)))]
        F, G = problem.evaluate(np.array([suggest(t, problem) for t in trials]))
        for t, f, g in zip(trials, F, G):
            t.set_user_attr("constraints", g.tolist())
            ok = bool(np.isfinite(f).all())
            study.tell(t, f.tolist() if ok else None, state=None if ok else optuna.trial.TrialState.FAIL)
        Fs.extend(F.tolist()), Gs.extend(G.tolist())
        for b in budgets:
            if b not in out and len(Fs) >= b:
                out[b] = (np.array(Fs[:b]), np.array(Gs[:b]), time.perf_counter() - start, b)
    return out


# --- DEAP -------------------------------------------------------------------------------------
def run_deap(problem, budgets, population, seed):
    import random

    from deap import base, creator, tools

    rng = random.Random(seed)
    log = np.array([k == "log" for k in problem.gene_kinds])
    lo = np.where(log, np.log(problem.lower), problem.lower)
    hi = np.where(log, np.log(problem.upper), problem.upper)
    decode = lambda u: np.where(log, np.exp(u), u)  # noqa: E731
    if not hasattr(creator, "RaceFitness"):
        creator.create("RaceFitness", base.Fitness, weights=(-1.0,) * problem.num_objectives)
        creator.create("RaceIndividual", list, fitness=creator.RaceFitness)
    make = creator.RaceIndividual

    Fs, Gs, out, start = [], [], {}, time.perf_counter()

    def evaluate(pop):
        F, G = problem.evaluate(np.array([decode(np.array(ind)) for ind in pop]))
        for ind, f, g in zip(pop, F, G):
            violation = float(np.sum(np.maximum(g, 0)))
            # Constrained dominance by penalty: an infeasible point lies beyond every feasible one.
            f = f if np.isfinite(f).all() else np.full(len(f), 1e30)
            ind.fitness.values = tuple(f + (1e30 * (1 + violation) if violation > 0 else 0.0))
        Fs.extend(F.tolist()), Gs.extend(G.tolist())
        for b in budgets:
            if b not in out and len(Fs) >= b:
                out[b] = (np.array(Fs[:b]), np.array(Gs[:b]), time.perf_counter() - start, b)

    pop = [make([rng.uniform(a, b) for a, b in zip(lo, hi)]) for _ in range(population)]
    evaluate(pop)
    pop = tools.selNSGA2(pop, population)
    eta, pc, pm = 20.0, 0.9, 1.0 / problem.dimension
    random.seed(seed)  # DEAP's operators draw from the module-level generator
    while len(Fs) < max(budgets):
        offspring = [make(list(ind)) for ind in tools.selTournamentDCD(pop, len(pop))]
        for a, b in zip(offspring[::2], offspring[1::2]):
            if random.random() <= pc:
                tools.cxSimulatedBinaryBounded(a, b, eta, list(lo), list(hi))
            tools.mutPolynomialBounded(a, eta, list(lo), list(hi), pm)
            tools.mutPolynomialBounded(b, eta, list(lo), list(hi), pm)
        offspring = offspring[: max(budgets) - len(Fs)]
        evaluate(offspring)
        pop = tools.selNSGA2(pop + offspring, population)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", help="scenario file (default: the embedded default design)")
    ap.add_argument("--budgets", default="400,1200,2400")
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--out", default="results/python-peers")
    a = ap.parse_args()
    import warnings

    import optuna

    # constraints_func and the multivariate TPE are marked experimental in Optuna 3.1.
    warnings.filterwarnings("ignore", category=optuna.exceptions.ExperimentalWarning)

    scenario = sptune.Scenario(a.scenario) if a.scenario else sptune.Scenario.preset("design")
    doc = scenario.to_dict()
    budgets = sorted(int(b) for b in a.budgets.split(","))
    population = doc["design"]["ga"]["population"]
    reference = np.array(doc["design"].get("reference_point") or [])
    problem = sptune.DesignProblem(scenario, seed=1)
    if reference.size != problem.num_objectives:
        raise SystemExit("race: the design needs a reference_point")
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    constraints = lambda t: t.user_attrs["constraints"]  # noqa: E731
    for seed in range(1, a.seeds + 1):
        runs = {
            "sptune NSGA-II": lambda: run_sptune(doc, budgets, seed),
            "Optuna NSGA-II": lambda: run_optuna(problem, optuna.samplers.NSGAIISampler(
                population_size=population, seed=seed, constraints_func=constraints), budgets, population),
            "Optuna TPE": lambda: run_optuna(problem, optuna.samplers.TPESampler(
                seed=seed, multivariate=True, constraints_func=constraints), budgets, population),
            "DEAP NSGA-II": lambda: run_deap(problem, budgets, population, seed),
        }
        results = {}
        for name in OPTIMISERS:
            start = time.perf_counter()
            results[name] = runs[name]()
            print(f"seed {seed}: {name} done in {time.perf_counter() - start:.0f} s", flush=True)
        for name in OPTIMISERS:
            for b in budgets:
                F, G, wall, evaluations = results[name][b]
                rows.append({"optimiser": name, "seed": seed, "budget": b, "evaluations": evaluations,
                             "hypervolume": hypervolume(F, G, reference), "wall_seconds": wall})
                print(f"seed {seed} budget {b:5d} {name:15s} HV {rows[-1]['hypervolume']:.6f} {wall:7.1f} s",
                      flush=True)
        # After every seed, so a long race that is stopped keeps the seeds it finished.
        write_runs(out, rows)
        write_summary(out, rows, budgets, reference, a, seed)


def write_atomically(path, text):
    """Write `text` beside `path` and rename it over `path`: a stopped race leaves no half file."""
    partial = path.with_name(path.name + ".partial")
    partial.write_text(text, newline="")
    partial.replace(path)


def write_runs(out, rows):
    text = io.StringIO()
    w = csv.DictWriter(text, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
    write_atomically(out / "runs.csv", text.getvalue())


def write_summary(out, rows, budgets, reference, a, seeds_done):
    lines = ["# sptune's NSGA-II against Optuna and DEAP on one design problem", "",
             f"Generated by `bench/python/race.py` (`--budgets {a.budgets} --seeds {a.seeds}`"
             + (f" `--scenario {a.scenario}`" if a.scenario else ", the default design problem") + "). "
             f"Hypervolume of the feasible non-dominated points, objectives divided by the reference point "
             f"{reference.tolist()} (1 = the whole box); median [min, max] over seeds 1-{seeds_done}"
             + (f" (of {a.seeds} asked)" if seeds_done < a.seeds else "") + "; wall time median.", "",
             "| budget | " + " | ".join(OPTIMISERS) + " | best median |", "|---" * (len(OPTIMISERS) + 2) + "|"]
    for b in budgets:
        cells, medians = [], {}
        for name in OPTIMISERS:
            hv = [r["hypervolume"] for r in rows if r["optimiser"] == name and r["budget"] == b]
            wall = [r["wall_seconds"] for r in rows if r["optimiser"] == name and r["budget"] == b]
            medians[name] = statistics.median(hv)
            cells.append(f"{medians[name]:.4f} [{min(hv):.4f}, {max(hv):.4f}], {statistics.median(wall):.0f} s")
        lines.append(f"| {b} | " + " | ".join(cells) + f" | {max(medians, key=medians.get)} |")
    write_atomically(out / "summary.md", "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()

"""The cost of one DesignProblem.evaluate call through the Python module
against the same batch in C++ (bench/design_batch_bench): 40 candidates of the
default design problem on the log diagonal of its search box, 2 threads,
median of 5 calls each, measured in one run. The short variant (20 ms
horizon) shows a fixed per-call cost if there is one.

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python/evaluate_overhead.py build/release/bench/design_batch_bench
"""

import json
import statistics
import subprocess
import sys
import time

import numpy as np

import sptune


def diagonal(problem, n=40):
    t = (np.arange(n) + 0.5) / n
    return np.exp((1 - t)[:, None] * np.log(problem.lower) + t[:, None] * np.log(problem.upper))


def python_ms(horizon, calls):
    doc = sptune.Scenario.preset("design").to_dict()
    if horizon:
        doc["simulation"]["horizon"] = horizon
    problem = sptune.DesignProblem(sptune.Scenario.from_dict(doc, source="<embedded design>"), seed=1, threads=2)
    X = diagonal(problem)
    times = []
    for _ in range(5):
        start = time.perf_counter()
        for _ in range(calls):
            F, _ = problem.evaluate(X)
        times.append((time.perf_counter() - start) / calls * 1e3)
    return statistics.median(times), F[0, 0]


def cpp_ms(binary):
    out = subprocess.run([binary, "--benchmark_format=json"], capture_output=True, text=True, check=True).stdout
    rows = {b["run_name"]: b for b in json.loads(out)["benchmarks"] if b.get("aggregate_name") == "median"}
    return {name.split("/")[0]: (row["real_time"], row["first_objective_of_row_0"]) for name, row in rows.items()}


def main(binary):
    cpp = cpp_ms(binary)
    print("| batch of 40 | C++ (ms, median of 5) | Python (ms) | overhead |")
    print("|---|---|---|---|")
    for name, horizon, calls in (("BM_DefaultDesignBatch40", 0, 1), ("BM_DefaultDesignBatch40Short", 0.02, 20)):
        c, c_f0 = cpp[name]
        p, p_f0 = python_ms(horizon, calls)
        assert c_f0 == p_f0, (name, c_f0, p_f0)  # the same batch on both sides
        label = "default design, 3 s" if not horizon else "default design, 20 ms"
        print(f"| {label} | {c:.2f} | {p:.2f} | {100 * (p - c) / c:+.2f} % |")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "build/release/bench/design_batch_bench")

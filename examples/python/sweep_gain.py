"""Sweep one gain of the two-case task-ISMC design's controller and print how
the RMS error and the chattering follow it, on the loaded case.

    PYTHONPATH=build/release/python python3 examples/python/sweep_gain.py [GAIN] [HORIZON_S]
"""

import sys

import numpy as np

import sptune


def main(gain="kd", horizon=3.0):
    doc = sptune.Scenario.preset("examples/robust_task_ismc").to_dict()
    doc["simulation"]["horizon"] = horizon
    for case in doc["cases"]:
        case.pop("horizon", None)
    scenario = sptune.Scenario.from_dict(doc, source="robust_task_ismc, shortened")
    base = scenario.controller
    case = scenario.cases[-1]
    print(f"{gain:>10}  {'RMS error x (um)':>16}  {'chattering (N/s)':>16}  status")
    for factor in np.geomspace(0.25, 4.0, 5):
        params = dict(base["params"])
        params[gain] = np.multiply(params[gain], factor).tolist()
        run = sptune.simulate(scenario, case=case, controller={"type": base["type"], "params": params})
        value = np.mean(params[gain])
        print(f"{value:10.4g}  {run.metrics['rms_error']['x'] * 1e6:16.4g}  "
              f"{run.metrics['effort']['chattering']:16.4g}  {run.status}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "kd", float(sys.argv[2]) if len(sys.argv) > 2 else 3.0)

"""Simulate the default simulation scenario (ch5_fast with 200 kg, task-space
ISMC) and plot its tracking error and leg forces.

    PYTHONPATH=build/release/python python3 examples/python/simulate_and_plot.py OUT_DIR
"""

import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import sptune  # noqa: E402


def main(out):
    out.mkdir(parents=True, exist_ok=True)
    scenario = sptune.Scenario.preset("simulate")
    run = sptune.simulate(scenario, seed=1)
    trace = run.trace
    error_mm = (trace["reference"][:, :3] - trace["pose"][:, :3]) * 1e3
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
    for i, axis in enumerate("xyz"):
        top.plot(trace["time"], error_mm[:, i], label=axis)
    top.set_ylabel("position error (mm)")
    top.legend()
    bottom.plot(trace["time"], trace["leg_forces"] / 1e3, linewidth=0.8)
    bottom.set_ylabel("leg forces (kN)")
    bottom.set_xlabel("t (s)")
    fig.suptitle(f"{scenario.name}, case {run.case}: {run.status}")
    fig.savefig(out / "trace.png", dpi=100)
    print(f"{run.case}: {run.status}; RMS error x {run.metrics['rms_error']['x'] * 1e6:.3g} um, "
          f"chattering {run.metrics['effort']['chattering']:.3g} N/s; wrote {out / 'trace.png'}")


if __name__ == "__main__":
    main(pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "runs/python-trace"))

#!/usr/bin/env python3
"""sptune beside busy processes: its wall time against its CPU time.

Runs a short `sptune compare-lmi` (LQR, the LMI design through SDPA and
OpenBLAS, two GA runs on sptune's OpenMP team) while BUSY processes spin
(`sh -c 'while :; do :; done'`, bounded by `timeout`), and reports sptune's
wall time and CPU time (user + system of all its threads, from wait4). On a
machine busy with other work sptune should get its share: wall <= LIMIT x CPU.
BLAS threads inside sptune's workers, or workers that spin while they wait,
break that (cli/thread_environment.cpp, docs/user-guide.md, section 8).

usage: thread_sharing.py SPTUNE [--busy 2] [--limit 3] [--give-up 100] [--options "compare-lmi options"]
Exit status 0 when wall <= LIMIT x CPU, 1 otherwise (also when sptune failed
or had to be stopped after GIVE_UP seconds).
"""
import argparse
import os
import shlex
import signal
import subprocess
import sys
import tempfile
import time

# About 4 s of CPU in a Release build: short, but every stage runs
# (LQR, SDPA, the thesis GA rerun, sptune's GA and its refinement).
QUICK = ["--horizon", "2", "--population", "12", "--generations", "6", "--thesis-generations", "6",
         "--refine-evaluations", "10"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sptune")
    ap.add_argument("--busy", type=int, default=2, help="busy processes beside sptune")
    ap.add_argument("--limit", type=float, default=3.0, help="largest wall / CPU accepted")
    ap.add_argument("--give-up", type=float, default=100.0, help="stop sptune after this many seconds")
    ap.add_argument("--options", help="compare-lmi options instead of the quick ones, e.g. \"--horizon 5\"")
    a = ap.parse_args()
    options = shlex.split(a.options) if a.options is not None else QUICK
    load = os.getloadavg()[0]
    bound = str(int(a.give_up) + 30)  # the busy loops end on their own even if this script dies
    # Each loop in a process group of its own with its `timeout`, killed as a group.
    busy = [subprocess.Popen(["timeout", bound, "sh", "-c", "while :; do :; done"], start_new_session=True)
            for _ in range(a.busy)]
    try:
        with tempfile.TemporaryDirectory(prefix="sptune-thread-sharing-") as tmp:
            command = [a.sptune, "-q", "compare-lmi", *options, "--out", os.path.join(tmp, "run")]
            start = time.monotonic()
            child = subprocess.Popen(command, stdout=subprocess.DEVNULL)
            stopped = False
            while True:
                pid, status, usage = os.wait4(child.pid, os.WNOHANG)
                if pid:
                    break
                if time.monotonic() - start > a.give_up and not stopped:
                    child.send_signal(signal.SIGKILL)
                    stopped = True
                time.sleep(0.05)
            wall = time.monotonic() - start
            child.returncode = os.waitstatus_to_exitcode(status)
    finally:
        for b in busy:
            os.killpg(b.pid, signal.SIGKILL)
            b.wait()
    cpu = usage.ru_utime + usage.ru_stime
    env = " ".join(f"{k}={os.environ[k]}" for k in ("OMP_WAIT_POLICY", "GOMP_SPINCOUNT", "OPENBLAS_NUM_THREADS")
                   if k in os.environ)
    print(f"sptune compare-lmi {' '.join(options)}{' with ' + env if env else ''}, beside {a.busy} busy processes "
          f"(load average before: {load:.2f}):")
    ratio = wall / cpu if cpu > 0 else float("inf")
    what = "stopped after" if stopped else "wall"
    print(f"  {what} {wall:.1f} s, CPU {cpu:.1f} s (user {usage.ru_utime:.1f}, system {usage.ru_stime:.1f}), "
          f"wall/CPU {ratio:.2f} (limit {a.limit:g}), exit status {child.returncode}")
    if stopped or child.returncode != 0:
        return 1
    return 0 if ratio <= a.limit else 1


if __name__ == "__main__":
    sys.exit(main())

"""1000 simulations in one process, their traces taken and dropped, keep the
resident memory bounded: neither the recordings nor their arrays leak."""

import json
import os

import sptune


def resident_kib():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") // 1024


def test_a_thousand_simulations_keep_the_memory_bounded(short_simulation, tmp_path):
    doc = json.loads(short_simulation.read_text())
    doc["simulation"]["horizon"] = 0.05
    path = tmp_path / "tiny.json"
    path.write_text(json.dumps(doc))
    scenario = sptune.Scenario(path)

    def run(n):
        for i in range(n):
            trace = sptune.simulate(scenario, seed=i).trace
            assert trace["pose"].shape == (500, 6)  # Ts = 0.1 ms

    run(100)  # allocator and module caches warm
    before = resident_kib()
    run(1000)
    grown = resident_kib() - before
    # One 500-row recording is about 125 KiB: a leak of every trace would add ~120 MiB.
    assert grown < 2048, f"resident memory grew by {grown} KiB over 1000 simulations"

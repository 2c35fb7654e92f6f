#!/usr/bin/env bash
# Re-runs the ch5_fast controller comparison (results/REPRODUCTION.md, section
# "Tables 6.1/6.2"): every thesis controller preset on the no-load and the
# 200 kg + friction + 50 N cases, Ts = 0.1 ms, 5 s, seed 1. Keeps metrics.json.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
sptune="${SPTUNE:-$root/build/release/cli/sptune}"
out="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
for c in task_ismc task_smc pid_table_5_2 pid_table_6_1 pid_ga joint_ismc joint_ismc_loaded; do
  "$sptune" simulate "$root/scenarios/thesis/ch5_fast_cases.json" -c "$root/scenarios/thesis/controllers/$c.json" \
    --out "$tmp/$c" -q
  mkdir -p "$out/$c"
  cp "$tmp/$c/metrics.json" "$out/$c/metrics.json"
done

#!/bin/sh
# The thesis' task-space ISMC gains ((6.59)-(6.62), the scenario's controller)
# against the default design's gains (results/default-design/gains.json) under
# the same 1000 Monte-Carlo samples of scenarios/thesis/verify_task_ismc.json
# at Ts = 1 ms, without and with a one-sample computation delay; then
# summary.md from the four verify.json files. Run from the repository root:
#   results/verify-task-ismc/run.sh [path/to/sptune]
set -e
SPTUNE=${1:-build/release/cli/sptune}
OUT=results/verify-task-ismc
S=scenarios/thesis/verify_task_ismc.json
for delay in 0 1; do
  "$SPTUNE" -q verify "$S" --delay $delay --seed 1 --out "$OUT/thesis-delay$delay"
  "$SPTUNE" -q verify results/default-design/gains.json --scenario "$S" --delay $delay --seed 1 \
    --out "$OUT/design-delay$delay"
done
python3 "$OUT/summarise.py" "$OUT" > "$OUT/summary.md"

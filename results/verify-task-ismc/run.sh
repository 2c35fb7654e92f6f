#!/bin/sh
# Three gain sets of the task-space ISMC under the same 1000 Monte-Carlo
# samples of scenarios/thesis/verify_task_ismc.json at Ts = 1 ms, without and
# with a one-sample computation delay: the thesis gains ((6.59)-(6.62), the
# scenario's controller), the design tuned on two fixed cases
# (results/two-case-design/gains.json) and the default design, tuned over 12
# draws of this uncertainty and its lightest-platform corner with the delay
# (results/default-design/gains.json).
# None of these 1000 samples is among the default design's draws (another
# seed stream). Then summary.md from the six verify.json files. Run from the
# repository root:
#   results/verify-task-ismc/run.sh [path/to/sptune]
set -e
SPTUNE=${1:-build/release/cli/sptune}
OUT=results/verify-task-ismc
S=scenarios/thesis/verify_task_ismc.json
for delay in 0 1; do
  "$SPTUNE" -q verify "$S" --delay $delay --seed 1 --out "$OUT/thesis-delay$delay"
  "$SPTUNE" -q verify results/two-case-design/gains.json --scenario "$S" --delay $delay --seed 1 \
    --out "$OUT/two-case-delay$delay"
  "$SPTUNE" -q verify results/default-design/gains.json --scenario "$S" --delay $delay --seed 1 \
    --out "$OUT/design-delay$delay"
done
python3 "$OUT/summarise.py" "$OUT" > "$OUT/summary.md"

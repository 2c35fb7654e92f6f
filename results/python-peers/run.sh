#!/bin/sh
# sptune's NSGA-II against Optuna's NSGA-II and TPE samplers and DEAP's
# NSGA-II on the default design problem, through the Python module, at equal
# evaluation budgets (default 400, 1200 and 2400 candidates, 5 seeds;
# bench/python/race.py, docs/python.md).
# Writes runs.csv and summary.md beside this script. Run from the repository
# root after the Release build:
#   results/python-peers/run.sh [budgets [seeds]]
set -e
BUDGETS=${1:-400,1200,2400}
PYTHONPATH=build/release/python /usr/bin/python3 bench/python/race.py \
  --budgets "$BUDGETS" --seeds "${2:-5}" --out results/python-peers

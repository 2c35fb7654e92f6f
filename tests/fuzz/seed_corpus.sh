#!/usr/bin/env bash
# Rebuilds the seed part of tests/fuzz/corpus/ from the project's own files:
# scenarios, controller presets, fuzzy systems, networks, checkpoints and
# gains of results/. Inputs found by fuzzing (named crash-*, regression-*)
# are kept. The fk_request and fuzzy_system harnesses read a first byte that
# chooses the method / format, which is prepended here.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
corpus="$root/tests/fuzz/corpus"
cd "$root"
seed() { # harness file [prefix-byte]
  local dir="$corpus/$1" name
  mkdir -p "$dir"
  name="seed-$(echo "$2" | tr '/' '_')"
  if [[ $# -ge 3 ]]; then
    { printf "%s" "$3"; cat "$2"; } > "$dir/${name}-$3"
  else
    cp "$2" "$dir/$name"
  fi
}
for h in scenario controller uncertainty checkpoint model_request fk_request fk_network fuzzy_system runtime_open; do
  mkdir -p "$corpus/$h"
  find "$corpus/$h" -name 'seed-*' -delete
done
for f in scenarios/thesis/*.json scenarios/examples/*.json; do seed scenario "$f"; done
for f in scenarios/thesis/controllers/*.json results/*/gains.json; do seed controller "$f"; done
for f in results/*/checkpoint.json tests/fuzz/seeds/*checkpoint*.json; do seed checkpoint "$f"; done
for f in tests/fuzz/seeds/uncertainty*.json; do seed uncertainty "$f"; done
for f in tests/fuzz/seeds/model*.json; do seed model_request "$f"; done
for f in tests/fuzz/seeds/fk*request*.json; do
  for m in 0 1 2; do seed fk_request "$f" "$m"; done
done
for f in scenarios/thesis/fk/fk_network_25_35.json tests/fuzz/seeds/*network*.json; do seed fk_network "$f"; done
for f in scenarios/thesis/controllers/*.fll; do seed fuzzy_system "$f" 0; done
for f in scenarios/thesis/controllers/*.fis; do seed fuzzy_system "$f" 1; done
for f in results/*/gains.json; do
  for m in 0 1; do seed runtime_open "$f" "$m"; done
done
for f in scenarios/thesis/controllers/*.json; do seed runtime_open "$f" 1; done
seed runtime_open tests/runtime/computed_torque_pd.json 2

#!/usr/bin/env bash
# Runs a copy of tools/quickstart with cmake, ctest, dpkg-query and the sptune
# binary replaced by recorders: `run` must build only the CLI target (tests and
# benchmarks cost minutes the main job does not need), `test` must build all and
# run every suite (release, asan, tsan), printing the wall time of each phase.
# Usage: quickstart_targets_test.sh SOURCE_DIR
set -euo pipefail
source_dir="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/repo/tools" "$work/repo/build/release/cli" "$work/bin"
cp "$source_dir/tools/quickstart" "$source_dir/tools/apt-packages.txt" "$work/repo/tools/"
log="$work/calls.log"
for tool in cmake ctest; do
  printf '#!/bin/sh\necho "%s $*" >> "%s"\n' "$tool" "$log" > "$work/bin/$tool"
done
printf '#!/bin/sh\nprintf "install ok installed"\n' > "$work/bin/dpkg-query"
printf '#!/bin/sh\necho "sptune $*" >> "%s"\n' "$log" > "$work/repo/build/release/cli/sptune"
chmod +x "$work/bin/"* "$work/repo/build/release/cli/sptune"

fail() { echo "FAIL: $*" >&2; echo "calls:" >&2; cat "$log" >&2; exit 1; }

PATH="$work/bin:$PATH" bash "$work/repo/tools/quickstart" run > /dev/null
builds="$(grep '^cmake --build' "$log" || true)"
[[ -n "$builds" ]] || fail "run: no cmake --build"
while read -r line; do
  [[ "$line" == *"--preset release"*"--target sptune sptune_python" ]] ||
    fail "run: builds other than the sptune and sptune_python targets: $line"
done <<< "$builds"
grep -q '^sptune design' "$log" || fail "run: sptune design was not started"

: > "$log"
PATH="$work/bin:$PATH" bash "$work/repo/tools/quickstart" test > /dev/null 2> "$work/stderr"
builds="$(grep '^cmake --build' "$log" || true)"
for preset in release asan tsan; do
  grep -q -- "--preset $preset\b" <<< "$builds" || fail "test: no $preset build"
done
# Release and asan build every target (tests, benchmarks, fuzz harnesses); the tsan preset names its own.
if grep -q -- '--target' <<< "$builds"; then fail "test: must build every target"; fi
tests="$(grep '^ctest' "$log" || true)"
for preset in release asan tsan; do
  grep -q -- "--preset $preset\b" <<< "$tests" || fail "test: ctest --preset $preset did not run"
done
for phase in "build release" "test release" "build asan" "test asan" "build tsan" "test tsan"; do
  grep -Eq "^quickstart: == $phase: [0-9]+ s$" "$work/stderr" || fail "test: no wall time for phase '$phase'"
done
echo "quickstart targets ok"

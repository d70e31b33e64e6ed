#!/usr/bin/env bash
# Sets up, then checks everything docs/reliability.md describes, stopping at the first failure:
#   1. ci       Release, warnings are errors: build, whole test suite
#   2. ci-asan  ASan + UBSan (leaks on), warnings are errors: build, whole test suite
#   3. fuzz     libFuzzer (clang): the three targets for SUSPSIM_FUZZ_SECONDS (60), in parallel
#   4. lint     clang-tidy on the ci build's compile_commands.json, clang-format check (last, so
#               that a formatting slip does not hide a failing test or fuzz run)
# and prints the duration of each stage.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

fuzz_seconds=${SUSPSIM_FUZZ_SECONDS:-60}
durations=()
stage() {  # stage NAME COMMAND...: runs and times one step
  local name=$1 start=$SECONDS
  shift
  echo "==== test.sh: $name"
  "$@"
  durations+=("$(printf '%-22s %4d s' "$name" $((SECONDS - start)))")
}

stage "ci: configure" cmake --preset ci
stage "ci: build" cmake --build --preset ci
stage "ci: tests" ctest --preset ci
stage "ci-asan: configure" cmake --preset ci-asan
stage "ci-asan: build" cmake --build --preset ci-asan
stage "ci-asan: tests" ctest --preset ci-asan
stage "fuzz: configure" cmake --preset fuzz
stage "fuzz: build" cmake --build --preset fuzz
stage "fuzz: run" bash fuzz/run.sh build/fuzz "$fuzz_seconds"
stage "lint" bash scripts/lint.sh build/ci

echo "==== test.sh: all stages passed in $SECONDS s"
printf '  %s\n' "${durations[@]}"

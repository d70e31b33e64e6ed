#!/usr/bin/env bash
# Runs the libFuzzer targets of BUILD_DIR for SECONDS, side by side (three on the 2 cores).
# Usage: fuzz/run.sh [BUILD_DIR] [SECONDS]   (defaults build/fuzz, 60)
# Each target mutates a working corpus BUILD_DIR/corpus/NAME (kept between runs, so repeated
# runs go deeper), seeded read-only from the shipped files; a crash, leak, sanitizer report,
# timeout (> 30 s for one input) or OOM (> 4 GB) writes BUILD_DIR/artifacts/NAME-* and fails.
# Save such an input in tests/fuzz_regressions/ and add it to tests/unit/fuzz_regression_test.cc.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build/fuzz}
seconds=${2:-60}
mkdir -p "$build_dir/artifacts"

run() {  # run NAME DICT SEED_DIR...
  local name=$1 dict=$2
  shift 2
  mkdir -p "$build_dir/corpus/$name"
  local seeds=() dir
  for dir in "$@"; do [ -d "$dir" ] && seeds+=("$dir"); done
  "$build_dir/fuzz/$name" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=4096 \
    -print_final_stats=1 -dict="$dict" \
    -artifact_prefix="$build_dir/artifacts/$name-" \
    "$build_dir/corpus/$name" "${seeds[@]}" > "$build_dir/$name.log" 2>&1
}

run fuzz_scenario fuzz/scenario.dict scenarios tests/scenarios_bad tests/fuzz_regressions/scenario &
scenario_pid=$!
run fuzz_road fuzz/road.dict scenarios/roads tests/fuzz_regressions/road &
road_pid=$!
run fuzz_study fuzz/study.dict studies tests/studies_bad tests/fuzz_regressions/study &
study_pid=$!
status=0
wait $scenario_pid || status=1
wait $road_pid || status=1
wait $study_pid || status=1

for name in fuzz_scenario fuzz_road fuzz_study; do
  log="$build_dir/$name.log"
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  corpus=$(find "$build_dir/corpus/$name" -type f | wc -l)
  echo "fuzz: $name: ${execs:-?} inputs in $seconds s, working corpus $corpus files"
done
if [ $status -ne 0 ]; then
  for name in fuzz_scenario fuzz_road fuzz_study; do
    grep -E 'ERROR|SUMMARY|Test unit written' "$build_dir/$name.log" >&2 || true
  done
  echo "fuzz: a target failed; logs in $build_dir/*.log, inputs in $build_dir/artifacts/" >&2
fi
exit $status

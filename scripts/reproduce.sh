#!/usr/bin/env bash
# Sets up, builds and runs the main job: the reproduction of the seed paper into paper-out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release
cmake --build --preset release --target suspsim_cli   # the CLI only: tests are scripts/test.sh
build/release/suspsim paper --out "${1:-paper-out}"

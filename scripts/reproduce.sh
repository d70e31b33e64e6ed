#!/usr/bin/env bash
# Sets up, builds and runs the main job: the reproduction of the seed paper into paper-out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release
cmake --build --preset release
build/release/suspsim paper --out "${1:-paper-out}"

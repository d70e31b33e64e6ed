#!/usr/bin/env bash
# Static checks: clang-tidy 14 (configuration in .clang-tidy) on every translation unit of
# src/, apps/ and python/src/ of the gcc build's compile_commands.json (headers of
# include/suspsim/ through HeaderFilterRegex), then clang-format 14 --dry-run --Werror
# (.clang-format) on every C++ file of the tree.
# Usage: scripts/lint.sh [BUILD_DIR]   (default build/ci, configured first)
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build/ci}
jobs=${SUSPSIM_LINT_JOBS:-2}
status=0

if [ ! -f "$build_dir/compile_commands.json" ]; then
  echo "lint: $build_dir/compile_commands.json missing; run cmake --preset ci first" >&2
  exit 1
fi

# ---- clang-tidy ---------------------------------------------------------------------------
# gcc-only warning flags would be "unknown warning option" errors under clang, and so would
# pybind11's -fno-fat-lto-objects on the Python module's files ("optimization flag not
# supported"); without the second flag clang-tidy skips those files with an error.
log="$build_dir/clang-tidy.log"
sources="$PWD/(src|apps|python/src)/"
echo "lint: clang-tidy on $(grep -cE "\"file\": *\"$sources" \
  "$build_dir/compile_commands.json") files ($jobs jobs), log in $log"
if run-clang-tidy-14 -p "$build_dir" -j "$jobs" -quiet \
     -extra-arg=-Wno-unknown-warning-option -extra-arg=-Wno-ignored-optimization-argument \
     "$sources" > "$log" 2>&1; then
  echo "lint: clang-tidy clean"
else
  status=1
  # One line per finding, de-duplicated (a header's finding shows up once per includer).
  grep -E '(warning|error): .*\[[a-z0-9.,-]+\]' "$log" | sed 's/\x1b\[[0-9;]*m//g' |
    sort -u >&2 || true
  echo "lint: clang-tidy found problems (full log: $log)" >&2
fi

# ---- clang-format -------------------------------------------------------------------------
if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  mapfile -t files < <(git ls-files --cached --others --exclude-standard -- '*.cc' '*.h')
else
  mapfile -t files < <(find apps bench examples fuzz include python src tests \
                         \( -name '*.cc' -o -name '*.h' \) 2> /dev/null)
fi
existing=()
for f in "${files[@]}"; do [ -f "$f" ] && existing+=("$f"); done
unformatted=()
for f in "${existing[@]}"; do
  clang-format-14 --dry-run --Werror "$f" > /dev/null 2>&1 || unformatted+=("$f")
done
if [ ${#unformatted[@]} -eq 0 ]; then
  echo "lint: clang-format clean (${#existing[@]} files)"
else
  status=1
  printf '  %s\n' "${unformatted[@]}" >&2
  echo "lint: clang-format would change ${#unformatted[@]} of ${#existing[@]} files;" \
       "fix with: clang-format-14 -i FILE..." >&2
fi
exit $status

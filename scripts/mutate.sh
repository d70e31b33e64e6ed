#!/usr/bin/env bash
# Mutation check (docs/reliability.md, "Mutation check"): applies each mistake listed in
# scripts/mutations.txt alone to a scratch copy of the tree, builds it with the ci preset, runs
# the whole test suite and prints a table of which test caught each one. Exit 0 only if every
# mutation was caught; 2 if a mutation no longer applies or the unmutated suite fails.
#   bash scripts/mutate.sh                 all mutations (about 55 min on 2 cores)
#   bash scripts/mutate.sh --list          print them (and check that each still applies)
#   bash scripts/mutate.sh --only ID[,ID]  run some
#   bash scripts/mutate.sh --keep          keep the scratch folder (its path is printed)
# The logic is in scripts/mutations.py.
set -euo pipefail
exec /usr/bin/python3 "$(dirname "$0")/mutations.py" "$@"

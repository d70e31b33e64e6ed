#!/usr/bin/env bash
# Runs a command and checks its exit code and its combined stdout + stderr.
#
#   expect_exit.sh CODE REGEX [REGEX ...] -- COMMAND [ARG ...]
#
# Passes when COMMAND exits with exactly CODE and every REGEX (bash ERE; '.' also matches a
# newline) matches somewhere in the output. A REGEX starting with '!' must NOT match.
# On failure it prints the command, the exit code and the output, and exits 1.
set -u

if [[ $# -lt 3 ]]; then
  echo "usage: expect_exit.sh CODE REGEX [REGEX ...] -- COMMAND [ARG ...]" >&2
  exit 2
fi
expected="$1"
shift
regexes=()
while [[ $# -gt 0 && "$1" != "--" ]]; do
  regexes+=("$1")
  shift
done
if [[ $# -lt 2 || "$1" != "--" ]]; then
  echo "expect_exit.sh: missing '-- COMMAND'" >&2
  exit 2
fi
shift
command=("$@")

output="$("${command[@]}" 2>&1)"
code=$?

fail() {
  echo "FAIL: $1"
  printf 'command:'
  printf ' %q' "${command[@]}"
  printf '\n'
  echo "exit code: ${code} (expected ${expected})"
  echo "----- output -----"
  printf '%s\n' "${output}"
  echo "------------------"
  exit 1
}

[[ "${code}" == "${expected}" ]] || fail "exit code ${code}, expected ${expected}"
for re in "${regexes[@]}"; do
  if [[ "${re}" == '!'* ]]; then
    if [[ "${output}" =~ ${re:1} ]]; then fail "output matches forbidden /${re:1}/"; fi
  else
    if ! [[ "${output}" =~ ${re} ]]; then fail "output does not match /${re}/"; fi
  fi
done
echo "ok: exit ${code}, ${#regexes[@]} pattern(s) matched"
exit 0

#!/usr/bin/env bash
# Fails, naming each, when a test was skipped that tests/allowed-skips.txt does not allow: a skipped
# test is a test that did not run, and CI must not pass without it by accident.
#   tests/check_skips.sh JUNIT.xml   (ctest --output-junit; test.sh writes BUILD/ctest-junit.xml)
# A skip is a ctest test skipped or disabled (a discovered GoogleTest test that called
# GTEST_SKIP(), a DISABLED_ one), named as ctest names it; or, inside a ctest test that runs a
# whole GoogleTest binary (cli, cue_cli), a test that binary skipped or disabled, named
# "CTEST_NAME: Suite.Test". The output must be whole: ctest --test-output-size-passed.
set -euo pipefail
junit=${1:?usage: check_skips.sh JUNIT.xml}
allowed=$(dirname "$0")/allowed-skips.txt
[[ -r $junit ]] || { echo "check_skips: no $junit" >&2; exit 2; }

# ctest writes one attribute list per <testcase> line and escapes '<' inside the output, so each
# line is a test case's start, its skip, or a line of its output.
mapfile -t skipped < <(awk '
  match($0, /<testcase name="[^"]*"/) {
    name = substr($0, RSTART + 16, RLENGTH - 17)
    ran = $0 !~ /status="(notrun|disabled)"/
    if (!ran) print name
    next
  }
  { sub(/^\t*<system-out>/, ""); sub(/<\/system-out>$/, "") }
  ran && /^\[  SKIPPED \] [^ ]+ \([0-9]+ ms\)$/ { print name ": " $4 }
  ran && /^  YOU HAVE [0-9]+ DISABLED TESTS?$/ { print name ": " $3 " disabled" }
' "$junit" | sort -u)

patterns=()
while IFS= read -r line; do
  line=${line%%#*}
  line=${line%"${line##*[![:space:]]}"}
  [[ -n $line ]] && patterns+=("$line")
done <"$allowed"

bad=()
for test in "${skipped[@]}"; do
  [[ -n $test ]] || continue
  ok=0
  for p in "${patterns[@]}"; do
    # shellcheck disable=SC2053  # the pattern is a glob on purpose
    if [[ $test == $p ]]; then ok=1; break; fi
  done
  ((ok)) && echo "check_skips: skipped (allowed): $test" || bad+=("$test")
done
if ((${#bad[@]})); then
  echo "check_skips: skipped and not in tests/allowed-skips.txt ($junit):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "check_skips: $junit: no skip outside tests/allowed-skips.txt"

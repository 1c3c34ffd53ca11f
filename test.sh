#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (GL tests on llvmpipe through EGL; the
# window test under Xvfb).
set -euo pipefail
cd "$(dirname "$0")"
# PREVIS_SANITIZE=address,undefined: the same tests on a sanitizer build (build-sanitize/), every
# report an error (tests/sanitizer-suppressions.txt lists the leaks of libraries not ours).
./setup.sh
if [[ -n "${PREVIS_SANITIZE:-}" ]]; then
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
  export LSAN_OPTIONS=suppressions=$PWD/tests/sanitizer-suppressions.txt:print_suppressions=0
  exec ctest --test-dir build-sanitize --output-on-failure -j2 "$@"
fi
ctest --test-dir build --output-on-failure -j2 "$@"

#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (GL tests on llvmpipe through EGL; the
# window test under Xvfb). ctest's JUnit report, every test's output whole, goes to the build
# folder's ctest-junit.xml, which tests/check_skips.sh reads (CI).
set -euo pipefail
cd "$(dirname "$0")"
# PREVIS_SANITIZE=address,undefined: the same tests on a sanitizer build (build-sanitize/), every
# report an error (tests/sanitizer-suppressions.txt lists the leaks of libraries not ours).
# PREVIS_SANITIZE=thread: the tests of the threaded parts (ctest label "threaded") on a
# ThreadSanitizer build (build-tsan/), every race an error (tests/tsan-suppressions.txt).
./setup.sh
build=build select=()
if [[ ${PREVIS_SANITIZE:-} == thread ]]; then
  build=build-tsan select=(-L threaded)
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/tests/tsan-suppressions.txt"
elif [[ -n "${PREVIS_SANITIZE:-}" ]]; then
  build=build-sanitize
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
  export LSAN_OPTIONS=suppressions=$PWD/tests/sanitizer-suppressions.txt:print_suppressions=0
fi
exec ctest --test-dir "$build" --output-on-failure -j2 "${select[@]}" \
  --test-output-size-passed 1048576 --output-junit "$PWD/$build/ctest-junit.xml" "$@"

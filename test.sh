#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (GL tests on llvmpipe through EGL; the
# window test under Xvfb).
set -euo pipefail
cd "$(dirname "$0")"
./setup.sh
ctest --test-dir build --output-on-failure -j2 "$@"

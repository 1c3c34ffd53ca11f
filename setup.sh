#!/usr/bin/env bash
# Installs the Debian packages previs needs (when root; otherwise prints the command and stops),
# then configures and builds into build/. Used by run.sh and test.sh.
set -euo pipefail
cd "$(dirname "$0")"

packages=(
  cmake ninja-build g++ pkg-config
  libglm-dev libepoxy-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libglx-mesa0
  libglfw3-dev libimgui-dev libstb-dev
  libpng-dev  # PNG gobos read (png_reader.cpp, silent on a corrupt file) and PNG frames written by libpng itself
  libopenimageio-dev librsvg2-dev libassimp-dev libzip-dev libpugixml-dev nlohmann-json3-dev libcli11-dev libmodbus-dev
  libola-dev ola util-linux iproute2  # util-linux: setpriv; iproute2: ip, the OLA tests' network namespace
  libgtest-dev libgmock-dev libbenchmark-dev
  qlcplus-data  # QLC+'s fixture library: the Patch tab's search and the .qxf coverage benchmark (previs runs without it)
  glslang-tools xvfb xauth
  xdotool  # the window tests type into the window under Xvfb (ctest -R cli_window)
  fonts-dejavu-core  # the window's font with Latin-1 and symbols (previs falls back to ImGui's ASCII font)
  clang-format  # tests/check_format.sh (ctest -R format)
  # For the job-engine recipes' tests only (deploy/, ctest -L farm): a single-node Slurm cluster
  # (tests/slurm_farm_test.sh; iproute2's ss finds it free ports), ffmpeg for its merge job, the
  # Kubernetes manifests read by tests/kubernetes_recipe_test.py. previs itself needs none of them
  # (ffmpeg only for --video).
  slurm-wlm munge ffmpeg python3 python3-yaml
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  if [[ $(id -u) -eq 0 ]]; then
    echo "setup: installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  else
    echo "setup: missing packages; run:" >&2
    echo "  sudo apt-get install -y ${missing[*]}" >&2
    exit 1
  fi
fi

# PREVIS_SANITIZE=address,undefined builds into build-sanitize/ with assertions on;
# PREVIS_SANITIZE=thread into build-tsan/, only the tests of the threaded parts (threaded_tests).
# Their debug information is -g1, line tables and functions only: the sanitizers' reports still
# name file and line, and the address-sanitizer build takes about a quarter less time (12.4 against
# 16.4 min on 2 cores; its folder 1.4 against 3.1 GB): the sanitizer builds are most of CI's time.
build_type=${PREVIS_BUILD_TYPE:-RelWithDebInfo}
if [[ -n "${PREVIS_SANITIZE:-}" ]]; then
  build_dir=build-sanitize targets=()
  if [[ $PREVIS_SANITIZE == thread ]]; then build_dir=build-tsan targets=(--target threaded_tests); fi
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="$build_type" -DPREVIS_SANITIZE="$PREVIS_SANITIZE" \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" >/dev/null
  cmake --build "$build_dir" "${targets[@]}"
else
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE="$build_type" >/dev/null
  cmake --build build
fi

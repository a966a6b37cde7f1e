#!/usr/bin/env bash
# Installs the Debian 12 packages marea needs to build, test and benchmark.
# Used by the README's Quick start and by .ci/run; nothing else downloads.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
PACKAGES=(
  build-essential cmake pkg-config ninja-build
  libglfw3-dev libepoxy-dev libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri
  libglm-dev libstb-dev libimgui-dev libtinyexr-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev libfftw3-dev
  xvfb xauth glslang-tools clang-format
  # Windows: marea::sim and its tests cross-compiled and run under Wine (scripts/test-windows.sh)
  g++-mingw-w64-x86-64-posix mingw-w64-x86-64-dev libz-mingw-w64-dev googletest wine64
  clang libclang-rt-14-dev  # scripts/test-sanitizers.sh (ASan/UBSan) and scripts/fuzz.sh (libFuzzer)
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

#!/usr/bin/env bash
# Configures and builds marea into ./build (Release, warnings as errors).
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${MAREA_JOBS:-$(nproc)}
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DMAREA_WARNINGS_AS_ERRORS=ON >/dev/null
cmake --build build -j "$JOBS"

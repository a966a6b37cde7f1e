#!/usr/bin/env bash
# Quick start, step 2: build (if needed) and run the whole test suite --
# unit tests, GL tests in a headless EGL context, smoke runs of the CLI and
# a find_package(marea) consumer built against the installed tree.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
cd build
ctest --output-on-failure -j "${MAREA_JOBS:-$(nproc)}" "$@"

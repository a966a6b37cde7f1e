#!/usr/bin/env bash
# Quick start, step 1: install the Debian packages, build, and run the main
# job on the embedded default scene -- the viewer where a display is
# reachable, otherwise a headless render of the lake to ./marea.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
./build/apps/marea/marea "$@"

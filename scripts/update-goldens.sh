#!/usr/bin/env bash
# Rewrites the golden images of tests/data/golden/ from the current renderer:
# runs every GL test that compares against a golden with
# MAREA_UPDATE_GOLDENS=1 (see tests/gl/image_compare.hpp). Look at the new
# PNGs before committing them.
#
#   scripts/update-goldens.sh [build-dir]     (default: build)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
if [[ ! -d "$build" ]]; then
  echo "update-goldens: build directory '$build' not found (configure and build first)" >&2
  exit 1
fi
cmake --build "$build" --target lake_gl_test -j"$(nproc)"
MAREA_UPDATE_GOLDENS=1 ctest --test-dir "$build" -R 'Golden' --output-on-failure
echo "update-goldens: goldens written to $root/tests/data/golden/:"
ls -l "$root/tests/data/golden/"

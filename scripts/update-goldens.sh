#!/usr/bin/env bash
# Rewrites the golden images of tests/data/golden/ from the current sources:
# rebuilds the whole build directory first (so no test binary is stale), runs
# every GL test that compares against a golden with MAREA_UPDATE_GOLDENS=1
# (see tests/gl/image_compare.hpp), then checks that every golden in the
# directory was rewritten -- a golden no test writes any more is reported
# and the script fails. Look at the new PNGs before committing them.
#
#   scripts/update-goldens.sh [build-dir]     (default: build)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
goldens="$root/tests/data/golden"
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  echo "update-goldens: build directory '$build' not configured (run scripts/build.sh first)" >&2
  exit 1
fi
# Everything, not only the lake test: the ocean goldens come from
# ocean_render_gl_test, and both link the library and embed the shaders.
cmake --build "$build" -j"${MAREA_JOBS:-$(nproc)}"
stamp="$(mktemp)"
trap 'rm -f "$stamp"' EXIT
sleep 1  # mtime granularity: goldens written from now on are newer than the stamp
# 'Golden' selects LakeGLTest.MatchesTheGoldenImage and every
# OceanGoldenGLTest/... instance.
MAREA_UPDATE_GOLDENS=1 ctest --test-dir "$build" -R 'Golden' --output-on-failure
stale=()
for png in "$goldens"/*.png; do
  [[ "$png" -nt "$stamp" ]] || stale+=("$(basename "$png")")
done
echo "update-goldens: goldens written to $goldens/:"
ls -l "$goldens/"
if ((${#stale[@]})); then
  echo "update-goldens: not rewritten by any golden test (stale or orphaned): ${stale[*]}" >&2
  exit 1
fi

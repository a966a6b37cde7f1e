#!/usr/bin/env bash
# Portability check (the thesis asks for Windows and Linux): cross-compiles
# marea::sim and its unit tests for 64-bit Windows with Debian's mingw-w64
# (cmake/toolchain-mingw64.cmake) into ./build-windows and runs them under
# Wine. The GL part is not built for Windows here: docs/portability.md.
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${MAREA_JOBS:-$(nproc)}
cmake -S . -B build-windows -G Ninja -DCMAKE_TOOLCHAIN_FILE=cmake/toolchain-mingw64.cmake \
  -DCMAKE_BUILD_TYPE=Release -DMAREA_WARNINGS_AS_ERRORS=ON -DMAREA_BUILD_GL=OFF -DMAREA_BUILD_APPS=OFF \
  -DMAREA_BUILD_BENCH=OFF -DMAREA_INSTALL=OFF >/dev/null
cmake --build build-windows -j "$JOBS"

# A private Wine prefix, its server and services started once and detached
# from this shell's pipes (else every test's output pipe stays open until
# the server exits), and stopped on the way out.
WINE_DIR=/usr/lib/wine
export PATH="$WINE_DIR:$PATH" WINEPREFIX="$PWD/build-windows/wineprefix" WINEDEBUG=-all
export WINEDLLOVERRIDES="mscoree,mshtml="  # no Mono/Gecko installers
trap 'wineserver -k >/dev/null 2>&1 || true' EXIT
wineserver -p >/dev/null 2>&1 </dev/null || true  # already running is fine
wine64 wineboot >/dev/null 2>&1 </dev/null || true
ctest --test-dir build-windows -L sim --output-on-failure -j "$JOBS" "$@"

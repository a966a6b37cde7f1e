#!/usr/bin/env bash
# CI, second pass: builds marea with AddressSanitizer + UndefinedBehaviorSanitizer
# (asserts on: no NDEBUG) into ./build-asan and runs the whole ctest suite there,
# GL tests on Mesa's llvmpipe included. Any UB aborts the test that hit it
# (-fno-sanitize-recover); any leak or memory error in our code fails it.
#   MAREA_SAN_OPT   optimisation level (default -O1: Debug's -O0 doubles the run)
#   MAREA_JOBS      parallel jobs (default nproc)
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${MAREA_JOBS:-$(nproc)}
OPT=${MAREA_SAN_OPT:--O1}
SAN="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
# Third-party code whose UB is not ours to fix: named, with its bug, in the list.
SAN="$SAN -fsanitize-ignorelist=$PWD/scripts/sanitizers/ubsan_ignorelist.txt"
# Clang: GCC 12 with -fsanitize reports -Wmaybe-uninitialized false positives
# inside libstdc++ (<regex>, <functional>), which -Werror would turn into a
# failed build; clang is also what scripts/fuzz.sh needs for libFuzzer.
# Warnings are not errors here: scripts/build.sh (GCC, -Werror) is the gate
# for warnings; clang's stricter -Wdouble-promotion on float arguments is
# reported but does not stop the sanitizer run.
export CC=clang CXX=clang++
# Exported so that the install consumer test, which configures its own CMake
# project, builds and links with the same runtime.
export CFLAGS="$SAN" CXXFLAGS="$SAN" LDFLAGS="-fsanitize=address,undefined"
# The flags are also passed explicitly: the environment only seeds a new cache.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_C_FLAGS="$CFLAGS" -DCMAKE_CXX_FLAGS="$CXXFLAGS" \
  -DCMAKE_EXE_LINKER_FLAGS="$LDFLAGS" -DCMAKE_SHARED_LINKER_FLAGS="$LDFLAGS" \
  -DCMAKE_C_FLAGS_DEBUG="$OPT -g" -DCMAKE_CXX_FLAGS_DEBUG="$OPT -g" \
  -DMAREA_BUILD_BENCH=OFF -DMAREA_WARNINGS_AS_ERRORS=OFF >/dev/null
cmake --build build-asan -j "$JOBS"
# Mesa's EGL dlcloses its driver (swrast_dri.so) in eglTerminate; the
# driver's globals still point at blocks it calloc'ed, so LeakSanitizer,
# which can no longer scan the unmapped module, reported 2 x 56 bytes
# "leaked" from <unknown module> in every GL test. Preloading the driver
# keeps it mapped (dlclose only drops a reference), so nothing is
# suppressed. Third-party leaks LeakSanitizer can name go, one library and
# reason per entry, into scripts/sanitizers/lsan.supp; ours are fixed.
MESA_DRIVER=/usr/lib/$(gcc -print-multiarch)/dri/swrast_dri.so
if [ -f "$MESA_DRIVER" ]; then export LD_PRELOAD="$MESA_DRIVER${LD_PRELOAD:+:$LD_PRELOAD}"; fi
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cd build-asan
ctest --output-on-failure -j "$JOBS" "$@"

#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, clang, ASan+UBSan) into ./build-fuzz
# and runs each one from its seed corpus (fuzz/corpus/<target>).
#   scripts/fuzz.sh short   CI: each target for MAREA_FUZZ_SECONDS (default 25) s
#   scripts/fuzz.sh long    each target for MAREA_FUZZ_RUNS (default 1000000)
#                           executions, at most MAREA_FUZZ_MAX_SECONDS (7200) s
#   scripts/fuzz.sh build   only build
#   scripts/fuzz.sh MODE fuzz_image ...   only the targets named
# New inputs found go to build-fuzz/corpus/<target> (not the repo); crashes,
# leaks and timeouts to build-fuzz/artifacts/<target>/, and the script fails.
# Each run's statistics end build-fuzz/logs/<target>-<mode>.log.
set -euo pipefail
cd "$(dirname "$0")/.."
MODE=${1:-short}
JOBS=${MAREA_JOBS:-$(nproc)}
TARGETS=(fuzz_image fuzz_glsl_preprocess)
if [ $# -gt 1 ]; then TARGETS=("${@:2}"); fi
case "$MODE" in
  short | long | build) ;;
  *) echo "usage: $0 short|long|build" >&2; exit 2 ;;
esac

CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DMAREA_BUILD_FUZZ=ON -DMAREA_BUILD_GL=OFF -DMAREA_BUILD_TESTS=OFF -DMAREA_BUILD_APPS=OFF \
  -DMAREA_BUILD_BENCH=OFF -DMAREA_INSTALL=OFF -DMAREA_WARNINGS_AS_ERRORS=ON >/dev/null
cmake --build build-fuzz -j "$JOBS" --target "${TARGETS[@]}"
[ "$MODE" = build ] && exit 0

if [ "$MODE" = short ]; then
  LIMIT=(-max_total_time="${MAREA_FUZZ_SECONDS:-25}")
else
  LIMIT=(-runs="${MAREA_FUZZ_RUNS:-1000000}" -max_total_time="${MAREA_FUZZ_MAX_SECONDS:-7200}")
fi
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
mkdir -p build-fuzz/logs
status=0
for t in "${TARGETS[@]}"; do
  name=${t#fuzz_}
  work=build-fuzz/corpus/$name artifacts=build-fuzz/artifacts/$name
  mkdir -p "$work" "$artifacts"
  log=build-fuzz/logs/$t-$MODE.log
  echo "== $t ($MODE): log $log"
  start=$(date +%s)
  # -timeout: one input taking 10 s is a hang; -rss_limit_mb: 2 GiB is a leak or a bomb.
  if ! "build-fuzz/fuzz/$t" "${LIMIT[@]}" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
      -print_final_stats=1 -artifact_prefix="$artifacts/" "$work" "fuzz/corpus/$name" >"$log" 2>&1; then
    echo "!! $t failed; see $log and $artifacts/"
    tail -40 "$log"
    status=1
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  echo "   $t: ${runs:-?} executions in $(($(date +%s) - start)) s"
done
exit $status

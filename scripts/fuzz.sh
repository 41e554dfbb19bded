#!/usr/bin/env bash
# A real fuzzing session of one target (libFuzzer, ASan + UBSan):
#   scripts/fuzz.sh TARGET MINUTES      TARGET: dem, gltf, vdb, scene, gtfs, map, tile, image
# Builds build-fuzz/ (scripts/build-fuzz.sh) if needed, fuzzes from a working
# corpus seeded with Testing/Data/Fuzz/TARGET/ (new inputs go to
# build-fuzz/corpus/TARGET, not into the source tree), one worker, niced.
# Crashes, hangs and out-of-memory inputs are written to
# build-fuzz/artifacts/TARGET/; minimize one with
#   build-fuzz/bin/fuzz_TARGET -minimize_crash=1 -runs=10000 ARTIFACT
# and add it to Testing/Data/Fuzz/TARGET/ (regression-*) once fixed.
# Ends with libFuzzer's summary; the log is build-fuzz/logs/TARGET.log.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
target="${1:?usage: scripts/fuzz.sh TARGET MINUTES}"
minutes="${2:?usage: scripts/fuzz.sh TARGET MINUTES}"
build="${MINIBAY_FUZZ_BUILD_DIR:-$here/build-fuzz}"
bin="$build/bin/fuzz_$target"
if [[ ! -x "$bin" || "${MINIBAY_FUZZ_REBUILD:-1}" == "1" ]]; then
  "$here/scripts/build-fuzz.sh" >/dev/null
fi
seeds="$here/Testing/Data/Fuzz/$target"
corpus="$build/corpus/$target"
artifacts="$build/artifacts/$target"
mkdir -p "$corpus" "$artifacts" "$build/logs"
dict=()
if [[ -f "$here/Testing/Data/Fuzz/$target.dict" ]]; then
  dict=(-dict="$here/Testing/Data/Fuzz/$target.dict")
fi
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=0:allocator_may_return_null=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# One process, stopping at the first crash (what a measured session is);
# MINIBAY_FUZZ_KEEP_GOING=1 forks one worker that goes on past crashes,
# hangs and out-of-memory inputs (to collect several at once).
mode=()
if [[ "${MINIBAY_FUZZ_KEEP_GOING:-0}" == "1" ]]; then
  mode=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
fi
cd "$build"
nice -n 10 "$bin" "$corpus" "$seeds" "${dict[@]}" "${mode[@]}" \
  -max_total_time=$((minutes * 60)) -rss_limit_mb=2048 -malloc_limit_mb=2048 -timeout=10 \
  -max_len=65536 -print_final_stats=1 \
  -artifact_prefix="$artifacts/" 2>&1 | tee "$build/logs/$target.log" | grep -E "^#[0-9]+ *(INITED|DONE|pulse)|ERROR|SUMMARY|stat::|Done|crash-|timeout-|oom-|leak-" || true

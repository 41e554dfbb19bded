#!/usr/bin/env bash
# The test suite again under AddressSanitizer + UndefinedBehaviorSanitizer:
# a second build directory ($MINIBAY_ASAN_BUILD_DIR, default build-asan/) with
# -DMINIBAY_SANITIZE=ON, then ctest under Xvfb.
#   scripts/run-sanitized-tests.sh [extra ctest arguments]
# Leaks are not reported (ParaView's own libraries are not instrumented and
# keep their singletons). What cannot run sanitized is not built here:
#   - the ParaView plugin and the Python wrapping (pvpython, pvbatch, paraview
#     and python3 are not instrumented: an ASan library cannot be loaded into
#     them without preloading the runtime, and MPI's launcher would need it too);
#   - the benchmarks (timings under ASan mean nothing);
#   - the install test (label install): its consumer project links the
#     installed, instrumented libraries without the sanitizer runtime.
# Every C++ test, command-line test and fuzz corpus replay runs.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MINIBAY_ASAN_BUILD_DIR:-$here/build-asan}"
"$here/scripts/install-deps.sh"
MINIBAY_BUILD_DIR="$build" MINIBAY_BUILD_TYPE=RelWithDebInfo "$here/scripts/build.sh" \
  -DBUILD_TESTING=ON -DMINIBAY_SANITIZE=ON \
  -DMINIBAY_ENABLE_PLUGIN=OFF -DMINIBAY_ENABLE_PYTHON=OFF -DMINIBAY_ENABLE_BENCHMARKS=OFF
cd "$build"
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=0:halt_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# -noreset and the retry: see scripts/run-tests.sh.
xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" \
  ctest --output-on-failure -j "${MINIBAY_TEST_JOBS:-2}" --timeout 1200 \
    --repeat until-pass:2 -LE install "$@"

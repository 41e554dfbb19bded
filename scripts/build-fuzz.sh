#!/usr/bin/env bash
# Configures and builds the libFuzzer targets (clang, -fsanitize=fuzzer,address,undefined)
# into $MINIBAY_FUZZ_BUILD_DIR (default: build-fuzz/). Only what the targets
# need is built: no plugin, no Python wrapping, no benchmarks, no tests.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MINIBAY_FUZZ_BUILD_DIR:-$here/build-fuzz}"
jobs="${MINIBAY_JOBS:-$(nproc)}"
CC="${CC:-clang-14}" CXX="${CXX:-clang++-14}" cmake -G Ninja -S "$here" -B "$build" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMINIBAY_FUZZ=ON -DBUILD_TESTING=OFF \
  -DMINIBAY_ENABLE_PLUGIN=OFF -DMINIBAY_ENABLE_PYTHON=OFF -DMINIBAY_ENABLE_BENCHMARKS=OFF "$@"
cmake --build "$build" -j "$jobs" --target fuzz_dem fuzz_gltf fuzz_vdb fuzz_scene fuzz_gtfs fuzz_map fuzz_tile fuzz_image

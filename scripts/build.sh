#!/usr/bin/env bash
# Configures and builds MiniBay (Ninja, ccache) into $MINIBAY_BUILD_DIR (default: build/).
# Extra arguments go to cmake's configure step.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MINIBAY_BUILD_DIR:-$here/build}"
dem_dir="${MINIBAY_DEM_DIR:-$here/../shared/data/usgs}"
jobs="${MINIBAY_JOBS:-$(nproc)}"
# ccache: paths inside the checkout hashed relative to it, and the build
# folder left out of the hash, so a fresh clone elsewhere (CI) or a second
# build folder reuses what an earlier build compiled.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$here}"
export CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"
cmake -G Ninja -S "$here" -B "$build" \
  -DCMAKE_BUILD_TYPE="${MINIBAY_BUILD_TYPE:-Release}" \
  -DMINIBAY_DEM_DIR="$dem_dir" "$@"
cmake --build "$build" -j "$jobs"

#!/usr/bin/env bash
# Installs every Debian 12 package MiniBay's build, tests and demo need.
# Idempotent: re-running it on a machine that has them does nothing.
# Usage: sudo scripts/install-deps.sh [--with-blender]
set -euo pipefail

pkgs=(
  build-essential cmake ninja-build ccache pkg-config git
  paraview paraview-dev python3-paraview
  qtbase5-dev qttools5-dev qttools5-dev-tools libqt5svg5-dev qtxmlpatterns5-dev-tools
  libqt5opengl5-dev
  mpi-default-dev mpi-default-bin
  libhdf5-openmpi-dev libnetcdf-dev libgdal-dev libavcodec-dev libavformat-dev libavutil-dev
  libswscale-dev libtheora-dev libglew-dev libgl2ps-dev liblz4-dev liblzma-dev libfreetype-dev
  libjpeg-dev libpng-dev libtiff-dev libexpat1-dev libxml2-dev libdouble-conversion-dev
  libutfcpp-dev libeigen3-dev libboost-dev libx11-dev libgl-dev python3-dev python3-mpi4py
  libopenvdb-dev libopenvdb-tools python3-openvdb libboost-iostreams-dev libtbb-dev
  libgeographiclib-dev libglm-dev nlohmann-json3-dev libcli11-dev
  libbenchmark-dev libgtest-dev
  libzip-dev libcsv-dev libhowardhinnant-date-dev
  python3-ephem
  clang-14 libclang-rt-14-dev
  xvfb xauth mesa-utils libgl1-mesa-dri
  python3-numpy python3-matplotlib
  nodejs chromium
)
# npm: Debian's package, unless a nodejs that carries its own (NodeSource's) is there.
command -v npm >/dev/null 2>&1 || pkgs+=(npm)
if [[ "${1:-}" == "--with-blender" || "${MINIBAY_WITH_BLENDER:-0}" == "1" ]]; then
  pkgs+=(blender)
fi

missing=()
for p in "${pkgs[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#pkgs[@]} packages already installed"
else
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  SUDO=""
  [[ $(id -u) -ne 0 ]] && SUDO=sudo
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The web page's packages (Apps/web, pinned by its package-lock.json), again
# whenever the lock is newer than the installed tree. --prefer-offline answers
# from npm's cache, so a machine without network after the first install
# still gets them; without them the web tests skip.
web="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/Apps/web"
if [[ -f "$web/package-lock.json" ]] && command -v npm >/dev/null 2>&1; then
  if [[ ! -f "$web/node_modules/.package-lock.json" ||
        "$web/package-lock.json" -nt "$web/node_modules/.package-lock.json" ]]; then
    echo "install-deps: npm ci in $web"
    (cd "$web" && npm ci --prefer-offline --no-audit --no-fund) ||
      echo "install-deps: warning: npm ci failed in $web; the web tests will skip"
  fi
fi

#!/usr/bin/env bash
# Installs spudsim's Debian dependencies and builds it. Safe to re-run.
#   ./setup.sh            -> packages + Release build in build/
#   SPUDSIM_SANITIZE=ON ./setup.sh build-asan   -> ASan+UBSan build
set -euo pipefail
cd "$(dirname "$0")"
BUILD_DIR=${1:-build}
PACKAGES=(build-essential cmake pkg-config
          libbullet-dev        # Bullet 3.24, ships the double-precision bullet-float64 libraries
          libeigen3-dev        # small dense linear algebra (inertia tensors, quaternions)
          libyaml-cpp-dev      # scene files: YAML with line numbers for error messages
          libcli11-dev         # command line
          libhdf5-dev          # results files
          libassimp-dev        # mesh files (STL, OBJ, PLY) for machine parts
          nlohmann-json3-dev   # JSON: run summaries and sweep tables (header-only)
          libosmesa6-dev       # off-screen software OpenGL for spudsim render (no display, no GPU)
          libpng-dev           # PNG frames written by spudsim render
          ffmpeg               # spudsim render --video: H.264 MP4 from piped frames (and ffprobe for the tests)
          gnuplot-nox          # spudsim plot: PNG plots of the sensor series (pngcairo terminal, no X11)
          libopenmpi-dev openmpi-bin   # optional: mpirun spreads an ensemble's runs over machines
          clang-format         # tools/format.sh: the committed .clang-format (run_tests.sh checks it)
          python3              # scenes/paper/screening/summarise.py (standard library only)
          python3-numpy python3-h5py python3-pytest   # python/: the results reader and its tests
          libgtest-dev libgmock-dev)   # GoogleTest and its matchers
missing=()
for p in "${PACKAGES[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=${SPUDSIM_BUILD_TYPE:-Release} -DSPUDSIM_SANITIZE="${SPUDSIM_SANITIZE:-OFF}" >/dev/null
cmake --build "$BUILD_DIR" -j"$(nproc)"

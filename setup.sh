#!/usr/bin/env bash
# Installs spudsim's Debian dependencies and builds the program (not the tests: run_tests.sh installs
# what they need and builds them). Safe to re-run.
#   ./setup.sh            -> packages + Release build of build/spudsim
#   SPUDSIM_BUILD_TESTS=ON ./setup.sh build     -> the tests too (run_tests.sh does this)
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
          libboost-dev         # Boost.Math: the t, F and normal distributions of the statistics (headers)
          libosmesa6-dev       # off-screen software OpenGL for spudsim render (no display, no GPU)
          libpng-dev           # PNG frames written by spudsim render
          libfreetype-dev fonts-dejavu-core   # the labels over frames, in DejaVu Sans
          ffmpeg               # spudsim render --video: H.264 MP4 from piped frames (and ffprobe for the tests)
          gnuplot-nox          # spudsim plot: PNG plots of the sensor series (pngcairo terminal, no X11)
          libopenmpi-dev openmpi-bin   # optional: mpirun spreads an ensemble's runs over machines
          python3              # scenes/paper/screening/summarise.py (standard library only)
          python3-numpy python3-h5py)   # python/: the results reader
tools/apt_install.sh "${PACKAGES[@]}"
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=${SPUDSIM_BUILD_TYPE:-Release} -DSPUDSIM_SANITIZE="${SPUDSIM_SANITIZE:-OFF}" \
  -DSPUDSIM_BUILD_TESTS="${SPUDSIM_BUILD_TESTS:-OFF}" >/dev/null
cmake --build "$BUILD_DIR" -j"$(nproc)"

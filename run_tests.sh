#!/usr/bin/env bash
# The test command (README, .ci/run): installs dependencies, builds, and runs the whole suite twice,
# once optimised and once under AddressSanitizer + UndefinedBehaviorSanitizer, runs the threaded step's
# tests under ThreadSanitizer (about 5 minutes on 2 cores), then fuzzes each input
# format for 20 s (fuzz/run_fuzz.sh; the leaks suppressed are inside Debian's assimp and HDF5 only). The seed-count regression
# runs of the full device (tests/run/metering_regression_test.cpp, minutes of simulation) run in the optimised
# build only: under the sanitizers they would take most of an hour and check no memory use the short
# device tests (tests/run/device_run_test.cpp) do not.
#   ./run_tests.sh              both builds
#   ./run_tests.sh --fast       the optimised build only
set -euo pipefail
cd "$(dirname "$0")"
TEST_PACKAGES=(libgtest-dev libgmock-dev   # GoogleTest and its matchers
               clang-format                # tools/format.sh: the committed .clang-format, checked below
               python3-pytest              # python/tests (ctest PythonPackage)
               libxdmf3)                   # python/tests/test_xdmf.py reads results.xdmf with Kitware's Xdmf3
tools/apt_install.sh "${TEST_PACKAGES[@]}"
SPUDSIM_BUILD_TESTS=ON ./setup.sh build
export SPUDSIM_REQUIRE_XDMF3=1   # python/tests/test_xdmf.py fails, not skips, without the XDMF reader
tools/format.sh --check   # the committed .clang-format holds for every C++ file (tools/format.sh applies it)
ctest --test-dir build --output-on-failure -j"$(nproc)"
if [ "${1:-}" != "--fast" ]; then
  SPUDSIM_SANITIZE=ON SPUDSIM_BUILD_TESTS=ON ./setup.sh build-asan
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    LSAN_OPTIONS=suppressions=$PWD/fuzz/lsan_suppressions.txt \
    ctest --test-dir build-asan --output-on-failure -j"$(nproc)" -E Regression
  # ThreadSanitizer on the threaded step: the pool, and the device and a pile on 1, 2 and 3 threads
  # (tests/run/thread_identity_test.cpp) in a build of their own; any data race fails.
  cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=Release -DSPUDSIM_TSAN=ON >/dev/null
  cmake --build build-tsan --target spudsim_thread_tests -j"$(nproc)"
  TSAN_OPTIONS=halt_on_error=1 build-tsan/spudsim_thread_tests
  # The fuzz targets (fuzz/README.md): 20 s each under clang's ASan + UBSan; any crash, leak or hang fails.
  fuzz/run_fuzz.sh
fi

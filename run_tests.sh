#!/usr/bin/env bash
# The test command (README, .ci/run): installs dependencies, builds, and runs the whole suite twice,
# once optimised and once under AddressSanitizer + UndefinedBehaviorSanitizer.
#   ./run_tests.sh              both builds
#   ./run_tests.sh --fast       the optimised build only
set -euo pipefail
cd "$(dirname "$0")"
./setup.sh build
ctest --test-dir build --output-on-failure -j"$(nproc)"
if [ "${1:-}" != "--fast" ]; then
  SPUDSIM_SANITIZE=ON ./setup.sh build-asan
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-asan --output-on-failure -j"$(nproc)"
fi

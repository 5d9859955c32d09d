#!/usr/bin/env bash
# Builds the libFuzzer targets (clang-14, ASan + UBSan; fuzz/README.md) and fuzzes each input format.
#
#   fuzz/run_fuzz.sh                         every target for 20 s (the CI slice: run_tests.sh calls this)
#   SECONDS_PER_TARGET=3600 fuzz/run_fuzz.sh                  the long campaign, an hour a target
#   RUNS_PER_TARGET=1000000 fuzz/run_fuzz.sh scene mesh       a million executions of two targets
#   JOBS=2 ...                                                workers per target (libFuzzer -fork)
#
# Resumable: each target's growing corpus is kept in build-fuzz/corpus/<target>/ (seeded from
# fuzz/corpus/<target>/ and fuzz/regressions/<target>/), so a campaign continues where the last left off.
# A crash, a leak, a sanitizer report or an input slower than 5 s stops that target, writes the input to
# build-fuzz/findings/<target>/ and makes this script exit non-zero. Commit the input to
# fuzz/regressions/<target>/ with the fix: tests/io/fuzz_regressions_test.cpp replays it in every build.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${FUZZ_BUILD_DIR:-build-fuzz}
SECONDS_PER_TARGET=${SECONDS_PER_TARGET:-20}
RUNS_PER_TARGET=${RUNS_PER_TARGET:-0}
JOBS=${JOBS:-1}
TARGETS=("$@")
[ ${#TARGETS[@]} -eq 0 ] && TARGETS=(scene measurements checkpoint mesh results)

tools/apt_install.sh clang-14 libclang-rt-14-dev   # libFuzzer and the sanitizers' runtimes
LAUNCHER=()
command -v ccache >/dev/null && LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
GENERATOR=()
[ ! -f "$BUILD/CMakeCache.txt" ] && command -v ninja >/dev/null && GENERATOR=(-G Ninja)
CC=clang-14 CXX=clang++-14 cmake -S . -B "$BUILD" "${GENERATOR[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSPUDSIM_FUZZ=ON \
  -DSPUDSIM_BUILD_TESTS=OFF "${LAUNCHER[@]}" >/dev/null
cmake --build "$BUILD" --target fuzz_all -j"$(nproc)"

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:allocator_may_return_null=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/fuzz/lsan_suppressions.txt
failed=0
for t in "${TARGETS[@]}"; do
  corpus="$BUILD/corpus/$t" findings="$BUILD/findings/$t"
  mkdir -p "$corpus" "$findings"
  limits=(-timeout=5 -rss_limit_mb=4096 -max_len=65536 -print_final_stats=1 -seed=${FUZZ_SEED:-1})
  if [ "$RUNS_PER_TARGET" -gt 0 ]; then limits+=(-runs="$RUNS_PER_TARGET"); else limits+=(-max_total_time="$SECONDS_PER_TARGET"); fi
  [ "$JOBS" -gt 1 ] && limits+=(-fork="$JOBS" -ignore_crashes=0)
  [ -d "fuzz/corpus/$t" ] || { echo "fuzz/corpus/$t is missing: the seed corpus is part of the repository" >&2; exit 2; }
  seeds=("fuzz/corpus/$t")
  [ -d "fuzz/regressions/$t" ] && seeds+=("fuzz/regressions/$t")
  echo "== fuzz_$t (${limits[*]})"
  if ! "$BUILD/fuzz_$t" "${limits[@]}" -artifact_prefix="$findings/" "$corpus" "${seeds[@]}" > "$BUILD/fuzz_$t.log" 2>&1; then
    echo "fuzz_$t FOUND A PROBLEM: input in $findings/, log $BUILD/fuzz_$t.log"
    grep -E "ERROR|SUMMARY|Test unit written|timeout" "$BUILD/fuzz_$t.log" | head -20
    failed=1
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb|cov: " "$BUILD/fuzz_$t.log" | tail -3
  echo "   corpus: $(find "$corpus" -type f | wc -l) inputs"
done
exit $failed

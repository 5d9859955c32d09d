#!/usr/bin/env bash
# The threaded step on the paper's 20 s baseline (scenes/paper/baseline.yaml): wall time with 1 and 2
# threads (and any other count in THREADS), beside a reference build on 1 thread (the commit before, REF_BIN),
# alternating run by run so that the machine's drift falls on all alike. Wall time is the run loop's
# (summary.json wall_time_s), without loading.
#
#   REF_BIN=/path/to/old/spudsim bench/run_threads_bench.sh     3 rounds (RUNS), threads "1 2" (THREADS)
#   DURATION=5 RUNS=1 bench/run_threads_bench.sh                a shorter smoke run
#
# Prints the median, min and max per build and thread count, the speed-ups, and checks that every
# thread count gave the same checkpoint bytes. Appends the table, dated, to docs/benchmarks.md (DOC=none:
# do not). BUILD_DIR (build) holds the spudsim measured.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
RUNS=${RUNS:-3}
THREADS=${THREADS:-1 2}
DURATION=${DURATION:-20}
BUILD_DIR=${BUILD_DIR:-$ROOT/build}
REF_BIN=${REF_BIN:-}
DOC=${DOC:-$ROOT/docs/benchmarks.md}
BIN="$BUILD_DIR/spudsim"
[ -x "$BIN" ] || { echo "no $BIN (build it first)" >&2; exit 1; }
WORK=$(mktemp -d /tmp/threads_bench.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
LOAD_BEFORE=$(cut -d' ' -f1-3 /proc/loadavg)
for r in $(seq 1 "$RUNS"); do
  if [ -n "$REF_BIN" ]; then
    "$REF_BIN" run "$ROOT/scenes/paper/baseline.yaml" --set simulation.duration="$DURATION" --threads 1 --out "$WORK/ref_$r" \
      --quiet >/dev/null 2>&1
  fi
  for t in $THREADS; do
    "$BIN" run "$ROOT/scenes/paper/baseline.yaml" --set simulation.duration="$DURATION" --threads "$t" \
      --out "$WORK/t${t}_$r" --quiet >/dev/null 2>&1
  done
done
LOAD_AFTER=$(cut -d' ' -f1-3 /proc/loadavg)
TABLE=$(python3 - "$WORK" "$RUNS" "$THREADS" "$DURATION" "${REF_BIN:+ref}" <<'PY'
import hashlib, json, statistics, sys
work, runs, threads, duration, ref = sys.argv[1], int(sys.argv[2]), sys.argv[3].split(), sys.argv[4], sys.argv[5]
def walls(tag):
    return [json.load(open(f"{work}/{tag}_{r}/summary.json"))["wall_time_s"] for r in range(1, runs + 1)]
rows, med = [], {}
if ref:
    w = walls("ref"); med["ref"] = statistics.median(w); rows.append(("reference build, 1 thread", w))
for t in threads:
    w = walls(f"t{t}"); med[t] = statistics.median(w); rows.append((f"this build, {t} thread(s)", w))
print(f"| {duration} s baseline | median (s) | min | max | runs |")
print("|---|---|---|---|---|")
for name, w in rows:
    print(f"| {name} | {statistics.median(w):.1f} | {min(w):.1f} | {max(w):.1f} | {len(w)} |")
print()
base = med.get("1")
if base:
    for t in threads:
        if t != "1": print(f"- {t} threads: {base / med[t]:.2f} times 1 thread")
if ref and base: print(f"- 1 thread: {med['ref'] / base:.2f} times the reference build")
digests = {t: {hashlib.sha256(open(f"{work}/t{t}_{r}/checkpoint.bin", "rb").read()).hexdigest()
               for r in range(1, runs + 1)} for t in threads}
same = len(set().union(*digests.values())) == 1
print(f"- checkpoints of every thread count and run identical: {'yes' if same else 'NO'}")
PY
)
echo "$TABLE"
if [ "$DOC" != none ]; then
  {
    echo
    echo "## Threaded step, $(date -u +%Y-%m-%d) (commit $(git -C "$ROOT" rev-parse --short HEAD), $(nproc) cores, load $LOAD_BEFORE -> $LOAD_AFTER)"
    echo
    echo "$TABLE"
  } >> "$DOC"
fi

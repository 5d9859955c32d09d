#!/usr/bin/env bash
# How the cost of a step grows with the bed (issue #18, item 4): `spudsim_bench heap` on the heap_ms bed
# (310 potatoes, 0.4 x 0.4 m) and on beds SCALES times its floor area with as many times the potatoes, at
# the same depth, each on 1 and 2 threads (THREADS). Prints per run the ns per potato-step of the timed
# second, the stage shares, the peak resident memory per potato, and checks that every thread count of a
# bed ended in the same state (state_hash). Appends the table, dated, to docs/benchmarks.md (DOC=none: do
# not).
#
#   bench/run_scaling_bench.sh                  scales "1 10", threads "1 2", RUNS=1 (the 10x bed: ~35 s each)
#   SCALES="1 3" THREADS=1 bench/run_scaling_bench.sh
#
# BUILD_DIR (build) holds the spudsim_bench measured. Runs one at a time, unpinned for the threaded runs.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
SCALES=${SCALES:-1 10}
THREADS=${THREADS:-1 2}
RUNS=${RUNS:-1}
BUILD_DIR=${BUILD_DIR:-$ROOT/build}
DOC=${DOC:-$ROOT/docs/benchmarks.md}
BENCH="$BUILD_DIR/spudsim_bench"
[ -x "$BENCH" ] || { echo "no $BENCH (build it first)" >&2; exit 1; }
WORK=$(mktemp -d /tmp/scaling_bench.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
LOAD_BEFORE=$(cut -d' ' -f1-3 /proc/loadavg)
for r in $(seq 1 "$RUNS"); do
  for s in $SCALES; do
    for t in $THREADS; do
      "$BENCH" heap --json --scale "$s" --threads "$t" >"$WORK/s${s}_t${t}_$r.json"
    done
  done
done
LOAD_AFTER=$(cut -d' ' -f1-3 /proc/loadavg)
TABLE=$(python3 - "$WORK" "$RUNS" "$SCALES" "$THREADS" <<'PY'
import json, statistics, sys
work, runs, scales, threads = sys.argv[1], int(sys.argv[2]), sys.argv[3].split(), sys.argv[4].split()
def load(s, t):
    return [json.load(open(f"{work}/s{s}_t{t}_{r}.json")) for r in range(1, runs + 1)]
print("| bed | threads | potatoes | ns per potato-step (median) | vs 1x bed, same threads | vs 1 thread | collision | contact law | integration | peak memory per potato |")
print("|---|---|---|---|---|---|---|---|---|---|")
base = {t: statistics.median(d["ns_per_clump_step"] for d in load(scales[0], t)) for t in threads}
same = True
for s in scales:
    one = statistics.median(d["ns_per_clump_step"] for d in load(s, threads[0]))
    hashes = set()
    for t in threads:
        runs_ = load(s, t)
        ns = statistics.median(d["ns_per_clump_step"] for d in runs_)
        st = runs_[0]["stages_ms_per_step"]
        total = sum(st.values())
        share = lambda k: f"{100 * st[k] / total:.0f} %"
        kb = 1024 * runs_[0]["peak_rss_mb"] / runs_[0]["clumps"]
        hashes |= {d["state_hash"] for d in runs_}
        print(f"| {s}x | {t} | {runs_[0]['clumps']} | {ns:.0f} | {ns / base[t]:.2f} | {one / ns:.2f}x | "
              f"{share('collision')} | {share('contact_law')} | {share('integration')} | {kb:.0f} KB |")
    same &= len(hashes) == 1
print()
print(f"- every thread count of a bed ended in the same state: {'yes' if same else 'NO'}")
PY
)
echo "$TABLE"
if [ "$DOC" != none ]; then
  {
    echo
    echo "## Scaling, $(date -u +%Y-%m-%d) (commit $(git -C "$ROOT" rev-parse --short HEAD), $(nproc) cores, load $LOAD_BEFORE -> $LOAD_AFTER)"
    echo
    echo "$TABLE"
  } >>"$DOC"
fi

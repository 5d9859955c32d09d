#!/usr/bin/env bash
# spudsim vs LIGGGHTS 3.8 on the heap_ms scene (310 ten-sphere clumps settled in a steel box), one core.
#
#   bench/run_heap_bench.sh            5 runs of each, alternating (ABBA order), then the table
#   RUNS=1 bench/run_heap_bench.sh     smoke test (about 25 s)
#
# Each run: `spudsim_bench heap --json` and `liggghts -in heap_ms.in`, both pinned with `taskset -c $CORE`.
# LIGGGHTS' time is the "Loop time" of its second run (the timed 9009 steps) / 9009; spudsim's is its own
# timer around the same 9009 steps. Prints ms/step (median, min, max) for both and the median and range of
# the pairwise ratio spudsim/LIGGGHTS, and appends the table, dated, to docs/benchmarks.md.
#
# Environment: RUNS (5), CORE (0), BUILD_DIR (build-bench), LIGGGHTS (liggghts),
#   LIGGGHTS_INPUT (bench/liggghts/heap_ms.in), DOC (docs/benchmarks.md; DOC=none: do not
#   append), SKIP_BUILD=1 (use the existing spudsim_bench), SPUDSIM_ARGS (extra arguments to the bench),
#   LABEL (a note for the docs heading, e.g. which patch the spudsim build carries).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
RUNS=${RUNS:-5}
CORE=${CORE:-0}
BUILD_DIR=${BUILD_DIR:-$ROOT/build-bench}
LIGGGHTS=${LIGGGHTS:-liggghts}
LIGGGHTS_INPUT=${LIGGGHTS_INPUT:-$ROOT/bench/liggghts/heap_ms.in}
DOC=${DOC:-$ROOT/docs/benchmarks.md}
SPUDSIM_ARGS=${SPUDSIM_ARGS:-}
LABEL=${LABEL:-}

if [ "${SKIP_BUILD:-0}" != 1 ]; then
  cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$BUILD_DIR" -j2 --target spudsim_bench >/dev/null
fi
BENCH="$BUILD_DIR/spudsim_bench"
[ -x "$BENCH" ] || { echo "no $BENCH" >&2; exit 1; }
command -v "$LIGGGHTS" >/dev/null || { echo "no $LIGGGHTS on PATH" >&2; exit 1; }
[ -r "$LIGGGHTS_INPUT" ] || { echo "cannot read $LIGGGHTS_INPUT" >&2; exit 1; }

WORK=$(mktemp -d /tmp/heap_bench.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
LOAD_BEFORE=$(cut -d' ' -f1-3 /proc/loadavg)

run_spudsim() {   # $1 = run index
  # shellcheck disable=SC2086
  taskset -c "$CORE" "$BENCH" heap --json $SPUDSIM_ARGS >"$WORK/spudsim_$1.json"
}
run_liggghts() {
  (cd "$WORK" && taskset -c "$CORE" "$LIGGGHTS" -in "$LIGGGHTS_INPUT" -log "liggghts_$1.log" \
     -screen "liggghts_$1.screen" >/dev/null)
}

for i in $(seq 1 "$RUNS"); do
  if [ $((i % 2)) -eq 1 ]; then first=spudsim; second=liggghts; else first=liggghts; second=spudsim; fi
  echo "run $i/$RUNS: $first, then $second" >&2
  "run_$first" "$i"
  "run_$second" "$i"
done

REPORT="$WORK/report.md"
python3 - "$WORK" "$RUNS" "$CORE" "$LOAD_BEFORE" "$(cut -d' ' -f1-3 /proc/loadavg)" >"$REPORT" <<'EOF'
import json, re, statistics, sys, os
work, runs, core, load_before, load_after = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5]
sp, lg, ratios, lg_contacts = [], [], [], []
stages = {}
sp_runs = []
for i in range(1, runs + 1):
    s = json.load(open(os.path.join(work, f"spudsim_{i}.json")))
    sp_runs.append(s)
    text = open(os.path.join(work, f"liggghts_{i}.log")).read()
    loops = re.findall(r"^Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps", text, re.M)
    if len(loops) < 2:
        sys.exit(f"LIGGGHTS run {i}: no second 'Loop time' line")
    seconds, steps = float(loops[1][0]), int(loops[1][1])
    # last thermo row before the second Loop time: step atoms ke rke ncont cpu
    timed = text[text.index("TIMED_RUN_BEGIN"):]
    rows = [l.split() for l in timed.splitlines() if re.match(r"^\s+\d+\s+\d+\s", l)]
    lg_contacts.append(float(rows[-1][4]) if rows else float("nan"))
    l_ms = 1e3 * seconds / steps
    sp.append(s["ms_per_step"]); lg.append(l_ms); ratios.append(s["ms_per_step"] / l_ms)
    for k, v in s["stages_ms_per_step"].items():
        stages.setdefault(k, []).append(v)
med = statistics.median
def row(name, xs): return f"| {name} | {med(xs):.4f} | {min(xs):.4f} | {max(xs):.4f} |"
cpu = "unknown"
for line in open("/proc/cpuinfo"):
    if line.startswith("model name"):
        cpu = line.split(":", 1)[1].strip(); break
last = sp_runs[-1]
print(f"runs: {runs} of each, alternating, `taskset -c {core}`; nproc {os.cpu_count()}; CPU: {cpu}; "
      f"load average before {load_before}, after {load_after}")
print()
print("| ms/step (9009 timed steps) | median | min | max |")
print("|---|---|---|---|")
print(row("spudsim", sp))
print(row("LIGGGHTS 3.8", lg))
print(f"| ratio spudsim/LIGGGHTS (pairwise) | {med(ratios):.3f} | {min(ratios):.3f} | {max(ratios):.3f} |")
print()
print(f"contacts at the end: spudsim {last['sphere_sphere_contacts']} sphere-sphere + "
      f"{last['sphere_wall_contacts']} sphere-wall; LIGGGHTS {med(lg_contacts):.0f} sphere-sphere "
      f"(v_ncont, walls not counted); spudsim KE {last['ke_translational_J']:.3e} J trans + "
      f"{last['ke_rotational_J']:.3e} J rot")
total = sum(med(v) for v in stages.values())
print()
print("| spudsim stage | ms/step (median) | share |")
print("|---|---|---|")
for k, v in stages.items():
    print(f"| {k} | {med(v):.4f} | {100 * med(v) / total:.1f} % |")
EOF

cat "$REPORT"
if [ "$DOC" != none ]; then
  mkdir -p "$(dirname "$DOC")"
  [ -s "$DOC" ] || printf '# Benchmarks\n\nResults appended by `bench/run_heap_bench.sh` (newest last).\n' >"$DOC"
  commit=$(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown)
  dirty=$(git -C "$ROOT" status --porcelain 2>/dev/null | grep -q . && echo " (working tree modified)" || true)
  { printf '\n### heap_ms, %s, commit %s%s%s\n\n' "$(date -u '+%Y-%m-%d %H:%M UTC')" "$commit" "$dirty" \
      "${LABEL:+, $LABEL}"
    printf 'spudsim: `%s`\n\n' "$BENCH"
    cat "$REPORT"; } >>"$DOC"
  echo "appended to $DOC" >&2
fi

#!/usr/bin/env bash
# Rendering speed on the paper's baseline device (310 potatoes, 12 spoons) at 1280 x 720, on one core
# as the run benchmark (bench/run_device_bench.sh) is, so the share is like for like:
#   - frames: REPEATS sets of PNG frames (`spudsim render --times`), the median time per frame, drawing
#     (the chain included) and PNG writing both, and its inverse, frames per second; the same with
#     `--potatoes mesh`; and the fixed cost of a command (opening the file, reading the frames, rebuilding
#     the run's scene for the chain and the surfaces, the OpenGL context): its wall time less its frames';
#   - video: every saved frame of the results piped to ffmpeg (`spudsim render --video`), per frame,
#     and scaled to a 20 s run at the 0.1 s output interval (201 frames);
#   - share: that 20 s video's time against RUN_SECONDS, the 20 s baseline run on one core.
#
#   bench/run_render_bench.sh [RESULTS.h5]   default: a 2 s baseline run made here first (all 310 in)
#
# Env: CORE (0) for taskset; REPEATS (5); TIMES (1,1.2,...,2 s: the frames of each set); RUN_SECONDS
# (87.2, docs/benchmarks.md 2026-12-14); BUILD_DIR (build-bench), SKIP_BUILD=1 to use it as it is.
# LP_NUM_THREADS=0 keeps Mesa's llvmpipe rasteriser in the drawing thread (one core). Prints a table.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
CORE=${CORE:-0}
REPEATS=${REPEATS:-5}
TIMES=${TIMES:-1,1.2,1.4,1.6,1.8,2}
RUN_SECONDS=${RUN_SECONDS:-87.2}
BUILD_DIR=${BUILD_DIR:-$ROOT/build-bench}
export LP_NUM_THREADS=0
if [ -z "${SKIP_BUILD:-}" ]; then
  cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$BUILD_DIR" -j2 --target spudsim >/dev/null
fi
SPUDSIM="taskset -c $CORE $BUILD_DIR/spudsim"
WORK=$(mktemp -d /tmp/render_bench.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
RESULTS=${1:-}
if [ -z "$RESULTS" ]; then
  $SPUDSIM run "$ROOT/scenes/paper/baseline.yaml" --set simulation.duration=2 --out "$WORK/run" --quiet >/dev/null
  RESULTS=$WORK/run/results.h5
fi
LOAD_BEFORE=$(cut -d' ' -f1-3 /proc/loadavg)
now() { date +%s.%N; }
for i in $(seq 1 "$REPEATS"); do
  for look in spheres mesh; do
    start=$(now)
    $SPUDSIM render "$RESULTS" --out "$WORK/$look$i" --times "$TIMES" --size 1280x720 --potatoes $look > "$WORK/$look$i.log"
    echo "$start $(now)" > "$WORK/$look$i.wall"
  done
done
$SPUDSIM render "$RESULTS" --video "$WORK/video.mp4" --fps 10 --size 1280x720 > "$WORK/video.log" 2>/dev/null
python3 - "$WORK" "$REPEATS" "$RUN_SECONDS" "$LOAD_BEFORE" "$(cut -d' ' -f1-3 /proc/loadavg)" <<'PY'
import re, statistics, sys
work, repeats, run_s, load0, load1 = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), sys.argv[4], sys.argv[5]
# "t = 1.000 s (frame at 1.000 s) -> .../frame_t01.000s.png (0.17 s)": one per frame.
def frames(look):
    sets = [[float(x) for x in re.findall(r"\(([0-9.]+) s\)$", open(f"{work}/{look}{i}.log").read(), re.M)]
            for i in range(1, repeats + 1)]
    walls = [float(b) - float(a) for a, b in (open(f"{work}/{look}{i}.wall").read().split() for i in range(1, repeats + 1))]
    fixed = statistics.median(w - sum(s) for w, s in zip(walls, sets))
    per_frame = [t for s in sets for t in s]
    return statistics.median(per_frame), len(per_frame), ", ".join(f"{statistics.median(s):.3f}" for s in sets), fixed
med, count, set_medians, fixed = frames("spheres")
mesh_med, mesh_count, mesh_sets, mesh_fixed = frames("mesh")
# "151 frames at 10 frames/s -> FILE (17.9 s, 16.7 s drawing)"
n, total, drawing = re.search(r"^(\d+) frames at .*\(([0-9.]+) s, ([0-9.]+) s drawing\)", open(f"{work}/video.log").read(), re.M).groups()
n, total, drawing = int(n), float(total), float(drawing)
video20 = 201 * total / n
print("| rendering, 310-potato baseline, 1280 x 720, one core | value |")
print("|---|---|")
print(f"| PNG frame, median of {count} ({repeats} sets; set medians {set_medians}) | {med:.3f} s = {1 / med:.1f} frames/s |")
print(f"| PNG frame, --potatoes mesh, median of {mesh_count} (set medians {mesh_sets}) | {mesh_med:.3f} s = {1 / mesh_med:.1f} frames/s |")
print(f"| fixed cost of a command (median over sets): spheres, mesh | {fixed:.2f} s, {mesh_fixed:.2f} s |")
print(f"| video, {n} frames | {total:.1f} s ({total / n:.3f} s a frame, of which drawing {drawing / n:.3f} s) |")
print(f"| 20 s video at the 0.1 s interval (201 frames, scaled) | {video20:.1f} s |")
print(f"| share against the {run_s:g} s run | adds {100 * video20 / run_s:.0f} % ({100 * video20 / (run_s + video20):.0f} % of run + video) |")
print(f"\nload average before {load0}, after {load1}")
PY

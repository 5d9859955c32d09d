#!/bin/bash
# scenes/paper/screening/design.py: a Latin hypercube (every parameter's range cut into POINTS strata, each
# used once), the same for the same seed, and the keys that follow from others (II's height from the top
# run's rise, the fill region inside the box's walls) written as screen.sh lines.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
design="$here/../../scenes/paper/screening/design.py"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
python3 "$design" --points 8 --replicates 2 --seed 3 > "$dir/a.txt"
python3 "$design" --points 8 --replicates 2 --seed 3 > "$dir/b.txt"
python3 "$design" --points 8 --replicates 2 --seed 4 > "$dir/c.txt"
cmp -s "$dir/a.txt" "$dir/b.txt" || { echo "FAILED: the same seed gave another design" >&2; exit 1; }
cmp -s "$dir/a.txt" "$dir/c.txt" && { echo "FAILED: another seed gave the same design" >&2; exit 1; }
python3 - "$design" "$dir/a.txt" <<'PY'
import importlib.util, math, re, sys
spec = importlib.util.spec_from_file_location("design", sys.argv[1])
design = importlib.util.module_from_spec(spec)
spec.loader.exec_module(design)
lines = open(sys.argv[2]).read().splitlines()
runs = [l for l in lines if l and not l.startswith("#")]
assert len(runs) == 16, f"8 points x 2 replicates, got {len(runs)} runs"
points = {}
for l in runs:
    name, rest = l.split(" ", 1)
    m = re.fullmatch(r"lhs3_p(\d\d)_r([12])", name)
    assert m, f"run name {name}"
    sets = dict(s.split("=", 1) for s in re.findall(r"--set (\S+)", rest))
    assert sets["simulation.seed"] == m.group(2), l
    points.setdefault(m.group(1), sets)
assert len(points) == 8
def number(text): return float(text)
def pair(text): return [float(v) for v in text.strip("[]").split(",")]
values = {"sprocket_i_x": [], "box_width": [], "box_rear": [], "floor_slope_deg": [], "end_plate_lip": [],
          "small_spoon_offset": [], "top_run_rise_deg": []}
for sets in points.values():
    i = pair(sets["device.chain.sprockets[1].centre"]); ii = pair(sets["device.chain.sprockets[2].centre"])
    values["sprocket_i_x"].append(i[0])
    values["top_run_rise_deg"].append(math.degrees(math.atan2(ii[1] - i[1], ii[0] - i[0])))
    w = number(sets["device.layout.box_width"]); rear = number(sets["device.layout.box_rear"])
    values["box_width"].append(w); values["box_rear"].append(rear)
    values["floor_slope_deg"].append(number(sets["device.layout.floor_slope_deg"]))
    values["end_plate_lip"].append(number(sets["device.spoons.dimensions.end_plate_lip"]))
    values["small_spoon_offset"].append(number(sets["device.spoons.dimensions.small_spoon_offset"]))
    lo = pair(sets["fill[0].region.lo"]); hi = pair(sets["fill[0].region.hi"])
    assert abs(lo[1] + (w / 2 - 0.01)) < 1e-3 and abs(hi[1] - (w / 2 - 0.01)) < 1e-3, "fill sides 10 mm inside the walls"
    assert abs(lo[0] - (rear + 0.03)) < 1e-3, "fill rear 30 mm inside the rear wall"
# The strata, on the design's own values (the lines round them to 4 decimals, which can cross an edge).
import random
lhs = design.latin_hypercube(8, random.Random(3))
for name, (low, high, _, _) in design.PARAMETERS.items():
    strata = sorted(int((v - low) / (high - low) * 8) for v in lhs[name])
    assert strata == list(range(8)), f"{name}: strata {strata}, not one value in each of 8"
    written = sorted(values[name])
    assert all(abs(a - b) <= 1e-3 * (high - low) + 1e-4 for a, b in zip(sorted(lhs[name]), written)), name
print("ok")
PY

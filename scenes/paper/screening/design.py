#!/usr/bin/env python3
"""A Latin-hypercube design over the device's free dimensions (issue #17 item 4), written as a variants
list for screen.sh (one `NAME --set key=value ...` line a run) on scenes/paper/candidate_leaning_run.yaml.

    python3 scenes/paper/screening/design.py --points 20 --replicates 3 --seed 1 > out/lhs.txt
    SCENE=../candidate_leaning_run.yaml scenes/paper/screening/screen.sh out/lhs.txt out/lhs

Each of the POINTS design points has, for every parameter, a value in a stratum of its own: the range is cut
into POINTS equal strata and every stratum is used once (McKay, Beckman and Conover 1979), in an order
drawn from SEED. Points are named lhs<SEED>_p<K>, runs lhs<SEED>_p<K>_r<R> with simulation.seed R, so
summarise.py gives the mean per point. The design is the same for the same SEED and POINTS.

The ranges are what the paper allows (it gives none of these dimensions; docs/device.md has the screening
that set them). Some keys follow from others, as the scene needs them:
  - sprocket II's height keeps the top run's rise (the parameter is the rise, not the height);
  - the guard round III starts where the leaning run lets it, 185 deg + 240 deg/m times the lean (fitted
    to the least starts the load named for I at x = -0.05 to -0.225 m); a start it still refuses makes
    that run fail, which summarise.py lists: the design cannot be built;
  - the fill region follows the box: its rear 0.03 m inside the rear wall, its sides 0.01 m inside the
    walls.
Designs the single-seed bench rules out can be dropped first with --filter (one bench run a point, about
10 s each): a point whose spoons deliver fewer than --min-single of 100 lone seeds is written as a comment.
"""
import argparse
import math
import random
import re
import subprocess
import sys

# name: (low, high, unit, why the range)
PARAMETERS = {
    "sprocket_i_x": (-0.25, -0.05, "m", "I's x: from the baseline's upright run to a 40 deg lean; past -0.25 the separator cannot be built"),
    "top_run_rise_deg": (22.0, 34.0, "deg", "the top run's rise I to II: extras slide off it (16 deg keeps them, docs/device.md)"),
    "box_width": (0.28, 0.40, "m", "the seed box across: wider than four potatoes, up to a planter hopper's width"),
    "box_rear": (-0.95, -0.70, "m", "x of the box's rear wall: its length behind the chain"),
    "floor_slope_deg": (25.0, 40.0, "deg", "the floor's fall towards the chain; 15 deg starves the spoons"),
    "end_plate_lip": (0.03, 0.07, "m", "the large spoon's end plate past its rims: up to a potato's thickness"),
    "small_spoon_offset": (0.020, 0.040, "m", "the cup's centre ahead of the trough's rims"),
}
SPROCKET_I_Z = 0.74  # m, kept: the rising run's height is set by the box, not a free parameter here
SPROCKET_II_X = 0.17  # m


def latin_hypercube(points, rng):
    """{name: [value of point 0, 1, ...]}: each parameter's strata in an order of its own."""
    design = {}
    for name, (low, high, _, _) in PARAMETERS.items():
        strata = list(range(points))
        rng.shuffle(strata)
        design[name] = [low + (high - low) * (s + rng.random()) / points for s in strata]
    return design


def overrides(values):
    """The --set list that makes the candidate scene this design point."""
    i_x = values["sprocket_i_x"]
    ii_z = SPROCKET_I_Z + (SPROCKET_II_X - i_x) * math.tan(math.radians(values["top_run_rise_deg"]))
    guard = 185.0 + 240.0 * max(0.0, -0.05 - i_x)
    half = 0.5 * values["box_width"] - 0.01
    rear = values["box_rear"] + 0.03
    return [
        f"device.chain.sprockets[1].centre=[{i_x:.4f},{SPROCKET_I_Z}]",
        f"device.chain.sprockets[2].centre=[{SPROCKET_II_X},{ii_z:.4f}]",
        f"device.layout.guard_start_deg={guard:.1f}",
        f"device.layout.box_width={values['box_width']:.4f}",
        f"device.layout.box_rear={values['box_rear']:.4f}",
        f"device.layout.floor_slope_deg={values['floor_slope_deg']:.2f}",
        f"fill[0].region.lo=[{rear:.4f},{-half:.4f},0.45]",
        f"fill[0].region.hi=[-0.22,{half:.4f},1.40]",
        f"device.spoons.dimensions.end_plate_lip={values['end_plate_lip']:.4f}",
        f"device.spoons.dimensions.small_spoon_offset={values['small_spoon_offset']:.4f}",
    ]


def single_seed_share(bench, scene, sets):
    """(lone seeds delivered of 100 by `spudsim_bench bridging`, None) or (None, why it failed)."""
    command = [bench, "bridging", scene, "--spoons", "100"]
    for s in sets:
        command += ["--set", s]
    done = subprocess.run(command, capture_output=True, text=True)
    match = re.search(r'"single": (\d+), "missed": \d+, "multiple": \d+, "seeds": \d+, "delivered": \d+, "blow_up": (\w+)', done.stdout)
    if done.returncode != 0 or not match:
        lines = (done.stderr or done.stdout).strip().splitlines()
        return None, lines[-1] if lines else f"exit status {done.returncode}"
    if match.group(2) != "false":
        return None, "a pinch stopped the bench (the blow-up guard)"
    return int(match.group(1)), None


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--points", type=int, default=20)
    parser.add_argument("--replicates", type=int, default=3)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--filter", metavar="SPUDSIM_BENCH", help="run the single-seed bench on each point first")
    parser.add_argument("--scene", default="scenes/paper/candidate_leaning_run.yaml", help="for --filter")
    parser.add_argument("--min-single", type=int, default=95, help="lone seeds of 100 a point must deliver")
    args = parser.parse_args(argv)
    if args.points < 2 or args.replicates < 1:
        parser.error("--points must be at least 2 and --replicates at least 1")
    design = latin_hypercube(args.points, random.Random(args.seed))
    print(f"# design.py --points {args.points} --replicates {args.replicates} --seed {args.seed}")
    for name, (low, high, unit, why) in PARAMETERS.items():
        print(f"#   {name} {low:g}-{high:g} {unit}: {why}")
    for k in range(args.points):
        values = {name: design[name][k] for name in PARAMETERS}
        sets = overrides(values)
        name = f"lhs{args.seed}_p{k:02d}"
        described = ", ".join(f"{n} {v:.4g}" for n, v in values.items())
        if args.filter:
            share, failure = single_seed_share(args.filter, args.scene, sets)
            if share is None or share < args.min_single:
                why = failure if share is None else f"{share} of 100 lone seeds"
                print(f"# {name} ruled out by the single-seed bench: {why} ({described})")
                continue
            described += f"; single-seed bench {share} of 100"
        print(f"# {name}: {described}")
        for r in range(1, args.replicates + 1):
            print(f"{name}_r{r} --set simulation.seed={r} " + " ".join(f"--set {s}" for s in sets))


if __name__ == "__main__":
    main(sys.argv[1:])

#!/usr/bin/env python3
"""The chain-speed curve from a `spudsim sweep ... --param device.chain.speed` folder's sweep.csv: per
level, the mean D, M1 and multiple rate over the runs that finished, with their range and the runs' count.
Each run's numbers are read from the summary.json in its folder (the csv's `folder` column), so a run
redone into its folder counts as redone. Standard library only.

    python3 scenes/paper/chain_speed_curve.py out/chain_speed_curve/sweep.csv
"""
import csv
import json
import os
import sys
from collections import defaultdict


def main(path):
    levels = defaultdict(list)
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            summary = os.path.join(row["folder"], "summary.json")
            if not os.path.exists(summary):
                continue  # a run that failed
            with open(summary) as s:
                j = json.load(s)
            if "D" not in j:
                continue  # too short for rates
            levels[float(row["value"])].append(j)
    if not levels:
        sys.exit(f"{path}: no run with D")
    print(f"{'chain m/s':>9} {'runs':>4} {'passages':>8} {'D %':>6} {'(range)':>13} {'M1 %':>6} {'(range)':>13} "
          f"{'mult %':>6} {'picks':>5}")
    for speed in sorted(levels):
        rows = levels[speed]
        def column(name):
            return [float(r[name]) for r in rows if name in r]
        d, m1, mult = column("D"), column("M1"), column("multiple")
        picks, passages = column("mean_picked_per_large_spoon"), column("complete_passages")
        mean = lambda v: sum(v) / len(v) if v else float("nan")
        print(f"{speed:9.2f} {len(rows):4d} {mean(passages):8.0f} {mean(d):6.1f} ({min(d):5.1f}-{max(d):5.1f}) "
              f"{mean(m1):6.1f} ({min(m1):5.1f}-{max(m1):5.1f}) {mean(mult):6.1f} {mean(picks):5.2f}")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])

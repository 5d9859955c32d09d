#!/usr/bin/env python3
"""95 % prediction intervals for one of the paper's series of 32 spoons, from screening runs (screen.sh).

The paper reports each level of its sweeps as one series of 32 consecutive spoons: the seeds the large
spoon takes (picks, mean over the 32), the spoons empty after collecting (eC) and after clearing, i.e.
after the bridging stage (eB), and the passages that delivered nothing (M1 x 32). A model's prediction
for such a series is the spread of the same numbers over windows of 32 consecutive passages of its own
runs: a run is drawn with equal weight (so the spread between runs counts, and a long run does not
outweigh a short one), then every window of 32 consecutive passages in it. The interval is the 2.5 and
97.5 percentiles of that mixture. Each count uses the passages where its stage was counted, in the order
the spoons collected (a restart's earlier passages are not in the run); M1 uses the complete ones.

    PYTHONPATH=python python3 scenes/paper/screening/series_intervals.py OUT [VARIANT=picks,eC,eB,M1 ...]

OUT holds one folder per run (NAME_rN/results.h5, as screen.sh writes); runs are grouped by NAME. Each
VARIANT=... gives the paper's four numbers for that variant (nan where the paper gives none); the table
then marks each one inside (yes) or outside (no) the model's interval. Needs numpy and h5py (the spudsim reader in python/).
"""
import os
import re
import sys

import numpy as np

SERIES = 32
METRICS = ("picks", "eC", "eB", "M1")


def window_values(values, size=SERIES, mean=False):
    """Sum (or mean) of every window of `size` consecutive values; none when there are fewer."""
    v = np.asarray(values, float)
    if len(v) < size:
        return np.zeros(0)
    c = np.concatenate(([0.0], np.cumsum(v)))
    sums = c[size:] - c[:-size]
    return sums / size if mean else sums


def run_series(held, complete):
    """Per metric, the values of every window of 32 passages in one run: held is (passages x 4) counts
    after each stage (-1 where not counted), complete marks the passages whose delivery was counted."""
    held = np.asarray(held, int).reshape(-1, 4)
    complete = np.asarray(complete, bool)
    collected = held[held[:, 0] >= 0, 0]
    bridged = held[held[:, 1] >= 0, 1]
    delivered = held[complete & (held[:, 3] >= 0), 3]
    return {
        "picks": window_values(collected, mean=True),
        "eC": window_values(collected == 0),
        "eB": window_values(bridged == 0),
        "M1": window_values(delivered == 0),
    }


def interval(per_run, level=0.95):
    """Percentiles of the mixture of runs' windows, each run weighted equally: (low, median, high)."""
    runs = [w for w in per_run if len(w)]
    if not runs:
        return (float("nan"),) * 3
    values = np.concatenate(runs)
    weights = np.concatenate([np.full(len(w), 1.0 / len(w)) for w in runs])
    order = np.argsort(values, kind="stable")
    values, cum = values[order], np.cumsum(weights[order]) / len(runs)
    at = lambda q: float(values[min(np.searchsorted(cum, q, side="left"), len(values) - 1)])
    return at(0.5 * (1.0 - level)), at(0.5), at(0.5 + 0.5 * level)


def read_run(folder):
    from spudsim import open_results  # python/ on PYTHONPATH
    p = open_results(os.path.join(folder, "results.h5")).device.passages
    if not len(p):
        return None
    order = np.argsort(p["collect_time"], kind="stable")
    return np.asarray(p["held"])[order], np.asarray(p["complete"])[order]


def main(argv):
    if not argv:
        sys.exit(__doc__)
    out, papers = argv[0], {}
    for arg in argv[1:]:
        name, _, values = arg.partition("=")
        numbers = [float(x) for x in values.split(",")]
        if len(numbers) != len(METRICS):
            sys.exit(f"series_intervals.py: {arg}: expected {name}=picks,eC,eB,M1 (four numbers)")
        papers[name] = dict(zip(METRICS, numbers))
    groups = {}
    for name in sorted(os.listdir(out)):
        if os.path.isfile(os.path.join(out, name, "results.h5")):
            groups.setdefault(re.sub(r"_r\d+$", "", name), []).append(os.path.join(out, name))
    if not groups:
        sys.exit(f"series_intervals.py: no run folder with a results.h5 in {out}")
    print(f"{'variant':24s} {'runs':>4s}  " + "  ".join(f"{m + ' [95 % for 32 spoons]':>28s}" for m in METRICS))
    for variant, folders in groups.items():
        series = [run_series(*r) for r in map(read_run, folders) if r is not None]
        cells = []
        for m in METRICS:
            lo, mid, hi = interval([s[m] for s in series])
            cell = f"{mid:5.2f} [{lo:5.2f}, {hi:5.2f}]" if m == "picks" else f"{mid:4.0f} [{lo:3.0f}, {hi:3.0f}]"
            if variant in papers and not np.isnan(papers[variant][m]):
                x = papers[variant][m]
                cell += f" {x:5.2f} {'yes' if lo <= x <= hi else 'no '}"
            cells.append(f"{cell:>28s}")
        print(f"{variant:24s} {len(series):4d}  " + "  ".join(cells))
    print("(cells: model median [2.5 %, 97.5 %] over windows of 32 consecutive passages; then the paper's value, "
          "inside or not)")


if __name__ == "__main__":
    main(sys.argv[1:])

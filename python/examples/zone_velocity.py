#!/usr/bin/env python3
"""The paper's Fig 11 from a metering run: the mean speed of the potatoes in the activity zone over time.

    /usr/bin/python3 python/examples/zone_velocity.py out/baseline --out zone_velocity.png
    /usr/bin/python3 python/examples/zone_velocity.py out/baseline --csv zone_velocity.csv

Two series: the activity sensor's samples (/device/activity mean_speed, as `spudsim plot` draws
zone_velocity.png), and the same zone recomputed from the saved frames (the potatoes whose centre is in
/sensor_zones activity_zone, their mean |velocity|): one point per frame, at the frames' interval.

The PNG needs matplotlib (Debian: apt-get install python3-matplotlib, about 330 MB with what it pulls in);
--csv writes the figure's data with numpy and h5py only.
"""
import argparse
import csv
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))  # python/, the package
import spudsim  # noqa: E402


def series(run):
    """[(label, times s, mean speeds m/s)]: the sensor's, then the frames' in the same box."""
    r = run.results
    if r.device is None:
        raise spudsim.ResultsError(f"{r.path}: no /device group (not a metering run)")
    zone = r.zone("activity_zone")
    times, speeds = [], []
    for f in r.frames(fields=("position", "velocity")):
        inside = zone.contains(f.position)
        times.append(f.time)
        speeds.append(np.linalg.norm(f.velocity[inside], axis=1).mean() if inside.any() else 0.0)
    a = r.device.activity
    return [("activity sensor", a.time, a.mean_speed), ("frames in activity_zone", np.array(times), np.array(speeds))]


def write_csv(path, lines):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["series", "time_s", "mean_speed_m_s"])
        for label, t, v in lines:
            w.writerows((label, repr(float(a)), repr(float(b))) for a, b in zip(t, v))


def write_png(path, lines, title):
    try:
        import matplotlib
    except ImportError:
        sys.exit("zone_velocity.py: the PNG needs matplotlib (apt-get install python3-matplotlib); "
                 "or write the data with --csv FILE")
    matplotlib.use("Agg")  # no display
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for (label, t, v), style in zip(lines, ("-", "o")):
        ax.plot(t, v, style, label=label)
    ax.set(xlabel="time (s)", ylabel="mean speed in the activity zone (m/s)", title=title)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=150)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("run", help="output folder of `spudsim run` (or its results.h5)")
    p.add_argument("--out", help="PNG to write (needs matplotlib)")
    p.add_argument("--csv", help="CSV of the figure's data to write")
    args = p.parse_args()
    if not (args.out or args.csv):
        p.error("give --out FILE.png, --csv FILE.csv or both")
    try:
        with spudsim.open_run(args.run) as run:
            lines = series(run)
            title = f"{run.results.header.scene_name}: Fig 11, zone velocity"
    except spudsim.ResultsError as e:
        sys.exit(f"error: {e}")
    if args.csv:
        write_csv(args.csv, lines)
    if args.out:
        write_png(args.out, lines, title)


if __name__ == "__main__":
    main()

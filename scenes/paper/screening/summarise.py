"""One line per screening run (screen.sh) and the means per variant, from each run's summary.json.

D, M1 and the multiple rate are over the complete passages (the paper's definitions: exactly one, no
seed, more than one seed delivered); eC and eB are empty spoons per 32 after collecting and after
bridging; strays are deliveries that belong to no passage; maxJ and p95 are the largest and the 95th
percentile of each potato's largest impact; stopped marks a run the blow-up guard ended. mC, mB, mK and
mT split M1 by where each miss arose (summary.json "misses_by_stage"): the spoon left the bed empty (I),
lost its seed over sprocket I and the top run (II), had no seed in its carrying cell (III), or carried
one that did not reach the outlet with it (IV); in % of the complete passages, NaN for runs made before
spudsim wrote that key."""
import collections
import json
import os
import re
import sys


def stopped_by_guard(g):
    """The guard stops a run at its first step past a limit, so a largest value at the limit marks it."""
    return bool(g) and (g["largest_overlap_fraction"] >= g["max_overlap"] or g["largest_speed"] >= g["max_speed"])


def row(summary):
    sp = summary["seeds_per_passage"]
    n = len(sp)
    single = sum(1 for s in sp if s == 1)
    empty = sum(1 for s in sp if s == 0)
    im = summary["impacts"]
    return {
        "n": n,
        "D": 100.0 * single / n if n else float("nan"),
        "M1": 100.0 * empty / n if n else float("nan"),
        "mult": 100.0 * (n - single - empty) / n if n else float("nan"),
        "picks": summary.get("mean_picked_per_large_spoon", float("nan")),
        "eC": summary.get("missing_per_32_after_collecting", float("nan")),
        "eB": summary.get("missing_per_32_after_bridging", float("nan")),
        "strays": summary["strays"],
        "maxJ": im["max_energy_J"],
        "p95": im["p95_max_energy_J"],
        "stopped": stopped_by_guard(summary.get("guard", {})),
        **miss_stages(summary, n),
    }


def miss_stages(summary, n):
    stages = summary.get("misses_by_stage")
    keys = {"mC": "collecting", "mB": "bridging", "mK": "carrying", "mT": "throwing"}
    if not stages or not n:
        return {k: float("nan") for k in keys}
    return {k: 100.0 * stages[name] / n for k, name in keys.items()}


def main(out):
    runs = {}
    for name in sorted(os.listdir(out)):
        path = os.path.join(out, name, "summary.json")
        if os.path.isfile(path):
            with open(path) as f:
                runs[name] = row(json.load(f))
    keys = ["D", "M1", "mult", "mC", "mB", "mK", "mT", "picks", "eC", "eB", "strays", "maxJ", "p95"]
    print("run".ljust(30) + " n  " + " ".join(k.rjust(6) for k in keys))
    for name, r in runs.items():
        print(name.ljust(30) + f"{r['n']:3d} " + " ".join(f"{r[k]:6.2f}" for k in keys) + (" stopped" if r["stopped"] else ""))
    groups = collections.defaultdict(list)
    for name, r in runs.items():
        groups[re.sub(r"_r\d+$", "", name)].append(r)
    print("\nvariant (mean over runs)".ljust(30) + " runs " + " ".join(k.rjust(6) for k in keys))
    for g, rs in groups.items():
        means = [sum(r[k] for r in rs) / len(rs) if k != "maxJ" else max(r[k] for r in rs) for k in keys]
        print(g.ljust(30) + f"{len(rs):4d}  " + " ".join(f"{m:6.2f}" for m in means))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/screening")

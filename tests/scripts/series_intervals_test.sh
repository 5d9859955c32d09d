#!/bin/bash
# scenes/paper/screening/series_intervals.py on hand-made passages: sums over windows of 32 consecutive
# passages, the stages' counts taken only where counted, and runs weighted equally in the interval (a run
# with few windows still sets the tail, where pooling the windows would drown it).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
# Debian's python3-numpy under /usr/bin/python3 (another python3 may come first on PATH).
PYTHONDONTWRITEBYTECODE=1 PYTHONPATH="$here/../../scenes/paper/screening" /usr/bin/python3 - <<'PY'
import numpy as np
import series_intervals as si

w = si.window_values([1] * 10 + [0] * 30)          # 40 values: 9 windows of 32
assert list(w) == [10, 9, 8, 7, 6, 5, 4, 3, 2], w
assert len(si.window_values([1] * 31)) == 0         # fewer than 32: no series
assert np.allclose(si.window_values([2] * 32, mean=True), [2.0])

# 40 passages: the first two not counted past collecting (-1), then 19 that kept one seed to the end and
# 19 that lost it at bridging; the last one not complete.
held = np.array([[0, -1, -1, -1], [3, -1, -1, -1]] + [[2, 1, 1, 1]] * 19 + [[1, 0, 0, 0]] * 19)
complete = np.array([True] * 39 + [False])
s = si.run_series(held, complete)
assert len(s["picks"]) == 9 and np.isclose(s["picks"][0], (0 + 3 + 38 + 11) / 32), s["picks"]
assert np.isclose(s["picks"][-1], (13 * 2 + 19) / 32), s["picks"]
assert list(s["eC"]) == [1] + [0] * 8, s["eC"]          # the first passage left the bed empty
assert list(s["eB"]) == list(range(13, 20)), s["eB"]   # 38 bridged: 19 held a seed, then 19 empty
assert list(s["M1"]) == list(range(13, 19)), s["M1"]   # 37 complete and counted: 19 delivered, 18 not

# Run A: 100 windows at 0; run B: 2 windows at 10. Pooled, B's windows are 2 % of all, inside the 2.5 %
# tail; weighted by run they are half the mass, so the upper bound is 10 and the median 0.
lo, mid, hi = si.interval([np.zeros(100), np.full(2, 10.0)])
assert (lo, mid, hi) == (0.0, 0.0, 10.0), (lo, mid, hi)
assert all(np.isnan(x) for x in si.interval([np.zeros(0)]))
print("ok")
PY

"""Trajectories by id: NaN where a potato is absent, continuous where it is present."""
import numpy as np

import spudsim


def test_potatoes_added_by_the_fill_are_nan_before(fill_run):
    with spudsim.open_results(fill_run / "results.h5") as r:
        tr = r.trajectories(("position", "velocity"))
        counts = r.counts
        ids = [r.frame(k, ("id",)).id for k in range(len(r))]
    assert counts[0] < counts[1] < counts[2]  # the fill adds a pass every 0.1 s
    assert len(tr.ids) == counts.max() and (tr.present.sum(axis=1) == counts).all()
    added = np.setdiff1d(ids[1], ids[0])[0]  # a potato of the second pass
    p = tr.of(added)
    assert np.isnan(p[0]).all() and np.isfinite(p[1:]).all()
    assert np.isnan(tr.of(added, "velocity")[0]).all()
    j = tr.column(added)
    assert not tr.present[0, j] and tr.present[1:, j].all()
    assert tr.template_id[j] in (0, 1, 2)


def test_delivered_potatoes_are_nan_after_the_outlet(meter_run):
    with spudsim.open_results(meter_run / "results.h5") as r:
        tr = r.trajectories()
        deliveries = r.device.deliveries
    assert len(deliveries) > 0
    for potato, t in zip(deliveries.id, deliveries.time):
        p = tr.of(potato)
        gone = tr.times > t
        assert np.isnan(p[gone]).all() and np.isfinite(p[~gone]).all()
        # its last position seen is above the outlet plane it then crossed (z falls while delivered)
        assert p[~gone][-1, 2] >= deliveries.position[list(deliveries.id).index(potato), 2]


def test_trajectories_are_continuous(meter_run):
    """Between frames a potato moves at most the run's largest speed times the interval (the blow-up
    guard's record in summary.json). Matching rows instead of ids breaks this after a removal."""
    with spudsim.open_run(meter_run) as run:
        r, largest = run.results, run.summary["guard"]["largest_speed"]
        tr = r.trajectories()
        a, b = r.frame(4), r.frame(5)
    step = np.linalg.norm(np.diff(tr["position"], axis=0), axis=2)  # (k-1) x m, NaN where absent at either end
    bound = np.broadcast_to(largest * np.diff(tr.times)[:, None] * (1 + 1e-9), step.shape)
    both = np.isfinite(step)
    assert both.sum() > 0.9 * step.size
    assert (step[both] <= bound[both]).all()
    assert len(a) != len(b)  # a removal between frames 4 and 5 shifts the rows after it
    n = min(len(a), len(b))
    by_row = np.linalg.norm(b.position[:n] - a.position[:n], axis=1)
    assert by_row.max() > largest * (b.time - a.time)


def test_unknown_id_is_named(box_run):
    with spudsim.open_results(box_run / "results.h5") as r:
        tr = r.trajectories()
    assert list(tr.ids) == list(range(30)) and tr.present.all()
    try:
        tr.of(12345)
    except KeyError as e:
        assert "12345" in str(e)
    else:
        raise AssertionError("an id in no frame was accepted")

"""Frames as arrays, their times and counts, against what the run says of itself."""
import numpy as np
import pytest

import spudsim


def test_box_frames_follow_the_output_interval(box_run):
    with spudsim.open_results(box_run / "results.h5") as r:
        h, times, counts = r.header, r.times, r.counts
        frames = list(r.frames())
    assert len(frames) == round(h.duration / h.output_interval) + 1 == 7
    assert np.allclose(times, np.arange(7) * h.output_interval, atol=h.dt)
    assert [f.time for f in frames] == list(times)
    assert list(counts) == [30] * 7  # scenes/default.yaml: 30 clumps, no fill, no sink
    for f in frames:
        assert f.complete and len(f) == 30
        assert f.id.dtype == np.uint64 and f.position.shape == (30, 3) and f.orientation.shape == (30, 4)
        assert np.allclose(np.linalg.norm(f.orientation, axis=1), 1.0, atol=1e-9)  # unit quaternions
        assert f.parts.position.shape == (5, 3) and f.chain_joints is None  # not a metering run
    assert frames[0].step == 0 and frames[-1].step == round(h.duration / h.dt)
    # dropped under gravity: the clumps fall, none below the floor (z = 0) by more than a radius
    assert frames[-1].position[:, 2].mean() < frames[0].position[:, 2].mean()
    assert frames[-1].position[:, 2].min() > -0.05


def test_frame_fields_can_be_chosen(box_run):
    with spudsim.open_results(box_run / "results.h5") as r:
        f = r.frame(-1, fields=("id", "velocity"))
        assert f.index == 6 and f.position is None and f.velocity.shape == (30, 3)
        with pytest.raises(ValueError, match="unknown frame fields"):
            r.frame(0, fields=("speed",))


def test_metering_frames_match_summary(meter_run):
    with spudsim.open_run(meter_run) as run:
        r, s = run.results, run.summary
        first, last = r.frame(0), r.frame(-1)
        counts = r.counts
        device = r.device
        h = r.header
    assert s["scene"] == h.scene_file and s["seed"] == h.seed and s["spudsim_version"] == h.spudsim_version
    assert last.step - first.step == s["steps"]  # the restart's first frame is its checkpoint's state
    assert first.time == pytest.approx(1.0, abs=h.dt) and last.time == pytest.approx(1.6, abs=h.dt)
    assert last.chain_joints.shape == (72, 3)  # a 72-link chain
    # The outlet removes the delivered potatoes (the lost ones too); nothing is added after the fill ends.
    assert counts[0] - counts[-1] == s["deliveries"] + s["lost"] > 0
    assert set(first.id) - set(last.id) == set(device.deliveries.id.tolist())
    assert set(last.id) <= set(first.id)
    assert np.all(np.diff(counts) <= 0)

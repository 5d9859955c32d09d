"""The Python reader and the C++ ResultsReader read the same numbers from the same file.

C++ side: `spudsim export` (the /device series and /impacts as CSV, shortest round-trip numbers),
`spudsim zone` (frames reduced in a box, 17 digits) and summary.json (written from the run's sensors).
"""
import csv

import numpy as np
import pytest

import spudsim
from conftest import spudsim as cli


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array(rows[1:], dtype=float).reshape(-1, len(rows[0]))


@pytest.fixture(scope="module")
def exported(executable, meter_run, tmp_path_factory):
    out = tmp_path_factory.mktemp("export")
    cli(executable, "export", meter_run / "results.h5", "--out", out)
    return {name: read_csv(out / f"{name}.csv")
            for name in ("activity", "clearing", "passages", "deliveries", "loads", "impacts")}


@pytest.fixture(scope="module")
def meter(meter_run):
    with spudsim.open_run(meter_run) as run:
        yield run


def columns(exported, name):
    header, values = exported[name]
    return {h: values[:, i] for i, h in enumerate(header)}


def test_activity_and_clearing(exported, meter):
    d = meter.results.device
    a, c = columns(exported, "activity"), columns(exported, "clearing")
    assert len(d.activity) == len(a["time_s"]) > 0
    np.testing.assert_array_equal(d.activity.time, a["time_s"])
    np.testing.assert_array_equal(d.activity.count, a["count"])
    np.testing.assert_array_equal(d.activity.mean_speed, a["mean_speed_m_s"])
    np.testing.assert_array_equal(d.activity.mean_angular_speed, a["mean_angular_speed_rad_s"])
    np.testing.assert_array_equal(d.clearing.time, c["time_s"])
    np.testing.assert_array_equal(d.clearing.entries, c["entries"])


def test_passages_and_deliveries(exported, meter):
    d = meter.results.device
    p, v = columns(exported, "passages"), columns(exported, "deliveries")
    assert len(d.passages) == len(p["passage"]) > 0 and len(d.deliveries) == len(v["id"]) > 0
    np.testing.assert_array_equal(d.passages.assembly, p["assembly"])
    np.testing.assert_array_equal(d.passages.lap, p["lap"])
    np.testing.assert_array_equal(d.passages.collect_time, p["collect_time_s"])
    np.testing.assert_array_equal(d.passages.held, np.column_stack([p[f"held_{s}"] for s in ("I", "II", "III", "IV")]))
    np.testing.assert_array_equal(d.passages.complete, p["complete"])
    np.testing.assert_array_equal(d.deliveries.id, v["id"])
    np.testing.assert_array_equal(d.deliveries.passage, v["passage"])
    np.testing.assert_array_equal(d.deliveries.time, v["time_s"])
    np.testing.assert_array_equal(d.deliveries.position, np.column_stack([v["x_m"], v["y_m"], v["z_m"]]))
    np.testing.assert_array_equal(d.deliveries.velocity, np.column_stack([v["vx_m_s"], v["vy_m_s"], v["vz_m_s"]]))
    np.testing.assert_array_equal(d.deliveries.landing_time, v["landing_time_s"])
    np.testing.assert_array_equal(d.deliveries.ground_x, v["ground_x_m"])


def test_loads_in_part_order(exported, meter):
    r = meter.results
    header, values = exported["loads"]
    names = [p.name for p in r.parts]
    # C++ names the columns by /parts/<k> in numeric k order: the Python order must be the same
    assert header[3::6] == [f"{n}_fx_N" for n in names]
    loads = r.device.loads
    np.testing.assert_array_equal(loads.time, values[:, 0])
    np.testing.assert_array_equal(loads.drive_torque, values[:, 1])
    np.testing.assert_array_equal(loads.drive_power, values[:, 2])
    per_part = values[:, 3:].reshape(len(loads), len(names), 6)
    np.testing.assert_array_equal(loads.force, per_part[:, :, :3])
    np.testing.assert_array_equal(loads.torque, per_part[:, :, 3:])


def test_impacts(exported, meter):
    header, values = exported["impacts"]
    i = meter.results.impacts
    assert header[0] == "id" and len(i) == len(values) > 0
    for k, name in enumerate(["id", "impacts", "part_impacts", "max_energy", "total_energy", "part_energy",
                              "max_speed"]):
        np.testing.assert_array_equal(i[name], values[:, k], err_msg=name)


@pytest.mark.parametrize("which", ["box", "meter"])
def test_zone_command_reads_the_same_frames(which, executable, box_run, meter_run, tmp_path):
    """`spudsim zone` reduces every frame in a box with the C++ reader; the same from Python's frames."""
    path = (box_run if which == "box" else meter_run) / "results.h5"
    with spudsim.open_results(path) as r:
        zone = r.zone("activity_zone") if which == "meter" else spudsim.Zone("box", np.array([-0.1, -0.2, 0.0]),
                                                                             np.array([0.2, 0.2, 0.1]))
        frames = list(r.frames())
    cli(executable, "zone", path, "--lo", ",".join(repr(float(x)) for x in zone.lo),
        "--hi", ",".join(repr(float(x)) for x in zone.hi),
        "--out", tmp_path / "zone.csv")
    header, cpp = read_csv(tmp_path / "zone.csv")
    assert header == ["time_s", "count", "mean_speed_m_s", "mean_angular_speed_rad_s"] and len(cpp) == len(frames)
    for f, (time, count, speed, spin) in zip(frames, cpp):
        inside = zone.contains(f.position)
        assert f.time == time and inside.sum() == count
        assert 0 < count < len(f)  # the box cuts the bed: the test sees both sides of it
        assert np.linalg.norm(f.velocity[inside], axis=1).mean() == pytest.approx(speed, rel=1e-12)
        assert np.linalg.norm(f.angular_velocity[inside], axis=1).mean() == pytest.approx(spin, rel=1e-12)


def test_summary_is_what_the_file_holds(meter):
    r, s = meter.results, meter.summary
    d = r.device
    assert spudsim.stage_table(d.passages) == s["stage_totals"]
    assert s["passages"] == len(d.passages) and s["complete_passages"] == int(d.passages.complete.sum())
    assert s["deliveries"] == len(d.deliveries) and s["strays"] == int((d.deliveries.passage == -1).sum())
    # -2: carried by a passage that began before the sensors (metering_sensors.h, kPassageBeforeSensors)
    assert s["deliveries_before_sensors"] == int((d.deliveries.passage == -2).sum())
    assert s["lost"] == d.lost and s["chain_speed"] == d.chain_speed and s["forward_speed"] == d.forward_speed
    assert s["theoretical_spacing_m"] == d.theoretical_spacing
    settled = np.flatnonzero(d.activity.time >= 1.0 - 1e-9)[0]  # the first sample at or after 1 s
    assert s["bulk_density_kg_m3"] == d.activity.bulk_density[settled]
    assert s["bulk_density_time_s"] == d.activity.time[settled]
    hit = r.impacts.impacts > 0
    assert s["impacts"]["potatoes_hit"] == hit.sum() and s["impacts"]["impacts"] == r.impacts.impacts.sum()
    assert s["impacts"]["max_energy_J"] == r.impacts.max_energy.max()
    assert s["impacts"]["speed_floor_m_s"] == r.impacts.attributes["speed_floor"]
    assert s["mean_picked_per_large_spoon"] == s["stage_totals"]["collecting"]["mean_per_passage"]

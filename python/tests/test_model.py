"""Templates, parts (meshes and per-frame poses) and sensor zones, against the scenes they came from."""
import numpy as np

import spudsim


def test_box_template_is_the_scenes(box_run):
    with spudsim.open_results(box_run / "results.h5") as r:
        (t,) = r.templates
    # scenes/default.yaml's 10 spheres, mm, and the paper's potato density (Table 4: 1048 kg/m^3)
    assert t.name == "potato" and t.material == "potato"
    assert np.allclose(t.radius * 1e3, [21, 28, 31.5, 28, 21] * 2)
    assert t.offset.shape == (10, 3) and np.allclose(t.offset.mean(axis=0), 0, atol=1e-12)  # centre of mass
    assert abs(t.mass / t.volume - 1048.0) < 1e-9
    assert (t.principal_inertia > 0).all()
    assert t.surface_vertices is None  # given as spheres: no surface


def test_box_parts_are_the_scenes_boxes(box_run):
    with spudsim.open_results(box_run / "results.h5") as r:
        parts = r.parts
        zones = r.sensor_zones
        poses = r.part_poses()
    assert [p.name for p in parts] == ["floor", "wall_x_minus", "wall_x_plus", "wall_y_minus", "wall_y_plus"]
    floor = parts[0]
    assert floor.material == "steel" and floor.moves is False
    assert np.allclose(floor.vertices.min(axis=0), [-0.21, -0.21, -0.01])
    assert np.allclose(floor.vertices.max(axis=0), [0.21, 0.21, 0.0])
    assert floor.triangles.shape == (12, 3) and floor.triangles.max() < len(floor.vertices)
    assert poses["position"].shape == (7, 5, 3) and np.ptp(poses["position"], axis=0).max() == 0
    assert poses["force"][-1, 0, 2] < 0  # the force the potatoes exert on the floor: down
    assert zones == []  # no device section


def test_meter_parts_move_with_the_chain(meter_run):
    with spudsim.open_results(meter_run / "results.h5") as r:
        parts, times, device = r.parts, r.times, r.device
        poses = r.part_poses()
        joints = np.array([f.chain_joints for f in r.frames(fields=())])
        templates = r.templates
    moves = np.array([p.moves for p in parts])
    assert moves.tolist() == [False] * 4 + [True] * 12
    speed = np.linalg.norm(np.diff(poses["position"], axis=0), axis=2) / np.diff(times)[:, None]
    assert (speed[:, ~moves] == 0).all()
    assert abs(np.median(speed[:, moves]) - device.chain_speed) < 0.01 * device.chain_speed
    # the chain's 72 joints close a loop of 12 assembly spacings
    loop = np.linalg.norm(np.diff(joints[0], axis=0, append=joints[0][:1]), axis=1).sum()
    assert abs(loop - 12 * device.spacing) < 1e-3 * loop
    for t in templates:  # shape: templates keep the surface they were filled from
        assert t.surface_triangles.max() < len(t.surface_vertices)
        assert len(t.radius) == 10


def test_meter_zones_are_boxes(meter_run):
    with spudsim.open_results(meter_run / "results.h5") as r:
        zones = r.sensor_zones
        activity = r.zone("activity_zone")
        f = r.frame(1)
    assert [z.name for z in zones] == ["activity_zone", "clearing_zone", "bulk_density_zone"]
    for z in zones:
        assert (z.lo < z.hi).all()
    inside = activity.contains(f.position)
    assert 0 < inside.sum() < len(f)

"""results.xdmf (src/io/xdmf_writer.h) read by a reader the project did not write, Kitware's Xdmf3 library
(xdmf3_library.py), against what results.h5 holds (read by the spudsim package): the frames and their times,
every potato sphere with its radius, speed and potato, the potatoes' centres and orientations, every part as
its triangles with a moving part's vertices equal to pose x mesh, and a metering run's sensor zones as boxes.
Skipped where libxdmf3 is not installed (apt-get install libxdmf3), except where SPUDSIM_REQUIRE_XDMF3=1
(run_tests.sh, so CI cannot pass without the reader having read the file).
"""
import os

import numpy as np
import pytest

import spudsim
import xdmf3_library

REQUIRED = os.environ.get("SPUDSIM_REQUIRE_XDMF3") == "1"

pytestmark = pytest.mark.skipif(not REQUIRED and not xdmf3_library.available(),
                                reason="Kitware's Xdmf3 library is not installed (apt-get install libxdmf3): "
                                       "no XDMF reader to check results.xdmf with")

RUNS = ("box_run", "fill_run", "meter_run")
FLOAT32 = 2e-6  # m: float32 world coordinates of a device about 1 m across


def rotate(q, v):
    """Rows of v (n x 3) by the unit quaternions q (n x 4 or 4, w first)."""
    q = np.asarray(q, float)
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    w, u = q[..., :1], q[..., 1:]
    t = 2.0 * np.cross(u, v)
    return v + w * t + np.cross(u, t)


def load(folder):
    steps = xdmf3_library.read(folder / "results.xdmf")
    results = spudsim.open_results(folder / "results.h5")
    frames = [f for f in results.frames() if f.complete]
    return steps, results, frames


@pytest.fixture(scope="module", params=RUNS)
def run(request):
    steps, results, frames = load(request.getfixturevalue(request.param))
    yield request.param, steps, results, frames
    results.close()


def test_every_run_writes_the_xdmf_and_its_heavy_data(box_run, meter_run):
    for folder in (box_run, meter_run):  # a box drop (no device) and a metering run
        assert (folder / "results.xdmf").is_file() and (folder / "results.xdmf.h5").is_file()


def test_a_time_step_per_frame_each_a_spatial_collection(run):
    _, steps, _, frames = run
    assert len(steps) == len(frames) > 1
    assert [s.time for s in steps] == [f.time for f in frames]  # exact: the XML holds round-trip decimals
    assert {s.collection_type for s in steps} == {xdmf3_library.COLLECTION_SPATIAL}


def test_every_potato_sphere_with_its_radius_speed_and_potato(run):
    _, steps, results, frames = run
    templates = results.templates
    for step, f in zip(steps, frames):
        if len(f) == 0:  # the fill's first frame: no potato yet, no grid
            assert "spheres" not in step.grids and "clumps" not in step.grids
            continue
        per_clump = [len(templates[t].radius) for t in f.template_id]
        s = step.grids["spheres"]
        assert s.topology == "Polyvertex"
        assert len(s.points) == sum(per_clump) and s.cells.shape == (len(s.points), 1)
        assert (s.cells[:, 0] == np.arange(len(s.points))).all()  # one vertex cell per sphere
        radius = np.concatenate([templates[t].radius for t in f.template_id])
        centre = np.concatenate([p + rotate(q, templates[t].offset)
                                 for p, q, t in zip(f.position, f.orientation, f.template_id)])
        centre_of = np.repeat(np.arange(len(f)), per_clump)
        (_, r), (_, speed), (_, ident), (_, tid) = (s.attributes[k] for k in ("radius", "speed", "id", "template_id"))
        assert np.allclose(r, radius, rtol=1e-6, atol=0)
        assert np.allclose(s.points, centre, rtol=0, atol=FLOAT32)
        assert np.allclose(speed, np.linalg.norm(f.velocity, axis=1)[centre_of], rtol=1e-6, atol=1e-9)
        assert (ident == f.id[centre_of].astype(np.int64)).all() and (tid == f.template_id[centre_of]).all()
        assert all(c == xdmf3_library.CENTRE_NODE for c, _ in s.attributes.values())


def test_every_potato_as_a_point_with_its_orientation(run):
    _, steps, _, frames = run
    for step, f in zip(steps, frames):
        if len(f) == 0:
            continue
        c = step.grids["clumps"]
        assert c.topology == "Polyvertex" and c.cells.shape == (len(f), 1)
        assert (c.points == f.position).all()  # results.h5's own datasets, float64
        assert (c.attributes["orientation"][1] == f.orientation).all()
        assert (c.attributes["velocity"][1] == f.velocity).all()
        assert (c.attributes["id"][1] == f.id.astype(np.int64)).all()


def test_every_part_as_its_triangles_at_its_pose(run):
    _, steps, results, frames = run
    parts = results.parts
    assert parts
    for step, f in zip(steps, frames):
        for p, part in enumerate(parts):
            g = step.grids[part.name]
            assert g.topology == "Triangle"
            assert g.cells.shape == part.triangles.shape and (g.cells == part.triangles).all()
            assert len(g.points) == len(part.vertices)
            # Static parts too: one pose for the run, the first frame's
            position, orientation = (frames[0].parts.position[p], frames[0].parts.orientation[p]) \
                if part.moves is False else (f.parts.position[p], f.parts.orientation[p])
            assert np.allclose(g.points, position + rotate(orientation, part.vertices), rtol=0, atol=FLOAT32)


def test_a_moving_part_moves_between_frames(meter_run):
    steps, results, frames = load(meter_run)
    with results:
        moving = [p.name for p in results.parts if p.moves]
        static = [p.name for p in results.parts if p.moves is False]
    assert len(moving) == 12 and static  # the twelve spoon assemblies; the boxes stand
    first, last = steps[0].grids, steps[-1].grids
    assert all(np.abs(first[n].points - last[n].points).max() > 1e-3 for n in moving)
    assert all((first[n].points == last[n].points).all() for n in static)


def test_a_metering_runs_sensor_zones_as_boxes(meter_run, box_run):
    steps, results, _ = load(meter_run)
    with results:
        zones = results.sensor_zones
    assert [z.name for z in zones] == ["activity_zone", "clearing_zone", "bulk_density_zone"]
    for step in steps:
        for z in zones:
            g = step.grids[z.name]
            assert g.topology == "Hexahedron" and g.cells.shape == (1, 8)
            corners = g.points[g.cells[0]]
            assert (corners.min(axis=0) == z.lo).all() and (corners.max(axis=0) == z.hi).all()
            assert len(np.unique(corners, axis=0)) == 8
    box_steps, box, _ = load(box_run)
    with box:
        assert {g.name for g in box_steps[0].grids.values()} == {p.name for p in box.parts} | {"spheres", "clumps"}

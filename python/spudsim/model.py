"""What a results file holds once, before its frames: /templates, /parts and /sensor_zones
(src/io/results_writer.h). Arrays in SI units; `units` gives each dataset's "units" attribute as stored.
"""
from dataclasses import dataclass, field

import numpy as np


@dataclass
class Template:
    """/templates/<k>: one clump template, shared by every potato with template_id k."""
    name: str                     # the scene's name; "template<k>" where the file has none
    material: str                 # "" where the file has none
    radius: np.ndarray            # (s,) m, one per sphere
    offset: np.ndarray            # (s x 3) m, sphere centres in the principal body frame
    mass: float                   # kg; NaN where the file has none
    volume: float                 # m^3; NaN where the file has none
    principal_inertia: np.ndarray  # (3,) kg m^2; NaN where the file has none
    # The surface the template was filled from (a mesh: or shape: template), same body frame; None where
    # the file has none (a template given as spheres, a file written before surfaces were kept).
    surface_vertices: np.ndarray = None   # (v x 3) m
    surface_triangles: np.ndarray = None  # (t x 3) vertex indices
    units: dict = field(default_factory=dict)


@dataclass
class Part:
    """/parts/<k>: one kinematic part, its mesh in its own frame; its pose per frame is in Frame.parts."""
    name: str                # "part<k>" where the file has none
    material: str
    vertices: np.ndarray     # (v x 3) m in the part frame
    triangles: np.ndarray    # (t x 3) vertex indices, checked against the vertices
    moves: bool = None       # its motion is not static; None where the file does not say (older files)
    units: dict = field(default_factory=dict)


@dataclass
class Zone:
    """/sensor_zones/<k>: one world box of a metering run's sensors."""
    name: str        # activity_zone, clearing_zone or bulk_density_zone; "zone<k>" where the file has none
    lo: np.ndarray   # (3,) m, world
    hi: np.ndarray   # (3,) m, world

    def contains(self, points):
        """Which of the (n x 3) points lie in the box, bounds included (as `spudsim zone` counts)."""
        p = np.asarray(points)
        return np.all((p >= self.lo) & (p <= self.hi), axis=-1)


def _mesh(group, prefix):
    vertices = group.array(prefix + "vertices", 3, float)
    triangles = group.array(prefix + "triangles", 3).astype(np.int64)
    bad = (triangles < 0) | (triangles >= len(vertices))
    if bad.any():
        group.fail(f"vertex index {int(triangles[bad][0])} out of range", prefix + "triangles")
    return vertices, triangles


def _optional_scalar(group, name):
    return group.scalar(name) if group.has(name) else float("nan")


def read_templates(root):
    if not root.has("templates"):
        return []
    templates = root.child("templates")
    out = []
    for k in templates.members():
        g = templates.child(k)
        radius = g.array("radius", dtype=float).reshape(-1)
        offset = g.array("offset", 3, float)
        if len(offset) != len(radius):
            g.fail(f"expected {len(radius)} x 3 values", "offset")
        inertia = g.optional("principal_inertia", dtype=float)
        t = Template(name=g.attr("name", f"template{k}"), material=g.attr("material", ""), radius=radius,
                     offset=offset, mass=_optional_scalar(g, "mass"), volume=_optional_scalar(g, "volume"),
                     principal_inertia=inertia if inertia is not None and inertia.size == 3 else np.full(3, np.nan),
                     units=g.units_of())
        if g.has("surface_vertices"):
            t.surface_vertices, t.surface_triangles = _mesh(g, "surface_")
        out.append(t)
    return out


def read_parts(root):
    if not root.has("parts"):
        return []
    parts = root.child("parts")
    out = []
    for k in parts.members():
        g = parts.child(k)
        vertices, triangles = _mesh(g, "")
        moves = bool(g.scalar("moves", int)) if g.has("moves") else None
        out.append(Part(name=g.attr("name", f"part{k}"), material=g.attr("material", ""), vertices=vertices,
                        triangles=triangles, moves=moves, units=g.units_of()))
    return out


def read_zones(root):
    if not root.has("sensor_zones"):
        return []
    zones = root.child("sensor_zones")
    out = []
    for k in zones.members():
        g = zones.child(k)
        lo, hi = g.array("lo", dtype=float).reshape(-1), g.array("hi", dtype=float).reshape(-1)
        for name, v in (("lo", lo), ("hi", hi)):
            if v.size != 3:
                g.fail("expected 3 values", name)
        out.append(Zone(name=g.attr("name", f"zone{k}"), lo=lo, hi=hi))
    return out

"""/frames/NNNNNN: the clumps (and parts) at one output time (src/io/results_writer.h).

A frame holds one row per clump present at its time: the fill adds clumps and the outlet removes them, so
row i of two frames is not the same potato. Match by `id` (trajectories.py does).
"""
from dataclasses import dataclass, field

import numpy as np

from .layout import CLUMP_FIELDS

# Width of each clump field's rows; None: one value per clump.
_WIDTH = {"id": None, "template_id": None, "position": 3, "orientation": 4, "velocity": 3, "angular_velocity": 3}
_DTYPE = {"id": np.uint64, "template_id": np.int64}


@dataclass
class PartsFrame:
    """/frames/NNNNNN/parts: one row per part, in the order of Results.parts."""
    position: np.ndarray     # (p x 3) m, part frame origin in the world
    orientation: np.ndarray  # (p x 4) w, x, y, z, part frame -> world, as stored
    force: np.ndarray        # (p x 3) N, summed over the last step's contacts
    torque: np.ndarray       # (p x 3) N m about the part position


@dataclass
class Frame:
    """One frame; the clump fields not asked for are None."""
    index: int                  # k, 0-based, in time order
    name: str                   # "000042"
    time: float                 # s
    step: int = None            # None: the frame is incomplete (the writer writes `step` last)
    id: np.ndarray = None                # (n,) uint64, persistent clump ids
    template_id: np.ndarray = None       # (n,) index into Results.templates
    position: np.ndarray = None          # (n x 3) m, centre of mass
    orientation: np.ndarray = None       # (n x 4) w, x, y, z, principal body frame -> world, as stored
    velocity: np.ndarray = None          # (n x 3) m/s
    angular_velocity: np.ndarray = None  # (n x 3) rad/s
    parts: PartsFrame = None             # None where the frame has no parts group
    chain_joints: np.ndarray = None      # (j x 3) m, link 0 first; None: not a metering run (or older file)
    units: dict = field(default_factory=dict)  # dataset name -> "units" attribute, as stored

    @property
    def complete(self):
        return self.step is not None

    def __len__(self):
        """n, the clumps in the frame (of the first field read)."""
        for name in CLUMP_FIELDS:
            value = getattr(self, name)
            if value is not None:
                return len(value)
        return 0


def read_frame(frames, index, name, fields=CLUMP_FIELDS):
    """Frame `index` (group `name` of /frames) with the clump `fields` asked for (a subset of CLUMP_FIELDS)."""
    g = frames.child(name)
    unknown = set(fields) - set(CLUMP_FIELDS)
    if unknown:
        raise ValueError(f"unknown frame fields {sorted(unknown)}; expected some of {CLUMP_FIELDS}")
    f = Frame(index=index, name=name, time=g.scalar("time"),
              step=g.scalar("step", int) if g.has("step") else None, units=g.units_of())
    n = None
    for field_name in fields:
        value = g.array(field_name, _WIDTH[field_name], _DTYPE.get(field_name, float))
        if _WIDTH[field_name] is None:
            value = value.reshape(-1)
        if n is not None and len(value) != n:
            g.fail(f"{len(value)} rows, expected {n} as the other fields", field_name)
        n = len(value)
        setattr(f, field_name, value)
    if g.has("parts"):
        p = g.child("parts")
        f.parts = PartsFrame(*(p.array(k, w, float) for k, w in
                               (("position", 3), ("orientation", 4), ("force", 3), ("torque", 3))))
        f.units.update({f"parts/{k}": v for k, v in p.units_of().items()})
    f.chain_joints = g.optional("chain_joints", 3, float)
    return f

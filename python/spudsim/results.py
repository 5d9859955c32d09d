"""results.h5 of one run, read as src/io/results_reader.h reads it: the header (root attributes), templates,
parts and sensor zones, the frames, the trajectories by id, /device and /impacts.

The file stays open read-only while a Results exists (close it, or use `with`); what is read is read
from the file at each call, except the header and the frame list, read on opening.
"""
from dataclasses import dataclass, field

import numpy as np

from . import device, frames, model, trajectories
from .hdf5 import Group, open_results_file
from .layout import ATTRIBUTE_UNITS, CLUMP_FIELDS


@dataclass
class Header:
    """The root attributes: the scene the run was made from and the run's settings (ResultsHeader in C++)."""
    layout_version: int   # format_version; 1 where the file has none (written before it came)
    format: str           # "spudsim-results"; "" in hand-made files
    spudsim_version: str  # of the spudsim that wrote the file
    scene_file: str       # the scene's path as the run was given it (from where it ran)
    scene_name: str
    scene_text: str       # the scene file's text, unmodified
    overrides: list       # the run's --set overrides, in order
    scene_hash: int = None
    seed: int = None
    dt: float = None               # s
    duration: float = None         # s
    output_interval: float = None  # s
    attributes: dict = field(default_factory=dict)  # every root attribute, decoded
    units: dict = field(default_factory=lambda: dict(ATTRIBUTE_UNITS["/"]))  # of the numeric ones


def _header(root, version):
    a = root.attrs()
    return Header(layout_version=version, format=a.get("format", ""), spudsim_version=a.get("spudsim_version", ""),
                  scene_file=a.get("scene_file", ""), scene_name=a.get("scene_name", ""),
                  scene_text=a.get("scene_text", ""),
                  overrides=[o for o in a.get("overrides", "").split("\n") if o],  # one a line, as written
                  scene_hash=a.get("scene_hash"), seed=a.get("seed"), dt=a.get("dt"), duration=a.get("duration"),
                  output_interval=a.get("output_interval"), attributes=a)


class Results:
    """One results.h5. Raises ResultsError naming the file (errors.py)."""

    def __init__(self, path):
        self.path = str(path)
        self._file, self.layout_version = open_results_file(self.path)
        try:
            self._root = Group(self.path, self._file)
            self.header = _header(self._root, self.layout_version)
            self._frames = self._root.child("frames") if self._root.has("frames") else None
            # NNNNNN, zero-padded: name order is time order; an incomplete last frame included, as in C++.
            self.frame_names = sorted(self._frames.group.keys()) if self._frames else []
        except BaseException:
            self._file.close()
            raise

    def close(self):
        self._file.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __repr__(self):
        return f"Results({self.path!r}, {len(self.frame_names)} frames)"

    # --- once per file
    @property
    def templates(self):
        return model.read_templates(self._root)

    @property
    def parts(self):
        return model.read_parts(self._root)

    @property
    def sensor_zones(self):
        return model.read_zones(self._root)

    def zone(self, name):
        """The sensor zone called `name` (activity_zone, ...); KeyError naming the file where there is none."""
        for z in self.sensor_zones:
            if z.name == name:
                return z
        raise KeyError(f"{self.path}: no sensor zone {name}")

    # --- frames
    @property
    def has_frames(self):
        return self._frames is not None

    def __len__(self):
        return len(self.frame_names)

    def frame(self, k, fields=CLUMP_FIELDS):
        """Frame k (negative from the end) with the clump `fields` asked for (layout.CLUMP_FIELDS)."""
        k = range(len(self))[k]  # IndexError out of range, as a list
        return frames.read_frame(self._frames, k, self.frame_names[k], fields)

    def frames(self, fields=CLUMP_FIELDS):
        """Every frame, in time order."""
        return (self.frame(k, fields) for k in range(len(self)))

    @property
    def times(self):
        """(k,) s, each frame's time."""
        return np.array([self._frames.child(n).scalar("time") for n in self.frame_names])

    @property
    def counts(self):
        """(k,) the clumps in each frame, from the shape of position (no values read)."""
        return np.array([self._frames.child(n).group["position"].shape[0] for n in self.frame_names], int)

    def trajectories(self, fields=("position",)):
        """Every potato's `fields` over the frames, matched by id, NaN where absent (trajectories.py)."""
        wanted = ("id", "template_id") + tuple(fields)
        return trajectories.assemble(self.frames(wanted), fields, self.path)

    def part_poses(self):
        """The parts over the frames: {"position": (k x p x 3), "orientation": (k x p x 4), "force", "torque"},
        from each frame's parts group (frames without one are left out: a hand-made file)."""
        rows = [f.parts for f in self.frames(fields=()) if f.parts is not None]
        return {name: np.array([getattr(p, name) for p in rows]) for name in
                ("position", "orientation", "force", "torque")}

    # --- end-of-run groups
    @property
    def device(self):
        """/device of a metering run (device.py), None where the file has none."""
        return device.Device(self._root.child("device")) if self._root.has("device") else None

    @property
    def impacts(self):
        """/impacts (io/impact_results.h): one row per clump seen in contact; attribute speed_floor m/s.
        An empty Table (present False) where the file has none."""
        if not self._root.has("impacts"):
            return device.Table("/impacts", {}, {}, present=False)
        return device.read_table(self._root.child("impacts"))

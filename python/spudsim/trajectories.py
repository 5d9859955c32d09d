"""Potatoes followed by id across frames.

The number of clumps changes between frames (the fill adds potatoes, the outlet removes them) and a frame's
rows are in no fixed order, so a trajectory is assembled by id: one column per id ever seen, one row per
frame, NaN where that potato is absent from the frame.
"""
from dataclasses import dataclass, field

import numpy as np

from .errors import ResultsError, located

_VECTOR_FIELDS = ("position", "orientation", "velocity", "angular_velocity")


@dataclass
class Trajectories:
    ids: np.ndarray          # (m,) uint64, every id seen in any frame, increasing
    times: np.ndarray        # (k,) s, of the frames
    present: np.ndarray      # (k x m) bool, potato j is in frame k
    template_id: np.ndarray  # (m,) its template (a clump keeps its template), from the frames it is in
    values: dict = field(default_factory=dict)  # field -> (k x m x w) float, NaN where not present
    units: dict = field(default_factory=dict)

    def column(self, potato_id):
        """j of an id; KeyError naming it where no frame holds it."""
        j = int(np.searchsorted(self.ids, potato_id))
        if j == len(self.ids) or self.ids[j] != potato_id:
            raise KeyError(f"potato id {potato_id} is in no frame")
        return j

    def of(self, potato_id, field_name="position"):
        """(k x w) the field of one potato over the frames, NaN rows where it is absent."""
        return self.values[field_name][:, self.column(potato_id)]

    def __getitem__(self, field_name):
        return self.values[field_name]


def assemble(frames, fields=("position",), path=""):
    """Trajectories of the Frame objects `frames` (in time order), each read with id, template_id and
    `fields`; `path`, the file they came from, for the error of an id twice in one frame."""
    bad = [f for f in fields if f not in _VECTOR_FIELDS]
    if bad:
        raise ValueError(f"trajectory fields are some of {_VECTOR_FIELDS}, not {bad}")
    frames = list(frames)
    ids = np.unique(np.concatenate([f.id for f in frames])) if frames else np.zeros(0, np.uint64)
    k, m = len(frames), len(ids)
    present = np.zeros((k, m), bool)
    template_id = np.full(m, -1, np.int64)
    values = {name: None for name in fields}
    for row, f in enumerate(frames):
        if len(np.unique(f.id)) != len(f.id):  # persistent ids: a clump is in a frame once
            raise ResultsError(located(path, f"/frames/{f.name}/id", "an id appears twice"))
        j = np.searchsorted(ids, f.id)
        present[row, j] = True
        template_id[j] = f.template_id
        for name in fields:
            v = getattr(f, name)
            if values[name] is None:
                values[name] = np.full((k, m, v.shape[1]), np.nan)
            values[name][row, j] = v
    for name in fields:  # no frame at all: still an array of the right rank
        if values[name] is None:
            values[name] = np.full((k, m, 4 if name == "orientation" else 3), np.nan)
    units = frames[0].units if frames else {}
    return Trajectories(ids=ids, times=np.array([f.time for f in frames]), present=present,
                        template_id=template_id, values=values,
                        units={name: units.get(name) for name in fields})

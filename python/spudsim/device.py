"""A metering run's /device group (src/io/device_results.h) and the stage table of its passages.

Each series (passages, deliveries, activity, clearing, loads) is a Table of numpy columns. A series the
file lacks is an empty Table with present False, as the C++ reader gives empty series, so code that plots
several runs need not test for each group.
"""
import h5py
import numpy as np

from .layout import ATTRIBUTE_UNITS, STAGES

# Rows of each multi-column dataset: held (n x 4) per stage, vectors (n x 3); loads' force and torque are
# (samples x parts x 3).
_WIDTH = {"held": 4, "position": 3, "velocity": 3}


class Table:
    """One group of columns, one row per sample (or passage, delivery, clump): t["time"] or t.time."""

    def __init__(self, name, columns, units, present=True, attributes=None):
        self.name = name          # "/device/activity"
        self.columns = columns    # column name -> numpy array, first axis the rows
        self.units = units        # column name -> "units" attribute as stored ("-": dimensionless)
        self.present = present    # the file has this group
        self.attributes = attributes or {}  # the group's attributes, decoded

    def __getitem__(self, column):
        return self.columns[column]

    def __getattr__(self, column):
        try:
            return self.__dict__["columns"][column]
        except KeyError:
            raise AttributeError(f"{self.__dict__.get('name')} has no column {column}") from None

    def __contains__(self, column):
        return column in self.columns

    def keys(self):
        return self.columns.keys()

    def __len__(self):
        """Rows; the columns' lengths are checked equal when the table is read."""
        return len(next(iter(self.columns.values()))) if self.columns else 0

    def __repr__(self):
        return f"Table({self.name}, {len(self)} rows, columns {list(self.columns)})"


def read_table(group):
    """Every dataset of an h5 Group (hdf5.Group) as a column, lengths checked equal."""
    columns = {}
    for name in group.group.keys():  # the file's order (by name)
        if isinstance(group.group[name], h5py.Dataset):
            values = group.array(name)
            if values.ndim == 0:
                values = values.reshape(1)
            if name in _WIDTH and values.size == 0:
                values = values.reshape(0, _WIDTH[name])
            columns[name] = values
    lengths = {len(v) for v in columns.values()}
    if len(lengths) > 1:
        group.fail(f"columns of different lengths {sorted(lengths)}")
    return Table(group.where, columns, group.units_of(), attributes=group.attrs())


def _empty(name):
    return Table(name, {}, {}, present=False)


class Device:
    """/device: its attributes and the five series."""

    SERIES = ("passages", "deliveries", "activity", "clearing", "loads")

    def __init__(self, group):
        # chain_speed m/s, forward_speed m/s, spacing m of chain between assemblies, theoretical_spacing m
        # on the ground, lost (potatoes that left other than through the outlet): units in attribute_units.
        self.attributes = group.attrs()
        self.attribute_units = dict(ATTRIBUTE_UNITS["/device"])
        for series in self.SERIES:
            table = read_table(group.child(series)) if group.has(series) else _empty(f"/device/{series}")
            setattr(self, series, table)
        for column, width in (("force", 3), ("torque", 3)):
            v = self.loads.columns.get(column)
            if v is not None and v.size == 0:
                self.loads.columns[column] = v.reshape(0, 0, width)
            elif v is not None and (v.ndim != 3 or v.shape[2] != width):
                group.child("loads").fail(f"shape {v.shape}, expected (samples x parts x 3)", column)

    def __getattr__(self, name):  # chain_speed, forward_speed, ... as attributes
        try:
            return self.__dict__["attributes"][name]
        except KeyError:
            raise AttributeError(f"/device has no attribute {name}") from None


def stage_table(passages):
    """Seeds counted after each stage, as summary.json's stage_totals (write_summary_json in
    src/io/device_results.cpp): a passage's count after stage s is used where it was counted (>= 0) and,
    for stage IV throwing, only in a complete passage (IV is final). Returns
    {stage: {"passages", "seeds", "mean_per_passage"}} in STAGES order."""
    held = passages["held"] if "held" in passages else np.zeros((0, 4), int)
    complete = passages["complete"].astype(bool) if "complete" in passages else np.zeros(len(held), bool)
    table = {}
    for s, stage in enumerate(STAGES):
        used = held[:, s] >= 0
        if s == 3:
            used &= complete
        n, seeds = int(used.sum()), float(held[used, s].sum())
        table[stage] = {"passages": n, "seeds": seeds, "mean_per_passage": seeds / n if n else 0.0}
    return table

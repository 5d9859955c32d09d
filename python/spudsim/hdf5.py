"""h5py read the way the C++ ResultsReader reads: checked on opening, strings decoded, datasets with their
units, and every error naming the file and the group (errors.py).

h5py alone would raise KeyError("Unable to open object (object 'velocity' doesn't exist)"), which names
neither the file nor the frame; Group turns that into "<path>: /frames/000003: no dataset velocity".
"""
import os

import h5py
import numpy as np

from .errors import ResultsError, located
from .layout import FORMAT, LAYOUT_VERSION

# Groups only spudsim writes: a file with none of them and no format attribute is not a results file.
_SPUDSIM_GROUPS = ("frames", "templates", "parts", "device", "impacts")


def decode(value):
    """An attribute as Python: the writer's fixed-length strings come back from h5py as numpy.bytes_
    (b'm/s'), those of other tools as str; numbers as numpy scalars. Returns str, int, float or a list."""
    if isinstance(value, (bytes, np.bytes_)):
        return bytes(value).decode("utf-8")
    if isinstance(value, np.ndarray):
        return [decode(v) for v in value.tolist()] if value.dtype.kind in "SOU" else value
    if isinstance(value, np.generic):
        return value.item()
    return value


def numbered(names):
    """Group members named 0, 1, ... in numeric order (h5py lists them by name: "10" before "2")."""
    return sorted(names, key=lambda n: (len(n), n))


class Group:
    """One HDF5 group of one file, read with errors that name both."""

    def __init__(self, path, group):
        self.path = path  # the file, as the caller gave it
        self.group = group
        self.where = group.name  # "/frames/000003"; "/" for the root

    def fail(self, message, name=None):
        where = self.where if name is None else f"{self.where.rstrip('/')}/{name}"
        raise ResultsError(located(self.path, "" if where == "/" else where, message))

    def has(self, name):
        return name in self.group

    def child(self, name):
        if not isinstance(self.group.get(name), h5py.Group):
            self.fail(f"no group {name}")
        return Group(self.path, self.group[name])

    def members(self):
        return numbered(self.group.keys())

    def attrs(self):
        """Every attribute, decoded (str, int, float)."""
        return {k: decode(v) for k, v in self.group.attrs.items()}

    def attr(self, name, default=None):
        return decode(self.group.attrs[name]) if name in self.group.attrs else default

    def array(self, name, width=None, dtype=None):
        """The dataset `name` as a numpy array; with `width`, as rows of that many values (n x width),
        refused when its shape is not. A scalar dataset comes back 0-d (use scalar())."""
        dataset = self.group.get(name)
        if not isinstance(dataset, h5py.Dataset):
            self.fail(f"no dataset {name}")
        try:
            value = dataset[()]
        except OSError as e:  # a frame half written by a killed run
            self.fail(f"cannot read ({e})", name)
        value = np.asarray(value, dtype=dtype)
        if width is not None:
            if value.size == 0:  # the writer's (0 x 3) may come back as (0, 3) or (0,)
                value = value.reshape(0, width)
            if value.ndim != 2 or value.shape[1] != width:
                self.fail(f"shape {value.shape}, expected (n x {width})", name)
        return value

    def optional(self, name, width=None, dtype=None):
        """array(), or None where the file lacks it (the datasets added within version 1: results_writer.h [*])."""
        return self.array(name, width, dtype) if self.has(name) else None

    def scalar(self, name, kind=float):
        value = self.array(name)
        if value.size != 1:
            self.fail(f"{value.size} values, expected one", name)
        return kind(value.reshape(()))

    def units(self, name):
        """The dataset's "units" attribute ("-": dimensionless), None where it has none."""
        dataset = self.group.get(name)
        return decode(dataset.attrs["units"]) if dataset is not None and "units" in dataset.attrs else None

    def units_of(self):
        """{dataset name: units} of the group's datasets that carry one."""
        return {k: self.units(k) for k, v in self.group.items() if isinstance(v, h5py.Dataset) and self.units(k)}


def open_results_file(path):
    """Opens results.h5 read-only after the C++ reader's checks (ResultsReader's constructor), in its words:
    "<path>: no such file", "not a file", "not an HDF5 file", "not a spudsim results file (...)",
    "results layout version N; this spudsim reads up to 1". Returns (h5py.File, layout version)."""
    path = str(path)
    if not os.path.exists(path):
        raise ResultsError(located(path, "", "no such file"))
    if not os.path.isfile(path):
        raise ResultsError(located(path, "", "not a file"))
    if not h5py.is_hdf5(path):
        raise ResultsError(located(path, "", "not an HDF5 file"))
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        raise ResultsError(located(path, "", f"cannot open it read-only ({e})")) from None
    try:
        fmt = decode(f.attrs["format"]) if "format" in f.attrs else None
        if fmt is not None and fmt != FORMAT:
            raise ResultsError(located(path, "", f"not a spudsim results file (format '{fmt}')"))
        # The C++ reader takes a file without a format attribute (hand-made test files); one with none of
        # spudsim's groups either is some other HDF5 file, better refused here than at the first read.
        if fmt is None and not any(g in f for g in _SPUDSIM_GROUPS):
            raise ResultsError(located(path, "", "not a spudsim results file (no format attribute, no /frames)"))
        # Files written before the attribute came have the layout of version 1.
        version = int(decode(f.attrs["format_version"])) if "format_version" in f.attrs else 1
        if version > LAYOUT_VERSION:
            raise ResultsError(located(path, "", f"results layout version {version}; "
                                                 f"this spudsim reads up to {LAYOUT_VERSION}"))
        return f, version
    except BaseException:
        f.close()
        raise

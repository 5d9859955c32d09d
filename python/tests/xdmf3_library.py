"""An XDMF reader the project did not write: Kitware's Xdmf3 library (Debian's libxdmf3), the one ParaView's
Xdmf3 readers are built on, called through its C interface with ctypes.

Why not its Python binding or VTK: Debian 12's python3-xdmf does not import (its module asks libXdmf for
XdmfUnstructuredGridCast, which the library does not export), and Debian's VTK 9.1 (python3-vtk9) is built
without its XDMF modules (no vtkXdmfReader, no vtkXdmf3Reader). The C interface is libXdmf's own: the
library parses the XML, resolves the HDF5 paths and hyperslabs and reads the values.

    steps = read("out/results.xdmf")   # one Step per child of the Temporal collection, in file order
    steps[0].time, steps[0].grids["spheres"].points, .cells, .attributes["radius"]
"""
import ctypes
import glob
from dataclasses import dataclass, field

import numpy as np

# The serial build (the openmpi one, where /usr/lib/<arch>/libXdmf.so.3 points, links a second HDF5 beside
# h5py's serial one).
_PATTERN = "/usr/lib/*/xdmf/serial/libXdmf%s.so.3"
_FLOAT64, _INT64 = 8, 3  # XDMF_ARRAY_TYPE_*
CENTRE_NODE, CENTRE_CELL = 104, 101  # XDMF_ATTRIBUTE_CENTER_*
TOPOLOGY = {500: "Polyvertex", 504: "Triangle", 509: "Hexahedron"}  # XDMF_TOPOLOGY_TYPE_* met here
COLLECTION_SPATIAL, COLLECTION_TEMPORAL = 400, 401


@dataclass
class Grid:
    name: str
    topology: str            # Polyvertex, Triangle, Hexahedron, or the library's number for another
    points: np.ndarray       # (n x 3)
    cells: np.ndarray        # (c x nodes per cell) connectivity
    attributes: dict = field(default_factory=dict)  # name -> (centre, values shaped as the DataItem)


@dataclass
class Step:
    name: str
    time: float
    collection_type: int     # COLLECTION_SPATIAL for spudsim's
    grids: dict              # name -> Grid, in file order


def library_path():
    """The serial libXdmf.so.3, or None where libxdmf3 is not installed."""
    found = sorted(glob.glob(_PATTERN % ""))
    return found[0] if found else None


class _Api:
    def __init__(self):
        path = library_path()
        if path is None:
            raise OSError("libxdmf3 is not installed (no " + _PATTERN % "" + ")")
        # RTLD_GLOBAL: libXdmf resolves libXdmfCore's symbols through the global namespace.
        ctypes.CDLL(path.replace("libXdmf.", "libXdmfCore."), mode=ctypes.RTLD_GLOBAL)
        self.lib = ctypes.CDLL(path, mode=ctypes.RTLD_GLOBAL)
        P, U, I, S = ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.POINTER(ctypes.c_int)
        for name, res, args in [
            ("XdmfReaderNew", P, []), ("XdmfReaderRead", P, [P, ctypes.c_char_p, S]),
            ("XdmfDomainGetNumberGridCollections", U, [P]), ("XdmfDomainGetGridCollection", P, [P, U]),
            ("XdmfDomainGetNumberUnstructuredGrids", U, [P]),
            ("XdmfGridCollectionGetType", I, [P, S]), ("XdmfGridCollectionGetName", ctypes.c_char_p, [P]),
            ("XdmfGridCollectionGetTime", P, [P]), ("XdmfTimeGetValue", ctypes.c_double, [P]),
            ("XdmfGridCollectionGetNumberGridCollections", U, [P]), ("XdmfGridCollectionGetGridCollection", P, [P, U]),
            ("XdmfGridCollectionGetNumberUnstructuredGrids", U, [P]),
            ("XdmfGridCollectionGetUnstructuredGrid", P, [P, U]),
            ("XdmfUnstructuredGridGetName", ctypes.c_char_p, [P]),
            ("XdmfUnstructuredGridGetGeometry", P, [P]), ("XdmfUnstructuredGridGetTopology", P, [P]),
            ("XdmfUnstructuredGridGetNumberAttributes", U, [P]), ("XdmfUnstructuredGridGetAttribute", P, [P, U]),
            ("XdmfTopologyGetType", I, [P]), ("XdmfTopologyGetNumberElements", U, [P, S]),
            ("XdmfAttributeGetName", ctypes.c_char_p, [P]), ("XdmfAttributeGetCenter", I, [P]),
        ]:
            fn = getattr(self.lib, name)
            fn.restype, fn.argtypes = res, args
        # Each array class has its own copy of XdmfArray's functions: Read, GetSize, GetValues, dimensions.
        for cls in ("Geometry", "Topology", "Attribute"):
            for suffix, res, args in [
                ("Read", None, [P, S]), ("GetSize", U, [P]),
                ("GetValues", P, [P, U, I, U, U, U, S]),
                ("GetNumberDimensions", U, [P]), ("GetDimensions", ctypes.POINTER(U), [P]),
            ]:
                fn = getattr(self.lib, "Xdmf" + cls + suffix)
                fn.restype, fn.argtypes = res, args

    def call(self, name, *args):
        return getattr(self.lib, name)(*args)

    def values(self, cls, item, numpy_type):
        """The array's values, read from its heavy data, shaped by its dimensions. The library's buffers
        (allocated with new[], which ctypes cannot free) are left to the process: a test reads a few MB."""
        status = ctypes.c_int(0)
        self.call("Xdmf%sRead" % cls, item, ctypes.byref(status))
        n = self.call("Xdmf%sGetSize" % cls, item)
        dims_n = self.call("Xdmf%sGetNumberDimensions" % cls, item)
        dims_p = self.call("Xdmf%sGetDimensions" % cls, item)
        dims = [dims_p[i] for i in range(dims_n)]
        if n == 0:
            return np.zeros(dims or (0,), dtype=numpy_type)
        code = _FLOAT64 if numpy_type == np.float64 else _INT64
        buffer = self.call("Xdmf%sGetValues" % cls, item, 0, code, n, 1, 1, ctypes.byref(status))
        ctype = ctypes.c_double if numpy_type == np.float64 else ctypes.c_int64
        out = np.ctypeslib.as_array(ctypes.cast(buffer, ctypes.POINTER(ctype)), shape=(n,)).copy()
        return out.reshape(dims) if int(np.prod(dims)) == n else out


_api = None


def available():
    """True where the library loads (else read() raises OSError)."""
    try:
        _load()
        return True
    except OSError:
        return False


def _load():
    global _api
    if _api is None:
        _api = _Api()
    return _api


def _grid(api, g):
    topology = api.call("XdmfUnstructuredGridGetTopology", g)
    kind = api.call("XdmfTopologyGetType", topology)
    connectivity = api.values("Topology", topology, np.int64)
    status = ctypes.c_int(0)
    cells = api.call("XdmfTopologyGetNumberElements", topology, ctypes.byref(status))
    points = api.values("Geometry", api.call("XdmfUnstructuredGridGetGeometry", g), np.float64).reshape(-1, 3)
    grid = Grid(api.call("XdmfUnstructuredGridGetName", g).decode(), TOPOLOGY.get(kind, kind), points,
                connectivity.reshape(cells, -1) if cells else connectivity.reshape(0, 0))
    for a in range(api.call("XdmfUnstructuredGridGetNumberAttributes", g)):
        attribute = api.call("XdmfUnstructuredGridGetAttribute", g, a)
        name = api.call("XdmfAttributeGetName", attribute).decode()
        centre = api.call("XdmfAttributeGetCenter", attribute)
        integer = name in ("id", "template_id")
        grid.attributes[name] = (centre, api.values("Attribute", attribute, np.int64 if integer else np.float64))
    return grid


def read(path):
    """The steps of the file's one Temporal collection (raises OSError without the library, ValueError for
    a file of another shape)."""
    api = _load()
    status = ctypes.c_int(0)
    domain = api.call("XdmfReaderRead", api.call("XdmfReaderNew"), str(path).encode(), ctypes.byref(status))
    if not domain or api.call("XdmfDomainGetNumberGridCollections", domain) != 1:
        raise ValueError(f"{path}: expected one grid collection in the domain")
    temporal = api.call("XdmfDomainGetGridCollection", domain, 0)
    if api.call("XdmfGridCollectionGetType", temporal, ctypes.byref(status)) != COLLECTION_TEMPORAL:
        raise ValueError(f"{path}: the domain's collection is not Temporal")
    steps = []
    for k in range(api.call("XdmfGridCollectionGetNumberGridCollections", temporal)):
        c = api.call("XdmfGridCollectionGetGridCollection", temporal, k)
        time = api.call("XdmfGridCollectionGetTime", c)
        grids = [_grid(api, api.call("XdmfGridCollectionGetUnstructuredGrid", c, i))
                 for i in range(api.call("XdmfGridCollectionGetNumberUnstructuredGrids", c))]
        steps.append(Step(api.call("XdmfGridCollectionGetName", c).decode(),
                          api.call("XdmfTimeGetValue", time) if time else float("nan"),
                          api.call("XdmfGridCollectionGetType", c, ctypes.byref(status)),
                          {g.name: g for g in grids}))
    return steps

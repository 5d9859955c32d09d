"""Read spudsim's run output (results.h5, summary.json) into numpy arrays.

    import spudsim
    with spudsim.open_run("out/baseline") as run:
        r = run.results
        f = r.frame(-1)                    # the last frame: f.position (n x 3) m, f.id, f.units
        tr = r.trajectories(("position", "velocity"))  # by potato id, NaN where absent
        speed = r.device.activity.mean_speed           # /device series, m/s

The layout is src/io/results_writer.h's; this package reads layout version <= LAYOUT_VERSION and refuses
newer files, as the C++ ResultsReader does.
"""
from .device import Device, Table, stage_table
from .errors import ResultsError
from .frames import Frame, PartsFrame
from .layout import LAYOUT_VERSION, STAGES
from .model import Part, Template, Zone
from .results import Header, Results
from .run import Run, read_summary
from .trajectories import Trajectories


def open_results(path):
    """results.h5 at `path` (Results)."""
    return Results(path)


def open_run(folder):
    """An output folder (or its results.h5): Run, with .results and .summary."""
    return Run(folder)


__all__ = ["Device", "Frame", "Header", "LAYOUT_VERSION", "Part", "PartsFrame", "Results", "ResultsError", "Run",
           "STAGES", "Table", "Template", "Trajectories", "Zone", "open_results", "open_run", "read_summary",
           "stage_table"]

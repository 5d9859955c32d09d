"""python/examples/zone_velocity.py runs on a real metering run."""
import csv
import importlib.util
import subprocess
import sys

import numpy as np
import pytest

import spudsim
from conftest import REPO

SCRIPT = REPO / "python/examples/zone_velocity.py"


def run_script(*args):
    return subprocess.run([sys.executable, str(SCRIPT), *map(str, args)], capture_output=True, text=True, timeout=60)


def test_csv_holds_the_sensor_and_the_frames(meter_run, tmp_path):
    done = run_script(meter_run, "--csv", tmp_path / "fig.csv")
    assert done.returncode == 0, done.stderr
    with open(tmp_path / "fig.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    with spudsim.open_results(meter_run / "results.h5") as r:
        activity, frames = r.device.activity, len(r)
    sensor = [float(x["mean_speed_m_s"]) for x in rows if x["series"] == "activity sensor"]
    from_frames = [x for x in rows if x["series"] == "frames in activity_zone"]
    np.testing.assert_array_equal(sensor, activity.mean_speed)
    assert len(from_frames) == frames
    assert all(0 < float(x["mean_speed_m_s"]) < 3 for x in from_frames)


def test_png_or_its_requirement_named(meter_run, tmp_path):
    done = run_script(meter_run, "--out", tmp_path / "fig.png")
    if importlib.util.find_spec("matplotlib") is None:
        assert done.returncode != 0 and "matplotlib" in done.stderr
    else:
        assert done.returncode == 0, done.stderr
        assert (tmp_path / "fig.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_not_a_metering_run_is_named(box_run, tmp_path):
    done = run_script(box_run, "--csv", tmp_path / "fig.csv")
    assert done.returncode != 0 and f"{box_run / 'results.h5'}: no /device group" in done.stderr


@pytest.mark.parametrize("args", [[], ["--out"]])
def test_usage_errors(meter_run, args):
    assert run_script(meter_run, *args).returncode == 2

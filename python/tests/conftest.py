"""Fixtures: real results files, made at test time by the built spudsim (SPUDSIM_EXECUTABLE, default
build/spudsim from the repository root), once per session. About 10 s on one core:
  box    scenes/default.yaml for 0.3 s: 30 potatoes dropped in a box, no device (no /device, no summary.json)
  fill   scenes/paper/baseline.yaml for 0.3 s from empty: the fill adds potatoes frame by frame
  meter  baseline.yaml from tests/data/baseline_filled_1s.bin to 1.6 s: spoons pass, the outlet removes
"""
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "python"))  # import the package under test, not an installed one


@pytest.fixture(scope="session")
def executable(tmp_path_factory):
    """The spudsim executable, copied: the build folder's may be relinked while the tests run."""
    given = Path(os.environ.get("SPUDSIM_EXECUTABLE", "build/spudsim"))
    path = given if given.is_absolute() else REPO / given
    if not (path.is_file() and os.access(path, os.X_OK)):
        pytest.fail(f"{path}: no spudsim executable; build it, or set SPUDSIM_EXECUTABLE")
    copy = tmp_path_factory.mktemp("bin") / "spudsim"
    shutil.copy2(path, copy)
    return copy


def spudsim(executable, *args, check=True):
    """Runs `spudsim ARGS` from the repository root (scene paths in the scenes are relative to it)."""
    done = subprocess.run([str(executable), *map(str, args)], cwd=REPO, capture_output=True, text=True, timeout=120)
    if check and done.returncode != 0:
        pytest.fail(f"spudsim {' '.join(map(str, args))} exited {done.returncode}:\n{done.stderr[-2000:]}")
    return done


def _run(executable, tmp_path_factory, name, *args):
    out = tmp_path_factory.mktemp(name)
    spudsim(executable, "run", *args, "--out", out, "--threads", "1", "--quiet")
    return out


@pytest.fixture(scope="session")
def box_run(executable, tmp_path_factory):
    return _run(executable, tmp_path_factory, "box", "scenes/default.yaml", "--set", "simulation.duration=0.3")


@pytest.fixture(scope="session")
def fill_run(executable, tmp_path_factory):
    return _run(executable, tmp_path_factory, "fill", "scenes/paper/baseline.yaml", "--set", "simulation.duration=0.3")


@pytest.fixture(scope="session")
def meter_run(executable, tmp_path_factory):
    return _run(executable, tmp_path_factory, "meter", "scenes/paper/baseline.yaml",
                "--restart", "tests/data/baseline_filled_1s.bin", "--set", "simulation.duration=1.6")

"""Every refusal names the file, in the C++ reader's words, and the C++ reader (through `spudsim export`)
refuses the same files with the same text."""
import shutil

import h5py
import numpy as np
import pytest

import spudsim
from conftest import spudsim as cli


def refused(path):
    with pytest.raises(spudsim.ResultsError) as e:
        spudsim.open_results(path)
    return str(e.value)


def cpp_refused(executable, path, tmp_path):
    done = cli(executable, "export", path, "--out", tmp_path / "csv", check=False)
    assert done.returncode != 0
    return done.stderr.strip().removeprefix("error: ")


def test_missing_file_is_named(executable, tmp_path):
    path = tmp_path / "none.h5"
    assert refused(path) == f"{path}: no such file"
    assert cpp_refused(executable, path, tmp_path) == f"{path}: no such file"


def test_folder_is_not_a_file(tmp_path):
    assert refused(tmp_path) == f"{tmp_path}: not a file"


def test_text_file_is_not_hdf5(executable, tmp_path):
    path = tmp_path / "results.h5"
    path.write_text("time,count\n0,1\n")
    assert refused(path) == f"{path}: not an HDF5 file"
    assert cpp_refused(executable, path, tmp_path) == f"{path}: not an HDF5 file"


def test_other_format_is_refused(executable, tmp_path):
    path = tmp_path / "other.h5"
    with h5py.File(path, "w") as f:
        f.attrs["format"] = np.bytes_("netcdf-ish")  # fixed-length, as the C++ reader requires
        f.create_group("frames")
    message = f"{path}: not a spudsim results file (format 'netcdf-ish')"
    assert refused(path) == message
    assert cpp_refused(executable, path, tmp_path) == message


def test_hdf5_file_without_spudsim_content_is_refused(tmp_path):
    path = tmp_path / "plain.h5"
    with h5py.File(path, "w") as f:
        f["x"] = np.arange(3)
    assert refused(path).startswith(f"{path}: not a spudsim results file")


def test_newer_layout_is_refused_by_both_readers(executable, box_run, tmp_path):
    path = tmp_path / "v2.h5"
    shutil.copy(box_run / "results.h5", path)
    with h5py.File(path, "r+") as f:
        assert f.attrs["format_version"] == spudsim.LAYOUT_VERSION == 1
        f.attrs.modify("format_version", np.uint64(2))
    message = f"{path}: results layout version 2; this spudsim reads up to 1"
    assert refused(path) == message
    assert cpp_refused(executable, path, tmp_path) == message


def test_file_without_version_reads_as_version_1(box_run, tmp_path):
    path = tmp_path / "old.h5"
    shutil.copy(box_run / "results.h5", path)
    with h5py.File(path, "r+") as f:
        del f.attrs["format_version"]
    with spudsim.open_results(path) as r:
        assert r.layout_version == 1 and len(r) == 7


def test_missing_dataset_names_file_and_frame(executable, box_run, tmp_path):
    path = tmp_path / "cut.h5"
    shutil.copy(box_run / "results.h5", path)
    with h5py.File(path, "r+") as f:
        del f["frames/000003/velocity"]
    with spudsim.open_results(path) as r:
        r.frame(2)  # the others still read
        with pytest.raises(spudsim.ResultsError) as e:
            r.frame(3)
    assert str(e.value) == f"{path}: /frames/000003: no dataset velocity"
    done = cli(executable, "zone", path, "--lo", "-1,-1,-1", "--hi", "1,1,1", "--out", tmp_path / "z.csv", check=False)
    assert done.returncode != 0 and f"{path}: /frames/000003" in done.stderr  # C++ names them too


def test_bad_summary_is_named(box_run, tmp_path):
    folder = tmp_path / "run"
    folder.mkdir()
    shutil.copy(box_run / "results.h5", folder / "results.h5")
    (folder / "summary.json").write_text("{\"passages\": ")
    with pytest.raises(spudsim.ResultsError) as e:
        spudsim.open_run(folder)
    assert str(e.value).startswith(f"{folder / 'summary.json'}: not a readable summary")


def test_missing_run_folder_is_named(tmp_path):
    with pytest.raises(spudsim.ResultsError, match="nowhere: no such folder"):
        spudsim.open_run(tmp_path / "nowhere")

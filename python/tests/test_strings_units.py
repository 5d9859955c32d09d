"""Strings come back as str (h5py gives the writer's fixed-length strings as bytes, b'm/s'), and the units
the file carries are exposed."""
import h5py
import numpy as np

import spudsim
from conftest import REPO, spudsim as cli


def test_header_strings_are_decoded(executable, box_run):
    with spudsim.open_results(box_run / "results.h5") as r:
        h = r.header
    for text in (h.format, h.scene_file, h.scene_name, h.scene_text, h.spudsim_version):
        assert type(text) is str
    assert h.format == "spudsim-results"
    assert h.scene_file == "scenes/default.yaml"
    assert h.scene_text == (REPO / "scenes/default.yaml").read_text()  # the scene as read, unmodified
    assert h.overrides == ["simulation.duration=0.3"]
    assert h.duration == 0.3 and h.units["duration"] == "s"
    assert h.spudsim_version == cli(executable, "--version").stdout.strip()
    assert all(not isinstance(v, (bytes, np.bytes_)) for v in h.attributes.values())


def test_names_are_decoded(meter_run):
    with spudsim.open_results(meter_run / "results.h5") as r:
        assert [t.name for t in r.templates] == ["potato_round", "potato_oval", "potato_irregular"]
        assert {t.material for t in r.templates} == {"potato"}
        assert [z.name for z in r.sensor_zones] == ["activity_zone", "clearing_zone", "bulk_density_zone"]
        names = [p.name for p in r.parts]
    assert names[:4] == ["seed_box", "chain_rack", "seed_separator", "carrying_box"]
    assert names[4:] == [f"spoon_{i:02d}" for i in range(12)]  # numeric order: /parts/10 after /parts/9


def test_every_dataset_unit_is_exposed_as_text(meter_run):
    """Walk the file with h5py: each dataset's units attribute reaches the user decoded, where the package
    exposes that dataset."""
    path = meter_run / "results.h5"
    with h5py.File(path) as f:
        stored = {}

        def keep(name, obj):  # returns None: h5py stops the walk at the first other value
            if isinstance(obj, h5py.Dataset):
                stored[name] = obj.attrs["units"].decode()
        f.visititems(keep)
    assert all(stored.values())  # the writer gives every dataset one
    with spudsim.open_results(path) as r:
        exposed = {f"frames/000002/{k}": v for k, v in r.frame(2).units.items()}
        exposed |= {f"templates/1/{k}": v for k, v in r.templates[1].units.items()}
        exposed |= {f"parts/11/{k}": v for k, v in r.parts[11].units.items()}
        for series in spudsim.Device.SERIES:
            exposed |= {f"device/{series}/{k}": v for k, v in getattr(r.device, series).units.items()}
        exposed |= {f"impacts/{k}": v for k, v in r.impacts.units.items()}
    assert exposed and all(type(v) is str for v in exposed.values())
    assert exposed == {k: stored[k] for k in exposed}
    covered = {k for k in stored if k.startswith(("frames/000002/", "templates/1/", "parts/11/", "device/", "impacts/"))}
    assert covered == set(exposed)
    assert exposed["frames/000002/velocity"] == "m/s" and exposed["device/activity/bulk_density"] == "kg/m^3"
    assert exposed["device/loads/torque"] == "N m" and exposed["templates/1/principal_inertia"] == "kg m^2"

"""The common HDF5 writer's files open as labelled Datasets through xarray's h5netcdf engine."""
import numpy as np

from analysis import open_group, provenance
from conftest import run


def test_written_file_has_named_dimensions_and_provenance(bin_dir, tmp_path):
    out = tmp_path / "sample.h5"
    r = run([bin_dir / "h5-sample", out])
    assert r.returncode == 0, r.stderr
    ds = open_group(out, "profiles")
    assert ds["density"].dims == ("time", "x")
    np.testing.assert_allclose(ds["time"], [0.0, 0.05, 0.1])
    np.testing.assert_allclose(ds["density"].sel(time=0.05, x=0.75), 4.0)
    assert ds["x"].attrs["units"] == "lambda1"
    attrs = provenance(out)
    assert attrs["engine"] == "h5-sample" and attrs["seed"] == 7 and attrs["walls"] == "reflective"
    assert set(attrs) >= {"version", "git_commit"}
    np.testing.assert_allclose(attrs["snapshots"], [0.3, 1.5])
    assert ds.attrs["eps"] == 0.95


def test_unwritable_output_is_a_one_line_error(bin_dir, tmp_path):
    r = run([bin_dir / "h5-sample", tmp_path / "missing" / "x.h5"])
    assert r.returncode != 0
    assert len(r.stderr.strip().splitlines()) == 1 and "cannot write" in r.stderr

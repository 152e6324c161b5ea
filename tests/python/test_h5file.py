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


MD_RUN = ["--n", "1200", "--ly", "3", "--t-therm", "1", "--t-end", "1", "--dt-out", "0.05", "--snapshots", "0.3",
          "--progress", "off"]
CONTINUUM_RUN = ["--dim", "2", "--length", "10", "--height", "3", "--dx", "0.3", "--t-end", "1", "--dt-out", "0.1",
                 "--snapshots", "0.3"]


def engine_runs(bin_dir):
    return [(bin_dir / "granular-md", MD_RUN), (bin_dir / "granular-continuum", CONTINUUM_RUN)]


def datasets(path):
    import h5py
    found = []
    with h5py.File(path, "r") as f:
        f.visititems(lambda name, obj: found.append((name, obj.size, obj.fletcher32, obj.chunks))
                     if isinstance(obj, h5py.Dataset) else None)
    return found


def test_every_dataset_carries_a_fletcher32_checksum(bin_dir, tmp_path):
    for engine, flags in engine_runs(bin_dir):
        out = tmp_path / f"{engine.name}.h5"
        r = run([engine, *flags, "--out", out])
        assert r.returncode == 0, r.stderr
        found = datasets(out)
        assert len(found) > 10
        unchecked = [name for name, size, fletcher32, _ in found if size > 0 and not fletcher32]
        assert unchecked == [], f"{engine.name}: datasets without a checksum: {unchecked}"


def test_a_flipped_byte_is_a_read_error_not_a_value(bin_dir, tmp_path):
    import h5py
    import pytest
    out = tmp_path / "md.h5"
    assert run([bin_dir / "granular-md", *MD_RUN, "--out", out]).returncode == 0
    with h5py.File(out, "r") as f:
        good = f["profiles/count"][...]
        offset = f["profiles/count"].id.get_chunk_info(0).byte_offset
    data = bytearray(out.read_bytes())
    data[offset + 5] ^= 0x10
    out.write_bytes(bytes(data))
    with h5py.File(out, "r") as f, pytest.raises(OSError, match="(?i)checksum|filter|can't read"):
        f["profiles/count"][...]
    assert good.sum() > 0


def test_disk_full_is_exit_1_with_one_line_and_no_file(bin_dir, tmp_path):
    # A file-size limit makes every write past 100 kB fail as a full disk does (ENOSPC, here EFBIG);
    # SIGXFSZ ignored, as a full disk sends no signal. The failed flush must not crash the exit.
    import resource
    import signal

    def small_disk():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (100_000, 100_000))

    for engine, flags in engine_runs(bin_dir):
        out = tmp_path / engine.name / "run.h5"
        out.parent.mkdir()
        r = run([engine, *flags, "--out", out], preexec_fn=small_disk)
        assert r.returncode == 1, f"{engine.name}: exit {r.returncode}: {r.stderr}"
        assert len(r.stderr.strip().splitlines()) == 1 and "cannot" in r.stderr, r.stderr
        assert list(out.parent.iterdir()) == []


def test_same_run_gives_the_same_bytes_whatever_its_path(bin_dir, tmp_path):
    for engine, flags in engine_runs(bin_dir):
        a, b = tmp_path / "a" / "run.h5", tmp_path / "b" / "elsewhere-named.h5"
        for out in (a, b):
            out.parent.mkdir(exist_ok=True)
            r = run([engine, *flags, "--timing", "off", "--out", out])
            assert r.returncode == 0, r.stderr
        assert a.read_bytes() == b.read_bytes(), engine.name

"""Reading engine outputs (SPEC section 7) as labelled xarray Datasets."""
from __future__ import annotations

import os
import sys
import warnings
from contextlib import contextmanager
from pathlib import Path

import h5py
import numpy as np
import xarray as xr


def provenance(path: str | Path) -> dict:
    """Root attributes of an engine output: engine, version, git commit, every parameter, run statistics."""
    with h5py.File(path, "r") as f:
        return {k: _plain(v) for k, v in f.attrs.items()}


def open_netcdf(path: str | Path, group: str | None = None) -> xr.Dataset:
    """A netCDF/HDF5 file (or one group of it) read into memory through h5netcdf; the file is closed after."""
    with xr.open_dataset(path, engine="h5netcdf", group=group) as ds:
        return ds.load()


def temporary_path(path: str | Path) -> Path:
    """Where a product is written before it is renamed to ``path``: ``<name>.tmp-<pid>`` beside it, as the
    engines do (so no half-written file stands under the final name, and .gitignore covers it)."""
    path = Path(path)
    return path.with_name(f"{path.name}.tmp-{os.getpid()}")


@contextmanager
def replacing(path: str | Path):
    """The temporary path to write instead of ``path``: renamed to it when the block completes, removed
    if the block fails, so that neither a half-written product nor a stray temporary is left."""
    path = Path(path)
    tmp = temporary_path(path)
    try:
        yield tmp
        tmp.replace(path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def write_text(path: str | Path, text: str) -> Path:
    """A text product (JSON, Markdown, TeX), written through replacing()."""
    with replacing(path) as tmp:
        tmp.write_text(text)
    return Path(path)


def write_netcdf(ds: xr.Dataset, path: str | Path, **to_netcdf) -> Path:
    """Write through h5netcdf to a temporary name renamed when complete (replacing()), byte for byte the
    same for the same Dataset: attributes sorted by name, each variable's ``coordinates`` attribute in
    sorted order (xarray's follows the order of a set, so PYTHONHASHSEED), no HDF5 object time stamps."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with replacing(path) as tmp, untimed_hdf5(), warnings.catch_warnings():
        warnings.filterwarnings("ignore", "cannot serialize global coordinates")  # (canonical() wrote them)
        canonical(ds).to_netcdf(tmp, engine="h5netcdf", **to_netcdf)
    return path


def write_netcdf_part(ds: xr.Dataset, path: str | Path, **to_netcdf) -> None:
    """One part of a file written in several calls (the root with mode="w", then groups with mode="a",
    group="..."), as canonically as write_netcdf; the caller writes to a temporary name (replacing())."""
    with untimed_hdf5(), warnings.catch_warnings():
        warnings.filterwarnings("ignore", "cannot serialize global coordinates")  # (canonical() wrote them)
        canonical(ds).to_netcdf(path, engine="h5netcdf", **to_netcdf)


def canonical(ds: xr.Dataset) -> xr.Dataset:
    """A shallow copy of ``ds`` whose serialised form does not depend on insertion or hash order."""
    out = ds.copy(deep=False)
    out.attrs = dict(sorted(ds.attrs.items()))
    extra = [name for name, c in out.coords.items() if name not in out.dims]
    attached = set()
    for name, v in out.variables.items():
        v.attrs = dict(sorted(v.attrs.items()))
        if "coordinates" not in v.encoding and "coordinates" not in v.attrs and name not in extra:
            mine = sorted(str(c) for c in extra if set(out[c].dims) <= set(v.dims))
            attached.update(mine)
            if mine:
                v.encoding["coordinates"] = " ".join(mine)
    # (coordinates no variable lies on: xarray lists them, in set order, in a global attribute)
    unattached = sorted(str(c) for c in extra if str(c) not in attached)
    if unattached and "coordinates" not in out.attrs:
        out.attrs = dict(sorted({**out.attrs, "coordinates": " ".join(unattached)}.items()))
    return out


@contextmanager
def untimed_hdf5():
    """Files h5py creates inside the block carry no creation or modification times. h5py already
    leaves them out of datasets; its root group (made from the file creation property list) and
    groups keep HDF5's default, time stamps, and so would differ on every write."""
    files = sys.modules[h5py.File.__module__]
    groups = sys.modules[h5py.Group.__module__]
    make_fcpl, create_group = files.make_fcpl, h5py.Group.create_group

    def untimed_fcpl(*args, **kwargs):
        plist = make_fcpl(*args, **kwargs) or h5py.h5p.create(h5py.h5p.FILE_CREATE)
        plist.set_obj_track_times(False)
        return plist

    def untimed_group(self, name, track_order=None):
        with groups.phil:
            name, lcpl = self._e(name, lcpl=True)
            gcpl = h5py.h5p.create(h5py.h5p.GROUP_CREATE)
            gcpl.set_obj_track_times(False)
            if track_order if track_order is not None else h5py.get_config().track_order:
                gcpl.set_link_creation_order(h5py.h5p.CRT_ORDER_TRACKED | h5py.h5p.CRT_ORDER_INDEXED)
                gcpl.set_attr_creation_order(h5py.h5p.CRT_ORDER_TRACKED | h5py.h5p.CRT_ORDER_INDEXED)
            return h5py.Group(h5py.h5g.create(self.id, name, lcpl=lcpl, gcpl=gcpl))

    files.make_fcpl, h5py.Group.create_group = untimed_fcpl, untimed_group
    try:
        yield
    finally:
        files.make_fcpl, h5py.Group.create_group = make_fcpl, create_group


def open_group(path: str | Path, group: str = "profiles") -> xr.Dataset:
    """One group of an engine output as a Dataset with named dimensions; the root provenance is in ``attrs``.

    The data are loaded into memory and the file is closed, so outputs can be renamed or removed afterwards.
    """
    ds = open_netcdf(path, group)
    ds.attrs = {**provenance(path), **ds.attrs, "source": str(path)}
    return ds


def open_members(paths, group: str = "profiles", variables=None) -> xr.Dataset:
    """One group of several runs (e.g. the seeds of an MD case) stacked along a ``member`` dim.

    The ``member`` coordinate is each run's seed; the grids must agree exactly. ``variables``
    limits what is kept (memory); root provenance of the first run is in ``attrs``.
    """
    parts, seeds = [], []
    for p in paths:
        ds = open_group(p, group)
        seeds.append(int(ds.attrs.get("seed", len(seeds))))
        parts.append(ds if variables is None else ds[list(variables)])
    out = xr.concat(parts, dim="member", join="exact", coords="minimal", compat="override",
                    combine_attrs="override")
    return out.assign_coords(member=seeds)


def open_snapshots(path: str | Path) -> list[xr.Dataset]:
    """Every ``/snapshots/<i>`` group (MD disks x, y, vx, vy or continuum 2D density, T on x, y),
    in time order, each with its ``time`` in attrs."""
    with h5py.File(path, "r") as f:
        names = sorted(f["snapshots"].keys(), key=int) if "snapshots" in f else []
    snaps = [open_group(path, f"snapshots/{name}") for name in names]
    return sorted(snaps, key=lambda s: float(s.attrs["time"]))


def _plain(value):
    if isinstance(value, bytes):
        return value.decode()
    if isinstance(value, np.generic):
        return value.item()
    return value

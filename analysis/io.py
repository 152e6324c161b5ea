"""Reading engine outputs (SPEC section 7) as labelled xarray Datasets."""
from __future__ import annotations

from pathlib import Path

import h5py
import numpy as np
import xarray as xr


def provenance(path: str | Path) -> dict:
    """Root attributes of an engine output: engine, version, git commit, every parameter, run statistics."""
    with h5py.File(path, "r") as f:
        return {k: _plain(v) for k, v in f.attrs.items()}


def open_group(path: str | Path, group: str = "profiles") -> xr.Dataset:
    """One group of an engine output as a Dataset with named dimensions; the root provenance is in ``attrs``.

    The data are loaded into memory and the file is closed, so outputs can be renamed or removed afterwards.
    """
    with xr.open_dataset(path, engine="h5netcdf", group=group) as ds:
        ds = ds.load()
    ds.attrs = {**provenance(path), **ds.attrs, "source": str(path)}
    return ds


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

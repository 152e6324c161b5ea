"""Analysis products on disk: the diagnostics of one case (analysis.diagnostics) written as a JSON file of
numbers plus a netCDF file of the curves and fits, and read back into the same dict, so that claims,
figures and the manuscript use one computation.

    <stem>.json : model, up, eps, ustar, x_s_max, pullback, stall, developed_speed, equilibrium, instability
    <stem>.nc   : groups front (shock_front, shock_front_density, front_velocity), particle_paths,
                  relaxation, relaxation_floored, repressurisation, repressurisation_event, instability
                  (the series the onset was read from, and its standard error)
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import xarray as xr

from .io import open_netcdf, replacing, write_netcdf, write_netcdf_part

GROUPS = {"front": ("shock_front", "shock_front_density", "front_velocity"),
          "particle_paths": ("particle_paths",), "relaxation": (), "relaxation_floored": (), "repressurisation": (),
          "repressurisation_event": ()}


def plain(v):
    if isinstance(v, dict):
        return {str(k): plain(x) for k, x in v.items()}
    if isinstance(v, (list, tuple, np.ndarray)):
        return [plain(x) for x in v]
    if isinstance(v, (bool, np.bool_)):
        return bool(v)
    if isinstance(v, np.integer):
        return int(v)
    if isinstance(v, (float, np.floating)):
        return float(v) if np.isfinite(v) else None
    return v


def flag(value):
    """A yes/no diagnostic as True, False or None (undefined). A flag stored as None comes back from
    its product file as NaN (JSON null, _unplain), and NaN must not pass for True."""
    if value is None or (np.ndim(value) == 0 and isinstance(value, (float, np.floating)) and not np.isfinite(value)):
        return None
    return bool(value)


def _unplain(v):
    """JSON null back to NaN for numbers (dict keys of the onsets back to int bands)."""
    if isinstance(v, dict):
        return {(int(k) if k.isdigit() else k): _unplain(x) for k, x in v.items()}
    if isinstance(v, list):
        return [_unplain(x) for x in v]
    return np.nan if v is None else v


def _with(stem: Path, suffix: str) -> Path:
    # Not Path.with_suffix: case stems hold dots (md_up20_eps0.95).
    return stem.with_name(stem.name + suffix)


def _write_groups(diag: dict, path: Path, provenance: dict | None) -> None:
    """The diagnostics' arrays in the groups of GROUPS (and the instability series), provenance as root
    attributes; a valid file even with nothing but numbers."""
    mode = "w"
    if provenance is not None:
        write_netcdf_part(xr.Dataset(attrs=provenance), path, mode=mode)
        mode = "a"
    for group, names in GROUPS.items():
        if names:
            present = [n for n in names if n in diag]
            if not present:
                continue
            ds = xr.Dataset({n: diag[n] for n in present})
        elif group in diag:
            ds = diag[group]
        else:
            continue
        write_netcdf_part(ds, path, group=group, mode=mode, invalid_netcdf=True)
        mode = "a"
    if "instability" in diag:
        inst = diag["instability"]
        series = xr.Dataset({n: inst[n] for n in ("series", "series_se") if n in inst})
        write_netcdf_part(series, path, group="instability", mode=mode, invalid_netcdf=True)
        mode = "a"
    if mode == "w":
        write_netcdf_part(xr.Dataset(), path)


def save_diagnostics(diag: dict, stem: str | Path, provenance: dict | None = None) -> list[Path]:
    """<stem>.json and <stem>.nc; provenance (manifest.stamp) becomes the JSON's "provenance" entry and
    the netCDF file's root attributes."""
    stem = Path(stem)
    stem.parent.mkdir(parents=True, exist_ok=True)
    numbers = {k: v for k, v in diag.items() if not isinstance(v, (xr.DataArray, xr.Dataset))}
    if "instability" in numbers:
        numbers["instability"] = {k: v for k, v in numbers["instability"].items() if k not in ("series", "series_se")}
    if provenance is not None:
        numbers["provenance"] = provenance
    js, nc = _with(stem, ".json"), _with(stem, ".nc")
    with replacing(nc) as tmp_nc, replacing(js) as tmp_js:  # (both renamed only once both are written)
        _write_groups(diag, tmp_nc, provenance)
        tmp_js.write_text(json.dumps(plain(numbers), indent=1))
    return [js, nc]


def load_case_diagnostics(files) -> dict:
    """The diagnostics of every case whose .json/.nc pair is among ``files`` (a rule's input), by case name."""
    return {s.name: load_diagnostics(s) for s in sorted({Path(p).with_suffix("") for p in files})}


def load_diagnostics(stem: str | Path) -> dict:
    stem = Path(stem)
    diag = _unplain(json.loads(_with(stem, ".json").read_text()))
    nc = _with(stem, ".nc")
    import h5py
    with h5py.File(nc, "r") as f:
        groups = [g for g in f.keys() if isinstance(f[g], h5py.Group)]
    for group in groups:
        ds = open_netcdf(nc, group)
        if group in ("front", "particle_paths"):
            diag.update({n: ds[n] for n in ds.data_vars})
        elif group == "instability":
            diag["instability"].update({n: ds[n] for n in ds.data_vars})
        else:
            diag[group] = ds
    return diag


def save_families(families: xr.Dataset, path: str | Path, provenance: dict | None = None) -> Path:
    """The characteristic families of one case (analysis.characteristics.families)."""
    if provenance is not None:
        families = families.assign_attrs(provenance)
    return write_netcdf(families, path, invalid_netcdf=True)

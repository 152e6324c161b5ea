"""Analysis products on disk: the diagnostics of one case (analysis.diagnostics, an analysis.records
CaseDiagnostics) written as a JSON file of numbers plus a netCDF file of the curves and fits, and read back
into the same record, so that claims, figures and the manuscript use one computation.

    <stem>.json : model, up, eps, ustar, x_s_max, pullback, stall, developed_speed, equilibrium, instability
    <stem>.nc   : groups front (shock_front, shock_front_density, front_velocity), particle_paths,
                  relaxation, relaxation_floored, repressurisation, repressurisation_event, instability
                  (the series the onset was read from, and its standard error)
"""
from __future__ import annotations

import json
from pathlib import Path

import xarray as xr

from . import records
from .io import open_netcdf, replacing, write_netcdf, write_netcdf_part
from .records import CaseDiagnostics, flag, plain  # noqa: F401 (flag: re-exported for the products' readers)

GROUPS = {"front": ("shock_front", "shock_front_density", "front_velocity"),
          "particle_paths": ("particle_paths",), "relaxation": (), "relaxation_floored": (), "repressurisation": (),
          "repressurisation_event": ()}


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


def save_diagnostics(diag: CaseDiagnostics, stem: str | Path, provenance: dict | None = None) -> list[Path]:
    """<stem>.json and <stem>.nc; provenance (manifest.stamp) becomes the JSON's "provenance" entry and
    the netCDF file's root attributes."""
    stem = Path(stem)
    stem.parent.mkdir(parents=True, exist_ok=True)
    if provenance is not None:
        diag = records.updated(diag, provenance=provenance)
    js, nc = _with(stem, ".json"), _with(stem, ".nc")
    with replacing(nc) as tmp_nc, replacing(js) as tmp_js:  # (both renamed only once both are written)
        _write_groups(diag, tmp_nc, provenance)
        tmp_js.write_text(json.dumps(plain(diag), indent=1))
    return [js, nc]


def load_case_diagnostics(files) -> dict:
    """The diagnostics of every case whose .json/.nc pair is among ``files`` (a rule's input), by case name."""
    return {s.name: load_diagnostics(s) for s in sorted({Path(p).with_suffix("") for p in files})}


def load_diagnostics(stem: str | Path, kind=CaseDiagnostics) -> CaseDiagnostics:
    """The product <stem>.json/.nc as the record ``kind`` (a case's diagnostics; records.MapCase for the map's)."""
    stem = Path(stem)
    diag = records.from_plain(kind, json.loads(_with(stem, ".json").read_text()))
    nc = _with(stem, ".nc")
    import h5py
    with h5py.File(nc, "r") as f:
        groups = [g for g in f.keys() if isinstance(f[g], h5py.Group)]
    arrays = {}
    for group in groups:
        ds = open_netcdf(nc, group)
        if group in ("front", "particle_paths"):
            arrays.update({n: ds[n] for n in ds.data_vars})
        elif group == "instability":
            arrays["instability"] = records.updated(diag.instability, **{n: ds[n] for n in ds.data_vars})
        else:
            arrays[group] = ds
    return records.updated(diag, **arrays)


def save_families(families: xr.Dataset, path: str | Path, provenance: dict | None = None) -> Path:
    """The characteristic families of one case (analysis.characteristics.families)."""
    if provenance is not None:
        families = families.assign_attrs(provenance)
    return write_netcdf(families, path, invalid_netcdf=True)

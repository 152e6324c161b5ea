"""Ensemble reduction of MD members and reduced per-case files (SPEC sections 3, 5 and 7).

Each MD member writes, at every output time t_k, the raw strip moments (count, Σv_x, Σv_y, Σv_x²,
Σv_y², Σv_xv_y; piston-frame velocities, m = 1). The ensemble fields are derived from the moments
*summed over members* (an exact union of the members' disks), not from averaged derived fields:

    ρ/ρ1 = Σcount / (M A_strip n1),   u = Σv / Σcount,
    T_xx = Σv_x²/Σcount - u_x²,  T_yy likewise (code units),  T/T1 = T_xx + T_yy  (T = (T_xx+T_yy)/2, T1 = ½),

with A_strip = Δx L_y (less the part beyond the far wall, which the piston approaches). The standard error of every field is the spread of the members' own
derived fields, std(ddof=1)/√M (members whose strip is empty are left out). The measured pressure
is rebuilt the same way, from the summed moments and the summed raw virial sums (engine: the
collisions of (t_{k-1}, t_k], Δt = Δt_out; at t_0 = 0 the last Δt_out of thermalisation, or all
of it if shorter):

    P_xx = [Σv_x² - (Σv_x)²/Σcount] / (M A_strip) + Σ J_x r_x / (M A_strip Δt),   p = ½ tr P,

so that its kinetic part is taken about the ensemble's flow velocity, as T is: a member's own strip
mean (about 86 disks upstream) biases its kinetic part low by 1/86, and the member mean of the
engine's p had read p/p1 = 0.989 in the upstream gas. Members written without the virial sums fall
back to the member mean of p. The errors of the pooled p and p_xx are jackknife errors over the
members (leave-one-out pools). The collision statistics are member means with their standard
error; the 2D count field is the member mean.
The transverse power used by the instability measure (analysis.instability) is computed per member
and pooled, with a jackknife standard error; so is the uncertainty of quantities read off the shock
front: ``shock_front_jackknife`` (member, time) holds the front of each leave-one-out ensemble, and
``p_jackknife`` (member, time, x) the leave-one-out mean pressure.

Continuum runs are reduced to the same variable names (no standard errors: they are deterministic).
Reduced files: ``reduced/md_up20_eps0.95.nc`` etc., written and read with h5netcdf.
"""
from __future__ import annotations

from pathlib import Path
import warnings
from typing import Iterable, Sequence

import numpy as np
import xarray as xr

from . import closures, instability, manifest, shock
from .config import case_tag, member_seed
from .statistics import jackknife_error
from .io import open_group, open_netcdf, provenance, write_netcdf

MOMENTS = ("count", "sum_vx", "sum_vy", "sum_vxx", "sum_vyy", "sum_vxy")
KINETIC_FIELDS = ("density", "ux", "uy", "T", "Txx", "Tyy")
MEASURED_FIELDS = ("p", "pxx", "collisions", "inelastic_collisions", "dissipation")
VIRIAL = ("sum_virial_xx", "sum_virial_yy")
PRESSURES = ("p", "pxx")  # measured fields rebuilt from the pooled sums when the members have VIRIAL
CONTINUUM_FIELDS = ("density", "ux", "uy", "T", "Txx", "Tyy", "p", "pxx", "c", "density_rms")
UNITS = {"density": "rho1", "ux": "u_rms1", "uy": "u_rms1", "T": "T1", "Txx": "T1", "Tyy": "T1",
         "p": "p1", "pxx": "p1", "density_rms": "1"}


def strip_areas(moments: xr.Dataset, attrs: dict) -> xr.DataArray | float:
    """Area of each strip on (time, x): Δx L_y, less the part beyond the far wall.

    The far wall is at x = L_x - u_p t in the piston frame, so the strip that contains it is only
    partly inside the box (the engine normalises its density by that inside area, and so do we).
    """
    dx, ly = float(attrs["dx"]), float(attrs["ly"])
    if "lx" not in attrs:
        return dx * ly
    wall = float(attrs["lx"]) - float(attrs.get("up", 0.0)) * moments.time
    width = (wall - (moments.x - 0.5 * dx)).clip(0.0, dx)
    return width * ly


def derive_fields(moments: xr.Dataset, area, n1: float) -> xr.Dataset:
    """ρ/ρ1, u_x, u_y, T/T1, T_xx/T1, T_yy/T1 from raw strip moments (any leading dims).

    ``moments`` holds the raw moments of one member or their sum over M members; pass
    ``area = M A_strip`` for a sum (a number, or a DataArray from strip_areas). Empty strips give
    density 0 and NaN velocities and temperatures.
    """
    n = moments["count"].astype(float)
    occupied = n > 0
    nn = n.where(occupied)
    ux, uy = moments["sum_vx"] / nn, moments["sum_vy"] / nn
    # Peculiar second moments; clip round-off negatives of a nearly cold strip.
    txx = (moments["sum_vxx"] / nn - ux**2).clip(min=0.0) / closures.T1
    tyy = (moments["sum_vyy"] / nn - uy**2).clip(min=0.0) / closures.T1
    density = (n / (area * n1)).where(n > 0, 0.0)  # 0 also in strips wholly beyond the far wall
    out = xr.Dataset({"density": density, "ux": ux, "uy": uy,
                      "T": (txx + tyy) / 2.0, "Txx": txx, "Tyy": tyy})
    for name in out:
        out[name].attrs["units"] = UNITS[name]
    return out


def sample_intervals(time: xr.DataArray, dt_out: float, t_therm: float) -> xr.DataArray:
    """Length of the engine's tally interval ending at each sample t_k: (max(t_k - Δt_out, -t_therm), t_k]."""
    return time - np.maximum(time - dt_out, -t_therm)


def measured_pressure(sums: xr.Dataset, area, dt, p1: float) -> xr.Dataset:
    """p/p1 and P_xx/p1 from raw strip moments and virial sums (one member, or M summed with
    ``area = M A_strip``) over tally intervals of length ``dt`` (a number or sample_intervals):
    kinetic n<c_a c_a> about the strip's mean velocity plus Σ J_a r_a / (A Δt), as the engine's
    sampler forms them (SPEC section 3). NaN in empty strips, beyond the far wall, and where the
    interval is empty (t = 0 without thermalisation: no collisional part to measure)."""
    n = sums["count"].astype(float)
    nn = n.where(n > 0)
    kin_xx = (sums["sum_vxx"] - sums["sum_vx"] ** 2 / nn) / area
    kin_yy = (sums["sum_vyy"] - sums["sum_vy"] ** 2 / nn) / area
    with np.errstate(divide="ignore", invalid="ignore"):  # (an empty interval: NaN below)
        pxx = (kin_xx + sums["sum_virial_xx"] / (area * dt)) / p1
        pyy = (kin_yy + sums["sum_virial_yy"] / (area * dt)) / p1
    valid = (n > 0) & (area > 0) & (dt > 0)
    return xr.Dataset({"p": (0.5 * (pxx + pyy)).where(valid), "pxx": pxx.where(valid)})


def standard_error(da: xr.DataArray, dim: str = "member") -> xr.DataArray:
    """Standard error of the mean over ``dim``: std(ddof=1)/√(number of finite values); NaN below 2."""
    n = da.notnull().sum(dim)
    with warnings.catch_warnings():  # fewer than two members in a strip: NaN, said below
        warnings.simplefilter("ignore", RuntimeWarning)
        se = da.std(dim, ddof=1, skipna=True) / np.sqrt(n)
    return se.where(n >= 2)


def leave_one_out_mean(da: xr.DataArray, dim: str = "member") -> xr.DataArray:
    """Jackknife replicates of a member mean: replicate k is the mean over ``dim`` without member k
    (NaN values skipped, as in the mean; NaN where no other member has a value), in single precision
    (the replicates differ by about a per cent of the mean), ``dim`` first. For the uncertainty of
    what is read off the mean field, e.g. the re-pressurisation along paths (analysis.structure)."""
    finite = da.notnull()
    total, count = da.sum(dim, skipna=True), finite.sum(dim)
    others = count - finite
    loo = ((total - da.fillna(0.0)) / others).where(others > 0)
    return loo.astype("float32").transpose(dim, ...)


def reduce_members(members: Sequence[xr.Dataset] | xr.Dataset, field2d: Sequence[xr.Dataset] | None = None,
                   bands=instability.DEFAULT_BANDS, threshold: float = instability.THRESHOLD) -> xr.Dataset:
    """Reduce MD members (profiles groups, or one Dataset with a ``member`` dim) to ensemble fields.

    Returns a Dataset on (time, x) with the summed moments, the derived fields and ``<field>_se``,
    the member-mean measured pressure and collision statistics with their ``_se``; with ``field2d``
    (one field2d group per member) also ``count2d`` (member mean, dims time, x2d, y) and the
    instability measure (``instability_ratio`` and ``_se`` on time, band).
    """
    if isinstance(members, xr.Dataset):
        stacked = members
        attrs = dict(members.attrs)
    else:
        attrs = dict(members[0].attrs)
        keep = [_subset(m) for m in members]
        stacked = xr.concat(keep, dim="member", join="exact", coords="minimal", compat="override")
    n_members = stacked.sizes["member"]
    area, n1 = strip_areas(stacked, attrs), closures.number_density(float(attrs["eta"]))

    summed = stacked[list(MOMENTS)].sum("member")
    out = derive_fields(summed, n_members * area, n1)
    per_member = derive_fields(stacked[list(MOMENTS)], area, n1)
    for name in KINETIC_FIELDS:
        out[f"{name}_se"] = standard_error(per_member[name])
    for name in MOMENTS:
        out[name] = summed[name]
    pooled = all(v in stacked for v in VIRIAL)
    for name in MEASURED_FIELDS:
        if name in stacked and not (pooled and name in PRESSURES):
            out[name] = stacked[name].mean("member", skipna=True)
            out[f"{name}_se"] = standard_error(stacked[name])
    if pooled:  # the measured pressure from the pooled sums (module docstring)
        dt = sample_intervals(stacked.time, float(attrs["dt_out"]), float(attrs.get("t_therm", np.inf)))
        p1 = closures.pressure_unit(float(attrs["eta"]))
        raw = stacked[[*MOMENTS, *VIRIAL]]
        summed_raw = raw.sum("member")
        for name, da in measured_pressure(summed_raw, n_members * area, dt, p1).items():
            out[name] = da.assign_attrs(units="p1")
        if n_members >= 3:  # errors from the pooled p's own jackknife, not the members' p
            others = measured_pressure(summed_raw - raw, (n_members - 1) * area, dt, p1)
            out["p_jackknife"] = others["p"].astype("float32").transpose("member", ...)
            for name in PRESSURES:
                out[f"{name}_se"] = jackknife_error(others[name]).where(out[name].notnull())
        else:  # (too few members for a jackknife: the spread of their own p)
            for name in PRESSURES:
                if name in stacked:
                    out[f"{name}_se"] = standard_error(stacked[name])
    elif "p" in stacked and n_members >= 3:
        out["p_jackknife"] = leave_one_out_mean(stacked["p"])
    if n_members >= 3:
        # Jackknife replicates of the front: x_s(t) of the ensemble without member k (summed
        # moments less that member's), for the member-to-member uncertainty of what is read off
        # the front (a fit to the ensemble front alone sees only the scatter about its own line).
        leave_one_out = derive_fields(summed - stacked[list(MOMENTS)], (n_members - 1) * area, n1)
        out["shock_front_jackknife"] = shock.shock_front(leave_one_out).transpose("member", ...)
    if field2d is not None:
        out = out.merge(reduce_field2d(field2d, bands=bands, walls=attrs.get("walls", "reflective"), threshold=threshold,
                                       ly=float(attrs["ly"])))
    out.attrs = _netcdf_attrs({**attrs, "model": "md", "n_members": n_members,
                               "reduction": "moments summed over members; se = member std/sqrt(M)"})
    return out


def reduce_field2d(field2d: Iterable[xr.Dataset], bands=instability.DEFAULT_BANDS, threshold: float = instability.THRESHOLD,
                   walls: str = "reflective", ly: float | None = None) -> xr.Dataset:
    """Member-mean 2D counts and the pooled instability ratio, streaming over members (memory of one)."""
    total, powers = None, []
    for f in field2d:
        count = f["count"].astype(float)
        total = count if total is None else total + count
        powers.append(instability.band_power(count, bands=bands, walls=walls, ly=ly))
    m = len(powers)
    power = xr.concat(powers, dim="member")
    ratio = instability.pooled_ratio(power, threshold=threshold)
    out = xr.Dataset({"count2d": (total / m).rename(x="x2d"),
                      "instability_ratio": ratio["ratio"], "instability_ratio_se": ratio["ratio_se"],
                      "power_long": power["power_long"], "power_short": power["power_short"]})
    for name in ("instability_ratio", "instability_ratio_se"):
        out[name].attrs = {**ratio.attrs, "persist": instability.PERSIST}
    return out


class MemberError(ValueError):
    """A run that does not belong in the reduction (another case, a repeated or unexpected seed, a
    corrupted count or energy record, another engine's output): its message names the file."""


# A member's energy record: KE(t) - KE(0) = W_piston(t) - Q_dissipated(t), to round-off (the MD
# tests hold granular-md to 1e-9 of the kinetic energy; healthy runs reach about 1e-12).
ENERGY_TOLERANCE = 1e-9
# Root attributes that may differ between the members of one case: the seed, and where and by
# which build each was written (a mixed ensemble says so in engine_git_commit).
MEMBER_ATTRIBUTES = ("seed", "git_commit", "source")


def check_members(paths: Sequence[str | Path], case: str | None = None, seeds: Sequence[int] | None = None) -> None:
    """Each file an intact granular-md member of one case: the same parameters as the first (but the
    seed), the case `case` (e.g. up20_eps0.95) when given, distinct seeds, equal to `seeds` in order
    when given (the workflow's member_seed), Σ count over the strips = N at every output time, and
    the energy balance within ENERGY_TOLERANCE. Raises MemberError naming the file."""
    import h5py
    first, seen = None, {}
    for k, path in enumerate(paths):
        try:
            attrs = provenance(path)
            with h5py.File(path, "r") as f:
                count = f["profiles/count"][...] if "profiles/count" in f else None
                energy = {v: f[f"diagnostics/{v}"][...] for v in ("kinetic_energy", "piston_work", "dissipated")
                          if f"diagnostics/{v}" in f}
        except OSError as e:  # (a Fletcher-32 mismatch is one: a corrupted byte)
            raise MemberError(f"{path}: cannot be read ({e})") from None
        if attrs.get("engine") != "granular-md":
            raise MemberError(f"{path}: written by {attrs.get('engine', 'no engine')}, not granular-md")
        params = {a: v for a, v in case_attributes(attrs).items() if a not in MEMBER_ATTRIBUTES}
        params.pop("engine_git_commit", None)
        if first is None:
            first = (path, params)
        else:
            differ = sorted(a for a in set(params) | set(first[1])
                            if not _same(params.get(a), first[1].get(a)))
            if differ:
                a = differ[0]
                raise MemberError(f"{path}: {a} = {params.get(a)!r}, where {first[0]} has {first[1].get(a)!r} "
                                  "(members of one case share every parameter but the seed)")
        if case is not None and case_tag(attrs["up"], attrs["eps"]) != case:
            raise MemberError(f"{path}: a member of {case_tag(attrs['up'], attrs['eps'])}, not of {case}")
        seed = int(attrs.get("seed", -1))
        if seed in seen:
            raise MemberError(f"{path}: seed {seed} again (also {seen[seed]}): the same member twice")
        seen[seed] = path
        if seeds is not None and seed != int(seeds[k]):
            raise MemberError(f"{path}: seed {seed}, where the workflow derived {int(seeds[k])} for member {k}")
        if count is None or len(energy) < 3:
            raise MemberError(f"{path}: no profiles/count or energy diagnostics (not a complete granular-md output)")
        totals = count.sum(axis=-1)
        if not np.all(totals == int(attrs["n"])):
            t = int(np.argmax(totals != int(attrs["n"])))
            raise MemberError(f"{path}: the strips hold {totals[t]:.0f} disks at output {t}, not n = {attrs['n']}")
        ke, work, lost = energy["kinetic_energy"], energy["piston_work"], energy["dissipated"]
        imbalance = np.abs((ke - ke[0]) - (work - lost)) / np.abs(ke)
        if not np.all(imbalance <= ENERGY_TOLERANCE):
            t = int(np.argmax(~(imbalance <= ENERGY_TOLERANCE)))
            raise MemberError(f"{path}: energy balance off by {imbalance[t]:.3g} of the kinetic energy at output {t} "
                              f"(tolerance {ENERGY_TOLERANCE:g})")


def reduce_md(paths: Sequence[str | Path], bands=instability.DEFAULT_BANDS,
              threshold: float = instability.THRESHOLD, case: str | None = None,
              seeds: Sequence[int] | None = None) -> xr.Dataset:
    """Reduce the MD output files of one case (one file per seed) with their 2D fields, once
    check_members has passed them (``case`` and ``seeds`` as it takes them)."""
    check_members(paths, case=case, seeds=seeds)
    # Keep only what the reduction uses, so 25 members of the paper's size stay small in memory.
    members = [_subset(open_group(p, "profiles")) for p in paths]
    has_2d = all(_has_group(p, "field2d") for p in paths)
    field2d = (open_group(p, "field2d") for p in paths) if has_2d else None
    out = reduce_members(members, field2d=field2d, bands=bands, threshold=threshold)
    seeds = np.array([int(m.attrs.get("seed", -1)) for m in members])
    if "member" in out.dims:
        out = out.assign_coords(member=seeds)
    out.attrs = case_attributes(out.attrs)  # (they were the first member's)
    out.attrs.pop("seed", None)
    builds = sorted({str(m.attrs.get("git_commit", "unknown")) for m in members})
    out.attrs["engine_git_commit"] = builds[0] if len(builds) == 1 else "mixed: " + ", ".join(builds)
    out.attrs["seeds"] = seeds
    out.attrs["sources"] = ",".join(str(p) for p in paths)
    return out


def reduce_continuum(path: str | Path, bands=instability.DEFAULT_BANDS, threshold: float = instability.THRESHOLD,
                     planar_window=instability.PLANAR_WINDOW) -> xr.Dataset:
    """A continuum output reduced to the MD variable names; 2D runs add the density-RMS growth. A file
    another engine wrote is refused (MemberError naming it)."""
    prof = open_group(path, "profiles")
    if prof.attrs.get("engine") != "granular-continuum":
        raise MemberError(f"{path}: written by {prof.attrs.get('engine', 'no engine')}, not granular-continuum")
    out = prof[[v for v in CONTINUUM_FIELDS if v in prof]]
    dim = int(prof.attrs.get("dim", 2 if "density_rms" in prof else 1))
    if "density_rms" in prof:
        growth = instability.rms_growth(prof["density_rms"], bands=bands, planar_window=planar_window,
                                        threshold=threshold)
        out = out.assign(instability_growth=growth)
    if "incoming_rms" in prof:  # the seed reaching the front over the seeded RMS (SPEC section 9)
        ratio = prof["incoming_rms"] / float(prof.attrs["seeded_rms"])
        ratio.attrs = {"units": "1", "long_name": "RMS of the incoming gas 1-3 lambda1 ahead of the front / seeded RMS"}
        out = out.assign(seed_ratio=ratio, front=prof["front"])
    out.attrs = _netcdf_attrs({**case_attributes(prof.attrs), "model": f"cont{dim}d", "n_members": 1})
    return out


def case_attributes(run_attrs: dict) -> dict:
    """An engine run's root attributes as those of its case: the parameters and the engine (its commit
    as engine_git_commit), without the statistics of that one run (manifest.RUN_STATISTICS)."""
    out = {k: v for k, v in run_attrs.items() if k not in manifest.RUN_STATISTICS}
    if "git_commit" in out:
        out["engine_git_commit"] = out.pop("git_commit")
    return out


def case_name(attrs: dict) -> str:
    """File stem of a reduced case, e.g. ``md_up20_eps0.95``, as the workflow names it."""
    return f"{attrs['model']}_{case_tag(attrs['up'], attrs['eps'])}"


def write_reduced(ds: xr.Dataset, path: str | Path) -> Path:
    """Write a reduced case with h5netcdf, through a temporary name renamed when complete."""
    # Compressed, fields in single precision (7 significant digits, far below the ensemble's standard
    # errors): the paper's reduced files are committed. Coordinates stay double.
    encoding = {name: {"zlib": True, "complevel": 4, **({"dtype": "float32"} if v.dtype.kind == "f" else {})}
                for name, v in ds.data_vars.items() if v.ndim >= 1 and v.dtype.kind in "fiu"}
    return write_netcdf(ds, path, encoding=encoding)


def open_reduced(path: str | Path) -> xr.Dataset:
    """Read a reduced case file into memory."""
    return open_netcdf(path)


def _same(a, b) -> bool:
    """Attribute values equal (NaN equal to NaN; arrays element by element)."""
    if isinstance(a, (str, type(None))) or isinstance(b, (str, type(None))):
        return a == b
    return bool(np.array_equal(np.asarray(a), np.asarray(b), equal_nan=True))


def _subset(ds: xr.Dataset) -> xr.Dataset:
    return ds[[v for v in (*MOMENTS, *MEASURED_FIELDS, *VIRIAL) if v in ds]]


def _has_group(path, group: str) -> bool:
    import h5py
    with h5py.File(path, "r") as f:
        return group in f


def _netcdf_attrs(attrs: dict) -> dict:
    """Attributes netCDF can store: booleans as 0/1; None, containers and reserved names dropped."""
    out = {}
    for k, v in attrs.items():
        if k.startswith("_"):  # reserved netCDF/HDF5 bookkeeping (_NCProperties, ...)
            continue
        if isinstance(v, (bool, np.bool_)):
            out[k] = int(v)
        elif isinstance(v, (str, int, float, np.generic, np.ndarray)):
            out[k] = v
        elif isinstance(v, (list, tuple)) and all(isinstance(i, (int, float)) for i in v):
            out[k] = np.asarray(v)
    return out

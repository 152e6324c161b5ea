"""Every diagnostic of one reduced case, in one place: the input of the claims evaluator and of figures.

For a reduced Dataset (analysis.ensemble: MD or continuum, fields on time, x in the piston frame)
this computes the shock front (temperature criterion, and the density one as a sensitivity), its
velocity, pullback, stall and developed speed (analysis.structure), particle paths from regular ξ
with T/T1 and p along them (analysis.characteristics), τ_R(ξ) (analysis.relaxation),
re-pressurisation along the earliest paths (with its jackknife error where the case has the
leave-one-out pressure), the start of the equilibrium zone at the piston, and the
instability onset per band (analysis.instability) where the case has the 2D measure.

It also computes what SPEC section 8's stated tests read: the re-pressurisation event along the
early paths (structure.repressurisation_event), the retreat of a deterministic front in grid cells,
the start of the developed stage and the slopes of the two halves of the late window, relaxation fits
whose floor is the piston zone's equilibrium temperature, the time the C- launched from the front
when it stops reaches the piston (both sound speeds), the onsets' jackknife errors and their values
at half and twice the onset level, all over t ≤ ``stability_until`` for the instability.
"""
from __future__ import annotations

import numpy as np
import xarray as xr

from . import characteristics, instability, products, relaxation, shock, structure
from .records import CaseDiagnostics, CMinusFromStop, DevelopedStage, Instability
from .statistics import jackknife_error

N_PATHS = 16
N_EARLY_PATHS = 3
STABILITY_UNTIL = 6.0  # instability judged over t <= 6 in every case (SPEC section 8), whatever the run length
NEAR_PISTON = 3.0  # bands within 3 λ1 of the piston: where the instability claims look for the onset
LEVEL_FACTORS = {"half": 0.5, "double": 2.0}  # the onset level halved and doubled: robustness of the instability claims


def case_parameters(ds: xr.Dataset) -> dict:
    a = ds.attrs
    up, ustar = float(a.get("up", np.nan)), float(a.get("ustar", np.nan))
    return dict(model=str(a.get("model", "")), up=up, eps=float(a.get("eps", np.nan)), ustar=ustar,
                up_over_ustar=up / ustar if ustar else np.nan)


def default_xi(x_s: xr.DataArray, up: float, fit_time: float = 1.0, n: int = N_PATHS) -> np.ndarray:
    """ξ values whose paths cross the front at least ``fit_time`` before the end of the data.

    In the piston frame the upstream gas moves at -u_p, so the path from ξ meets the front when
    ξ - u_p t = x_s(t); ξ_max = max over t ≤ t_end - fit_time of x_s(t) + u_p t.
    """
    s = x_s.dropna("time")
    if s.sizes["time"]:  # (no front: no path crosses one)
        s = s.where(s.time <= float(s.time[-1]) - fit_time, drop=True)
    if s.sizes["time"] == 0:
        return np.array([])
    xi_max = float((s + up * s.time).max())
    return np.linspace(xi_max / n, xi_max, n)


def case_diagnostics(ds: xr.Dataset, xi=None, sound_speed: str = "eos", n_paths: int = N_PATHS,
                     front_criterion: str = "temperature", stability_until: float = STABILITY_UNTIL) -> CaseDiagnostics:
    """All diagnostics of one case: its numbers, records (analysis.records) and curves.

    Particle paths (for τ_R) start at ``xi``, or by default at ``n_paths`` values from default_xi.
    ``front_criterion`` (analysis.shock) is the front everything else is read off: the temperature
    one by default, the density one for the sensitivity check of the claims (SPEC section 5; its
    developed-speed error is then the fit's, the members' jackknife fronts being temperature fronts).
    """
    out = case_parameters(ds)
    out["front_criterion"] = front_criterion
    # No shock before the piston moves: at t <= 0 a "peak" is only the noise of a sparsely filled strip.
    moving = ds.time > 0
    x_s = shock.shock_front(ds, criterion=front_criterion).where(moving)
    out["shock_front"] = x_s
    out["shock_front_density"] = shock.shock_front(ds, criterion="density").where(moving)
    out["front_velocity"] = shock.front_velocity(x_s)
    out["x_s_max"] = float(x_s.max()) if x_s.notnull().any() else np.nan
    out["t_x_s_max"] = float(x_s.idxmax("time")) if x_s.notnull().any() else np.nan
    out["pullback"] = structure.pullback(x_s)
    out["stall"] = structure.stall(x_s)
    replicates = (ds["shock_front_jackknife"].where(moving)
                  if "shock_front_jackknife" in ds and front_criterion == "temperature" else None)
    out["developed_speed"] = structure.developed_front_speed(x_s, replicates=replicates)
    out["equilibrium"] = structure.equilibrium_zone_start(ds)

    out["developed_stage"] = DevelopedStage(t_start=structure.developed_stage_start(x_s, out["developed_speed"].speed),
                                            tolerance=structure.DEVELOPED_TOLERANCE, window=structure.SPEED_WINDOW)
    dev = out["developed_speed"]
    out["late_speed"] = (structure.late_speed_halves(x_s, dev.t_from, dev.t_to, replicates)
                         if np.isfinite(dev.t_from) else None)
    out["front_half_speed_time"] = _half_speed_time(out["front_velocity"])
    if out["model"] != "md":  # deterministic fronts: a retreat counted in grid cells (SPEC section 8)
        cell = float(ds.attrs.get("dx", np.nan))
        out["pullback_cells"] = {f"cells{c:g}": structure.pullback_deterministic(x_s, cell, cells=c)
                                 for c in (1, structure.PULLBACK_CELLS, 4)}

    field = characteristics.FlowField(ds, sound_speed=sound_speed)
    out["c_minus_from_stop"] = _c_minus_from_stop(ds, out, x_s, field, sound_speed)
    xi = default_xi(x_s, out["up"], n=n_paths) if xi is None else np.asarray(xi, float)
    if xi.size:
        paths = characteristics.particle_paths(field, xi)
        out["particle_paths"] = paths
        t_cross = characteristics.front_crossing(paths, x_s)
        T_along = field.sample("T", paths)
        # (MD paths carry the members' noise; a continuum profile only the fit's misfit)
        noisy = out["model"] == "md"
        out["relaxation"] = relaxation.relaxation_times(T_along, t_cross, noisy=noisy).assign(t_cross=t_cross)
        floor = out["equilibrium"]["T_eq"]
        if np.isfinite(floor):  # the asymptote bounded by the piston zone's equilibrium temperature
            out["relaxation_floored"] = relaxation.relaxation_times(T_along, t_cross, noisy=noisy,
                                                                    floor=floor).assign(t_cross=t_cross)
        if "p" in ds:
            early = paths.isel(xi=slice(0, N_EARLY_PATHS))
            replicates = field.sample("p_jackknife", early) if "p_jackknife" in ds else None
            early_cross = t_cross.isel(xi=slice(0, N_EARLY_PATHS))
            p_early = field.sample("p", early)
            rep = structure.repressurisation(p_early, t_cross=early_cross, replicates=replicates)
            if out["model"] != "md":  # (deterministic: its rebound has no error; an MD case without replicates keeps NaN)
                rep["rebound_fraction_se"] = xr.zeros_like(rep["rebound_fraction"]).where(rep["rebound_fraction"].notnull())
            out["repressurisation"] = rep
            event = structure.repressurisation_event(p_early, early_cross, replicates)
            if out["model"] != "md":
                event["excess_se"] = xr.zeros_like(event["excess"]).where(event["excess"].notnull())
            out["repressurisation_event"] = event
    for name in ("instability_ratio", "instability_growth"):
        if name in ds:
            out["instability"] = _instability(ds, name, stability_until)
    return CaseDiagnostics(**out)


def _half_speed_time(v: xr.DataArray) -> float:
    """First time after its maximum that the front speed is at most half that maximum (NaN if never)."""
    v = v.dropna("time")
    if v.sizes["time"] < 3:
        return np.nan
    after = v.isel(time=slice(int(v.argmax("time")), None))
    slow = after.where(after <= 0.5 * float(v.max()), drop=True)
    return float(slow.time[0]) if slow.sizes["time"] else np.nan


def _c_minus_from_stop(ds: xr.Dataset, out: dict, x_s: xr.DataArray, field: characteristics.FlowField,
                       sound_speed: str) -> CMinusFromStop:
    """t_stop (the front stops: the pullback's start, else the stall's), and t_C-, the time the C-
    launched from the front at t_stop reaches the piston, with either sound speed (SPEC section 8;
    ``field`` is the case's own, of ``sound_speed``)."""
    pb, st = out["pullback"], out["stall"]
    t_stop = pb["t_start"] if products.flag(pb["occurred"]) else (st["t_start"] if products.flag(st["stalled"]) else np.nan)
    res = dict(t_stop=t_stop, stopped_by="pullback" if products.flag(pb["occurred"]) else
               ("stall" if products.flag(st["stalled"]) else "none"))
    for kind in ("eos", "paper"):
        t_c = np.nan
        if np.isfinite(t_stop):
            flow = field if kind == sound_speed else characteristics.FlowField(ds, sound_speed=kind)
            curve = characteristics.c_minus(flow, x_s, [t_stop])
            if str(curve["stop_reason"].values[0]) == "piston":
                t_c = float(curve["t_stop"].values[0])
        res[f"t_c_minus_{kind}"] = t_c
    res["t_c_minus"] = res[f"t_c_minus_{sound_speed}"]
    return CMinusFromStop(**res)


def _instability(ds: xr.Dataset, name: str, until: float) -> Instability:
    """Onsets per band over t ≤ ``until`` (after the planar window's start: the first compression is no
    instability), their jackknife errors (MD: the onsets of the leave-one-out ensembles) and the onsets
    at the level halved and doubled."""
    def judged(da):  # the times stability is judged over
        return da.where(da.time <= until + 1e-9, drop=True)

    series = judged(ds[name])
    level = float(series.attrs.get("threshold", instability.THRESHOLD))
    after = float(np.asarray(series.attrs.get("planar_window", [0.0]))[0])
    bands = [int(b) for b in series.band.values]

    def onsets(s, lvl):
        return {b: instability.onset_time(s.sel(band=b), threshold=lvl, after=after) for b in bands}

    res = dict(measure=name, threshold=level, persist=instability.PERSIST, until=until, onset=onsets(series, level),
               bands=[[float(lo), float(hi)] for lo, hi in zip(series.band_lo.values, series.band_hi.values)],
               series=series)
    floor = 0.0
    if "dof_long" in series.attrs:  # MD: the no-structure quantile bounds any level from below
        floor = instability.null_quantile(int(series.attrs["dof_long"]), int(series.attrs["dof_short"]),
                                          int(series.attrs.get("members", 1)))
    res["onset_at_level"] = {k: onsets(series, max(f * level, floor)) for k, f in LEVEL_FACTORS.items()}
    if f"{name}_se" in ds:
        res["series_se"] = judged(ds[f"{name}_se"])
    if "power_long" in ds and ds.sizes.get("member", 0) >= 3:
        res["onset_se"] = {}
        pl, ps = judged(ds["power_long"]), judged(ds["power_short"])
        loo = (pl.sum("member") - pl) / (ps.sum("member") - ps)
        for b in bands:
            t = xr.DataArray([instability.onset_time(loo.isel(member=m).sel(band=b), threshold=level, after=after)
                              for m in range(loo.sizes["member"])], dims="member")
            # an onset missing in some leave-one-out ensemble: its error is unknown, not small
            res["onset_se"][b] = float(jackknife_error(t)) if bool(np.isfinite(t).all()) else np.nan
    else:  # a deterministic run: no sampling error
        res["onset_se"] = {b: (0.0 if np.isfinite(res["onset"][b]) else np.nan) for b in bands}
    return Instability(**res)


def onset_near_piston(d, level="main"):
    """The earliest onset among the bands within NEAR_PISTON of the piston: (onset, its error, band); ``level``
    "main" or a key of LEVEL_FACTORS (whose onsets have no error here). The instability claims and figure 8 read it."""
    ins = d.get("instability")
    if ins is None:
        return np.nan, np.nan, None
    onsets = ins["onset"] if level == "main" else ins.get("onset_at_level", {}).get(level, {})
    near = [b for b, (lo, hi) in enumerate(ins["bands"]) if hi <= NEAR_PISTON + 1e-9 and b in onsets]
    found = [(onsets[b], b) for b in near if np.isfinite(onsets[b])]
    if not found:
        return np.nan, np.nan, None
    t, b = min(found)
    se = ins.get("onset_se", {}).get(b, np.nan)
    return t, (se if level == "main" else np.nan), b


def tau_summary(relax: xr.Dataset, part: str = "all") -> dict:
    """Median τ_R of the well-posed paths (all, the earliest third, or the latest half of ξ), and the
    median of their fit standard errors (``tau_R_se``: the scale on which two realisations differ)."""
    good = relax.where(~relax.ill_posed.astype(bool), drop=True)
    n = good.sizes.get("xi", 0)
    if n == 0:
        return dict(tau_R=np.nan, tau_R_se=np.nan, n=0)
    if part == "early":
        good = good.isel(xi=slice(0, max(n // 3, 1)))
    elif part == "late":
        good = good.isel(xi=slice(n // 2, None))
    return dict(tau_R=float(good.tau_R.median()), tau_R_se=float(good.tau_R_se.median()), n=int(good.sizes["xi"]),
                xi=[float(good.xi.min()), float(good.xi.max())])

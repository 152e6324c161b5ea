"""The instability map (SPEC section 11): per MD case, a transverse measure that compares across cases and
strip widths, and what the map reports of each case.

The measure is figure 8's (analysis.instability: the disks of the engine's 0.5 λ1 field2d bins summed over a
band of distance from the piston, cosine-transformed across y (DCT-II: reflective walls, wavelength 2L_y/k),
the mean power of long modes over that of the short modes, pooled over members), with the long modes chosen
by wavelength, a fixed band ``long_band`` (default 4-10 λ1), not by index: at L_y = 17.2 that band holds
k = 4..8 (5 modes), at 68.8 k = 14..34 (21 modes), so one band of physical scales is read in every strip.
The short modes are figure 8's (λ ≤ 1 λ1 or the 8 shortest). Without structure the ratio is an
F(M·n_long, M·n_short) variate (M members, 1 dof per cosine mode): its 99.9 % quantile, the no-structure
level, depends on the member count and, through n_long, on L_y; the onset level is the larger of it and the
profile's instability_threshold (instability.onset_threshold), so that noise alone cannot reach it.

Per case (case_map): the onset per band with its jackknife error (diagnostics' onset reading, over
t ≤ min(6, t_end)); the growth rate after onset, the slope of ln(R - 1) (the power above the noise floor, in
units of that floor) over [t_onset, t_onset + window] with its jackknife error; the dominant transverse
wavelength (the mode of largest pooled power, all modes k ≥ 1, in the onset band) at t_onset + common_delay;
and, from the case's diagnostics, t_stop, t_C-, t_eq, the pullback depth and the re-pressurisation time of
the earliest path.
"""
from __future__ import annotations

import numpy as np
import xarray as xr

from . import diagnostics, instability, products, structure
from .statistics import jackknife_error

LONG_BAND = (4.0, 10.0)  # λ1
GROWTH_WINDOW = 1.0  # the growth rate is fitted over [t_onset, t_onset + this]
COMMON_DELAY = 1.0  # the dominant wavelength is read at t_onset + this
SPECTRUM_HALF_WIDTH = 0.1  # ... averaged over the samples within this of that time
MIN_FIT_SAMPLES = 3


def band_spectra(count: xr.DataArray, bands=instability.DEFAULT_BANDS, walls: str = "reflective",
                 ly: float | None = None) -> xr.DataArray:
    """Power of every transverse mode (k ≥ 1) of the band-summed counts of one member (dims time?, x, y):
    dims (time?, band, mode), coordinate ``wavelength``."""
    return instability.transverse_spectrum(instability.band_sum(instability.full_bins(count, ly), bands), walls=walls)


def long_band_modes(wavelength, long_band=LONG_BAND) -> np.ndarray:
    """The modes whose wavelength lies in [lo, hi] λ1."""
    wavelength = np.asarray(wavelength)
    return (wavelength >= long_band[0] - 1e-9) & (wavelength <= long_band[1] + 1e-9)


def band_power(spectra: xr.DataArray, long_band=LONG_BAND) -> xr.Dataset:
    """Mean power of the long-band modes and of the short modes (instability.mode_sets) of spectra with a
    ``mode`` dim; attrs: the wavelengths used and their degrees of freedom (1 per cosine mode)."""
    wl = spectra["wavelength"].values
    long = long_band_modes(wl, long_band)
    if not long.any():
        raise ValueError(f"no transverse mode of wavelength in [{long_band[0]:g}, {long_band[1]:g}] λ1 "
                         f"(the strip's modes: {', '.join(f'{w:.3g}' for w in wl[:8])}, ...)")
    _, short = instability.mode_sets(wl)
    out = xr.Dataset({"power_long": spectra.isel(mode=long).mean("mode"),
                      "power_short": spectra.isel(mode=short).mean("mode")}).drop_vars("wavelength", errors="ignore")
    out.attrs = {"long_wavelengths": wl[long], "short_wavelengths": wl[short], "dof_long": int(long.sum()),
                 "dof_short": int(short.sum()), "long_band": np.array(long_band, float),
                 "instability_measure": "mean power of the transverse cosine modes of wavelength in long_band over "
                                        "that of the short modes, band counts pooled over members"}
    return out


def no_structure_level(dof_long: int, dof_short: int, members: int, p: float = instability.NULL_P) -> float:
    """The ratio that noise alone exceeds with probability p, for this member count and these modes."""
    return instability.null_quantile(dof_long, dof_short, members, p)


def measure(spectra: xr.DataArray, long_band=LONG_BAND, threshold: float = instability.THRESHOLD) -> xr.Dataset:
    """The pooled ratio of member spectra (dims member, time, band, mode) as a reduced Dataset reads it
    (``instability_ratio`` with its jackknife ``_se`` and attrs threshold, dof_long, dof_short, members;
    ``power_long``, ``power_short`` per member), for diagnostics' onset reading; plus the pooled
    spectrum ``power`` (time, band, mode)."""
    power = band_power(spectra, long_band)
    pooled = instability.pooled_ratio(power, threshold=threshold)
    out = xr.Dataset({"instability_ratio": pooled["ratio"], "instability_ratio_se": pooled["ratio_se"],
                      "power_long": power["power_long"], "power_short": power["power_short"],
                      "power": spectra.sum("member")})
    attrs = {**pooled.attrs, "persist": instability.PERSIST,
             "no_structure_level": no_structure_level(power.attrs["dof_long"], power.attrs["dof_short"],
                                                      spectra.sizes["member"])}
    out["instability_ratio"].attrs = attrs
    out["instability_ratio_se"].attrs = attrs
    out.attrs = attrs
    return out


def growth_rate(ratio: xr.DataArray, t_onset: float, window: float = GROWTH_WINDOW,
                replicates: xr.DataArray | None = None) -> dict:
    """Slope of ln(R - 1) on ``time`` over [t_onset, t_onset + window] (least squares), and its jackknife
    error over the leave-one-out series ``replicates`` (dim member); NaN without onset or with fewer than
    MIN_FIT_SAMPLES samples above the floor."""
    nan = dict(rate=np.nan, rate_se=np.nan, t_from=t_onset, t_to=np.nan, samples=0)
    if not np.isfinite(t_onset):
        return nan

    def slope(r):
        r = r.where((r.time >= t_onset - 1e-9) & (r.time <= t_onset + window + 1e-9), drop=True)
        r = r.where(r > 1.0, drop=True)
        if r.sizes["time"] < MIN_FIT_SAMPLES:
            return np.nan, r
        return float(np.polyfit(r.time.values, np.log(r.values - 1.0), 1)[0]), r

    rate, used = slope(ratio)
    if not np.isfinite(rate):
        return nan
    se = np.nan
    if replicates is not None and replicates.sizes.get("member", 0) >= 3:
        loo = xr.DataArray([slope(replicates.isel(member=m))[0] for m in range(replicates.sizes["member"])],
                           dims="member")
        se = float(jackknife_error(loo)) if bool(np.isfinite(loo).all()) else np.nan
    return dict(rate=rate, rate_se=se, t_from=float(used.time[0]), t_to=float(used.time[-1]),
                samples=int(used.sizes["time"]))


def dominant_wavelength(power: xr.DataArray, t: float, half_width: float = SPECTRUM_HALF_WIDTH) -> dict:
    """The wavelength of the mode of largest power (dims time, mode; ``wavelength`` coord), the power
    averaged over the samples within ``half_width`` of ``t``; NaN if none."""
    if not np.isfinite(t):
        return dict(wavelength=np.nan, t=t, spectrum=None)
    near = power.where(abs(power.time - t) <= half_width + 1e-9, drop=True)
    if near.sizes["time"] == 0:
        return dict(wavelength=np.nan, t=t, spectrum=None)
    mean = near.mean("time")
    k = int(mean.argmax("mode"))
    return dict(wavelength=float(mean["wavelength"].values[k]), t=t, spectrum=mean)


def _leave_one_out(m: xr.Dataset) -> xr.DataArray | None:
    if m.sizes.get("member", 0) < 3:
        return None
    pl, ps = m["power_long"], m["power_short"]
    return (pl.sum("member") - pl) / (ps.sum("member") - ps)


def case_map(spectra: xr.DataArray, diag: dict, t_end: float, stability_until: float = diagnostics.STABILITY_UNTIL,
             long_band=LONG_BAND, threshold: float = instability.THRESHOLD, common_delay: float = COMMON_DELAY,
             growth_window: float = GROWTH_WINDOW) -> dict:
    """What the map reports of one case, from its members' spectra (member, time, band, mode) and its
    diagnostics (analysis.diagnostics, as products.load_diagnostics gives them)."""
    m = measure(spectra, long_band, threshold)
    until = min(stability_until, t_end)
    ins = diagnostics._instability(m, "instability_ratio", until)
    onset, onset_se, band = diagnostics.onset_near_piston({"instability": ins})
    ratio = m["instability_ratio"]
    loo = _leave_one_out(m)
    out = dict(onset=onset, onset_se=onset_se, onset_band=band if band is not None else -1, until=until,
               threshold=ins["threshold"], no_structure_level=m.attrs["no_structure_level"],
               members=int(spectra.sizes["member"]), dof_long=m.attrs["dof_long"], dof_short=m.attrs["dof_short"],
               common_delay=common_delay, growth_window=growth_window, long_band=[float(v) for v in long_band])
    b = band if band is not None else 0
    g = growth_rate(ratio.sel(band=b), onset, growth_window, None if loo is None else loo.sel(band=b))
    out.update(growth_rate=g["rate"], growth_rate_se=g["rate_se"], growth_samples=g["samples"])
    dom = dominant_wavelength(m["power"].sel(band=b), onset + common_delay)
    late = dominant_wavelength(m["power"].sel(band=b), until)  # every case, onset or not
    out.update(dominant_wavelength=dom["wavelength"], dominant_time=dom["t"], dominant_wavelength_late=late["wavelength"])
    out["spectrum_at_dominant"] = (dict(wavelength=dom["spectrum"]["wavelength"].values.tolist(),
                                        power=dom["spectrum"].values.tolist()) if dom["spectrum"] is not None else None)
    out.update(events(diag))
    out["instability"] = ins
    out["series"] = m
    return out


def events(diag: dict) -> dict:
    """t_stop, t_C- (both sound speeds), t_eq, the pullback (occurred, depth), the stall, the
    re-pressurisation time of the earliest path (NaN without an event there), and the front's reach."""
    cm = diag.get("c_minus_from_stop", {})
    pb = diag.get("pullback", {})
    occurred = products.flag(pb.get("occurred"))
    out = dict(t_stop=cm.get("t_stop", np.nan), stopped_by=cm.get("stopped_by", "none"),
               t_c_minus=cm.get("t_c_minus", np.nan), t_c_minus_paper=cm.get("t_c_minus_paper", np.nan),
               t_eq=diag.get("equilibrium", {}).get("t_start", np.nan),
               pullback=occurred, pullback_depth=float(pb.get("drop", np.nan)) if occurred else 0.0,
               stalled=products.flag(diag.get("stall", {}).get("stalled")), x_s_max=diag.get("x_s_max", np.nan))
    t_rep = np.nan
    ev = diag.get("repressurisation_event")
    if ev is not None and ev.sizes.get("xi", 0):
        first = structure.event_verdicts(ev.isel(xi=slice(0, 1)))[0]
        if first:
            t_rep = float(ev["t_min"].values[0])
    out["t_repressurisation"] = t_rep
    return out


# ---- the map: every case in one Dataset ----------------------------------------------------------------

SCALARS = ("onset", "onset_se", "onset_band", "growth_rate", "growth_rate_se", "dominant_wavelength",
           "dominant_time", "dominant_wavelength_late", "t_stop", "t_c_minus", "t_c_minus_paper", "t_eq",
           "pullback_depth", "t_repressurisation", "threshold", "no_structure_level", "until", "t_end",
           "far_wall_margin", "x_s_max", "onset_figure8", "onset_figure8_se")
FLAGS = ("pullback", "stalled")


def case_record(diag: dict, mapped: dict) -> dict:
    """One case as the claims read it: its diagnostics with the map's measure as ``instability_map``, and
    the map's numbers (the figure-8 onset beside them, from the diagnostics)."""
    t8, se8, _ = diagnostics.onset_near_piston(diag)
    return {**diag, **{k: v for k, v in mapped.items() if k != "instability"}, "instability_map": mapped["instability"],
            "onset_figure8": t8, "onset_figure8_se": se8}


def _flag_number(v) -> float:
    v = products.flag(v)
    return np.nan if v is None else float(v)


def map_dataset(records: list[dict]) -> xr.Dataset:
    """The grid's cases on (ratio, eps) (u_p/u*, ε) and the wide strips on ``wide``: every number of
    case_map, the onset per band, and the measure's series over the judged window."""
    grid = [r for r in records if r.get("map_set", "md_map") == "md_map"]
    wide = [r for r in records if r.get("map_set") == "md_wide"]
    ratios = sorted({float(r["up_over_ustar"]) for r in grid})
    eps = sorted({float(r["eps"]) for r in grid}, reverse=True)
    bands = grid[0]["instability_map"]["bands"] if grid else []
    times = sorted({float(t) for r in grid for t in r["instability_map"]["series"].time.values})
    shape = (len(ratios), len(eps))
    data = {k: np.full(shape, np.nan) for k in (*SCALARS, *FLAGS)}
    band_onset = np.full((*shape, len(bands)), np.nan)
    band_onset_se = np.full_like(band_onset, np.nan)
    series = np.full((*shape, len(bands), len(times)), np.nan)
    series_se = np.full_like(series, np.nan)
    for r in grid:
        i, j = ratios.index(float(r["up_over_ustar"])), eps.index(float(r["eps"]))
        for k in SCALARS:
            data[k][i, j] = float(r.get(k, np.nan))
        for k in FLAGS:
            data[k][i, j] = _flag_number(r.get(k))
        ins = r["instability_map"]
        for b in range(len(bands)):
            band_onset[i, j, b] = ins["onset"].get(b, np.nan)
            band_onset_se[i, j, b] = ins["onset_se"].get(b, np.nan)
        s = ins["series"]
        idx = [times.index(float(t)) for t in s.time.values]
        series[i, j][:, idx] = s.transpose("band", "time").values
        if ins.get("series_se") is not None:
            series_se[i, j][:, idx] = ins["series_se"].transpose("band", "time").values
    dims = ("ratio", "eps")
    ds = xr.Dataset({k: (dims, v) for k, v in data.items()},
                    coords={"ratio": ratios, "eps": eps, "band": np.arange(len(bands)), "time": times,
                            "band_lo": ("band", [b[0] for b in bands]), "band_hi": ("band", [b[1] for b in bands])})
    ds["up"] = ("ratio", [float(next(r["up"] for r in grid if float(r["up_over_ustar"]) == q)) for q in ratios])
    ds["onset_by_band"] = (("ratio", "eps", "band"), band_onset)
    ds["onset_by_band_se"] = (("ratio", "eps", "band"), band_onset_se)
    ds["measure"] = (("ratio", "eps", "band", "time"), series)
    ds["measure_se"] = (("ratio", "eps", "band", "time"), series_se)
    for k in (*SCALARS, *FLAGS):
        ds[f"wide_{k}"] = ("wide", [float(r.get(k, np.nan)) if k in SCALARS else _flag_number(r.get(k)) for r in wide])
    ds = ds.assign_coords(wide=np.arange(len(wide)), wide_ratio=("wide", [float(r["up_over_ustar"]) for r in wide]),
                          wide_eps=("wide", [float(r["eps"]) for r in wide]))
    first = grid[0] if grid else {}
    ds.attrs = {"ly": float(first.get("ly", np.nan)), "n": int(first.get("n", 0)), "members": int(first.get("members", 0)),
                "long_band": np.array(first.get("long_band", LONG_BAND), float),
                "dof_long": int(first.get("dof_long", 0)), "dof_short": int(first.get("dof_short", 0)),
                "wide_ly": float(wide[0]["ly"]) if wide else np.nan, "wide_n": int(wide[0]["n"]) if wide else 0,
                "wide_dof_long": int(wide[0]["dof_long"]) if wide else 0,
                "common_delay": float(first.get("common_delay", COMMON_DELAY)),
                "growth_window": float(first.get("growth_window", GROWTH_WINDOW)),
                "description": "the instability map (SPEC section 11): per case onset (earliest band within 3 λ1 of the "
                               "piston; NaN: none over t <= until), growth rate of ln(R - 1) after it, the dominant "
                               "transverse wavelength at onset + common delay, and the gas-dynamic events"}
    return ds


def _fmt(v, se=None, digits=2):
    if v is None or not np.isfinite(v):
        return "—"
    text = f"{v:.{digits}f}"
    return text + (f" ± {se:.{digits}f}" if se is not None and np.isfinite(se) else "")


def map_markdown(ds: xr.Dataset) -> str:
    """map.md: the grid's table (one row per case) and the wide strips beside their narrow twins."""
    lo, hi = (float(v) for v in ds.attrs["long_band"])
    lines = ["# Instability map", "",
             f"MD ensembles of N = {ds.attrs['n']:,} on L_y = {ds.attrs['ly']:g} λ1, {ds.attrs['members']} members per "
             f"case. Measure: pooled power of the transverse cosine modes of wavelength {lo:g}-{hi:g} λ1 "
             f"({ds.attrs['dof_long']} modes) over that of the {ds.attrs['dof_short']} shortest, per band of distance "
             "from the piston; onset: the earliest band within 3 λ1 at or above the onset level (the larger of the "
             "profile's level and the 99.9 % no-structure quantile for the member count and strip) for 3 samples, "
             "over t ≤ min(6, t_end); errors: jackknife over members. Growth: slope of ln(R - 1) over "
             f"{ds.attrs['growth_window']:g} time unit after onset. λ_dom: the mode of largest power in the onset band "
             f"at onset + {ds.attrs['common_delay']:g} (λ_late: in band [0, 1.5) at the end of the judged window). Times in λ1/u_rms1; '—': none or undefined.", "",
             "| u_p/u* | ε | t_end | level | onset (band) | growth | λ_dom | λ_late | t_stop | t_C- | t_eq | "
             "pullback depth | t_rep | fig. 8 onset |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for q in ds.ratio.values:
        for e in ds.eps.values:
            c = ds.sel(ratio=q, eps=e)
            band = int(c.onset_band) if np.isfinite(c.onset_band) and c.onset_band >= 0 else None
            onset = _fmt(float(c.onset), float(c.onset_se)) + (f" ({band})" if band is not None and np.isfinite(c.onset) else "")
            lines.append(f"| {q:g} | {e:g} | {float(c.t_end):g} | {float(c.threshold):.2f} | {onset} | "
                         f"{_fmt(float(c.growth_rate), float(c.growth_rate_se))} | {_fmt(float(c.dominant_wavelength), digits=1)} | "
                         f"{_fmt(float(c.dominant_wavelength_late), digits=1)} | {_fmt(float(c.t_stop))} | "
                         f"{_fmt(float(c.t_c_minus))} | {_fmt(float(c.t_eq))} | {_fmt(float(c.pullback_depth))} | "
                         f"{_fmt(float(c.t_repressurisation))} | {_fmt(float(c.onset_figure8), float(c.onset_figure8_se))} |")
    if ds.sizes.get("wide", 0):
        lines += ["", f"Wide strips: L_y = {ds.attrs['wide_ly']:g} λ1, N = {ds.attrs['wide_n']:,} "
                      f"({ds.attrs['wide_dof_long']} modes in the band), beside the same case at L_y = {ds.attrs['ly']:g}.", "",
                  "| u_p/u* | ε | L_y | level | onset (band) | growth | λ_dom | λ_late |", "| --- | --- | --- | --- | --- | --- | --- | --- |"]
        for w in ds.wide.values:
            c = ds.isel(wide=w)
            q, e = float(c.wide_ratio), float(c.wide_eps)
            n = ds.sel(ratio=q, eps=e)
            for ly, get in ((ds.attrs["ly"], lambda k: float(n[k])), (ds.attrs["wide_ly"], lambda k: float(c[f"wide_{k}"]))):
                lines.append(f"| {q:g} | {e:g} | {ly:g} | {get('threshold'):.2f} | {_fmt(get('onset'), get('onset_se'))} | "
                             f"{_fmt(get('growth_rate'), get('growth_rate_se'))} | {_fmt(get('dominant_wavelength'), digits=1)} | "
                             f"{_fmt(get('dominant_wavelength_late'), digits=1)} |")
    lines += ["", "## What the map shows (read off the table)", ""] + [f"- {x}" for x in map_summary(ds)]
    margin = ds["far_wall_margin"]
    lines += ["", f"Run length: the front's furthest reach plus the piston's travel stays at least "
                  f"{float(margin.min()):.1f} λ1 from the far wall in every case (SPEC section 8 asks for 5)."]
    return "\n".join(lines) + "\n"


EVENTS = ("t_c_minus", "t_stop", "t_eq")  # the gas-dynamic events the onset is compared with (SPEC section 8)


def event_rms(ds: xr.Dataset) -> tuple[dict, int]:
    """RMS of onset − event for each of EVENTS over the same cases: those with an onset and every event
    (a front that never stops has t_eq but no t_stop or t_C-), and how many they are."""
    both = np.isfinite(ds.onset)
    for k in EVENTS:
        both = both & np.isfinite(ds[k])
    rms = {k: float(np.sqrt(((ds.onset - ds[k]) ** 2).where(both).mean())) for k in EVENTS}
    return rms, int(both.sum())


def map_summary(ds: xr.Dataset) -> list[str]:
    """Sentences computed from the map: the stability boundary per ε, the onset's trend, how well t_C-,
    t_stop and t_eq predict it, and the dominant wavelengths of the wide strips against their narrow twins."""
    out = []
    for e in ds.eps.values:
        c = ds.sel(eps=e)
        unstable = [float(q) for q in ds.ratio.values if np.isfinite(c.onset.sel(ratio=q))]
        stable = [float(q) for q in ds.ratio.values if not np.isfinite(c.onset.sel(ratio=q))]
        onsets = ", ".join(f"{float(q):g}: {float(c.onset.sel(ratio=q)):.2f}" for q in unstable)
        out.append(f"ε = {e:g}: no onset at u_p/u* = {', '.join(f'{q:g}' for q in stable) or 'none'}; onsets "
                   f"(u_p/u*: t) {onsets or 'none'}.")
    rms, n = event_rms(ds)
    out.append(f"onset against the gas-dynamic events, RMS over the {n} cases with an onset and every event: "
               + ", ".join(f"{k} {v:.2f}" for k, v in rms.items()) + ".")
    for w in ds.wide.values:
        c = ds.isel(wide=w)
        q, e = float(c.wide_ratio), float(c.wide_eps)
        n = ds.sel(ratio=q, eps=e)
        out.append(f"u_p/u* = {q:g}, ε = {e:g}: dominant wavelength {float(n.dominant_wavelength):.3g} "
                   f"(late {float(n.dominant_wavelength_late):.3g}) λ1 at L_y = {ds.attrs['ly']:g}, "
                   f"{float(c.wide_dominant_wavelength):.3g} (late {float(c.wide_dominant_wavelength_late):.3g}) λ1 at "
                   f"L_y = {ds.attrs['wide_ly']:g}; onset {float(n.onset):.2f} and {float(c.wide_onset):.2f}.")
    return out

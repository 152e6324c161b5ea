"""Structure of the evolving shock (paper section "Results"; SPEC section 6): pullback, stall,
re-pressurisation at the piston, start of the equilibrium zone, developed front speed.

Criteria (all lengths λ1, times λ1/u_rms1, stated so the claims can quote them):

* pullback: the largest drawdown of x_s(t) (running maximum minus x_s) after a 5-sample running
  median (removes single-sample jitter) is at least ``min_drop`` (default: 3 times the RMS jitter of
  x_s about that median, and at least 0.1 λ1); it runs from the time of the running maximum (the
  front stops) to the time of the minimum.
* stall: after its maximum the front velocity (shock.front_velocity) stays at or below
  ``fraction`` (default 0.1) of that maximum for at least ``min_duration`` (default 0.2); a pullback is
  a stall too.
* re-pressurisation along a particle path: after its first decay (p falls ``decay_fraction``, default
  0.1, below its running maximum p_peak), the largest rise of p above its running minimum (a 3-sample
  running mean first) is at least ``rise_fraction`` (default 0.1) of p_peak.
* equilibrium zone at the piston: in the band ``band`` (default [0, 1) λ1) the temperature, after its
  peak, first comes within ``fraction`` (default 0.1) of the total decay of its late value
  T_eq (mean over the last 20 % of the times).
* developed front speed: least-squares slope of x_s over the late times (default the last third,
  or t ≥ t_from) with its standard error (scipy.stats.linregress).
"""
from __future__ import annotations

import dataclasses

import numpy as np
import xarray as xr
from scipy import stats

from .records import DevelopedSpeed, Equilibrium, LateSpeed, Pullback, Stall
from .shock import front_velocity
from .statistics import jackknife_error

MIN_DROP_FLOOR = 0.1
JITTER_FACTOR = 3.0
STALL_SPEED = 0.1  # u_rms1, piston frame: a front this slow has stopped (developed fronts: 0.5-0.85)
STALL_DURATION = 0.2
RISE_FRACTION = 0.1
DECAY_FRACTION = 0.1
EQUILIBRIUM_FRACTION = 0.1


def _median5(x_s: xr.DataArray) -> xr.DataArray:
    return x_s.rolling(time=5, center=True, min_periods=1).median()


def front_jitter(x_s: xr.DataArray) -> float:
    """RMS of x_s about its 5-sample running median: the sample-to-sample noise of the front position."""
    s = x_s.dropna("time")
    return float(np.sqrt(((s - _median5(s)) ** 2).mean())) if s.sizes["time"] else np.nan


def pullback(x_s: xr.DataArray, min_drop: float | None = None) -> Pullback:
    """Did the front move back toward the piston: occurred, t_start, t_end, drop, x_peak, x_min.

    ``min_drop`` defaults to max(MIN_DROP_FLOOR, JITTER_FACTOR × front_jitter): a fixed fraction of a
    λ1 for the noiseless continuum, several times the front noise for MD ensembles."""
    valid = x_s.dropna("time")
    if valid.sizes["time"] < 3:
        return Pullback()
    if min_drop is None:
        min_drop = max(MIN_DROP_FLOOR, JITTER_FACTOR * front_jitter(x_s))
    s = _median5(valid)
    v = s.values
    runmax = np.maximum.accumulate(v)
    drawdown = runmax - v
    i_end = int(np.argmax(drawdown))
    i_start = int(np.argmax(v[: i_end + 1])) if i_end > 0 else 0
    drop = float(drawdown[i_end])
    t = s.time.values
    return Pullback(occurred=bool(drop >= min_drop), t_start=float(t[i_start]), t_end=float(t[i_end]),
                    drop=drop, x_peak=float(v[i_start]), x_min=float(v[i_end]), min_drop=min_drop)


def stall(x_s: xr.DataArray, speed: float = STALL_SPEED, min_duration: float = STALL_DURATION,
          window: float = 0.5) -> Stall:
    """Did the front stop (velocity in the piston frame ≤ ``speed`` for ≥ min_duration after its
    maximum): stalled, t_start, t_end, v_min.

    The level is absolute: a fraction of the maximum (the first instants' 7-9 u_rms1) would sit
    above the developed speeds and call a steadily running front stalled."""
    v = front_velocity(x_s, window=window).dropna("time")
    if v.sizes["time"] < 3:
        return Stall()
    i_max = int(v.argmax("time"))
    after = v.isel(time=slice(i_max, None))
    slow = (after <= speed).values
    t = after.time.values
    best = (0.0, np.nan, np.nan)
    i = 0
    while i < slow.size:  # longest run of slow samples
        if slow[i]:
            j = i
            while j + 1 < slow.size and slow[j + 1]:
                j += 1
            if t[j] - t[i] > best[0] or np.isnan(best[1]):
                best = (t[j] - t[i], t[i], t[j])
            i = j + 1
        else:
            i += 1
    return Stall(stalled=bool(best[0] >= min_duration), t_start=float(best[1]), t_end=float(best[2]),
                 v_min=float(after.min()), v_max=float(v.max()), speed=speed, min_duration=min_duration)


def developed_front_speed(x_s: xr.DataArray, t_from: float | None = None, last_fraction: float = 1 / 3,
                          replicates: xr.DataArray | None = None) -> DevelopedSpeed:
    """Slope of x_s at late times with its standard error: speed, speed_se, t_from, t_to.

    With ``replicates`` (jackknife replicates of x_s on (member, time): the fronts of the
    leave-one-out ensembles) the standard error is the jackknife one over members,
    √((M-1)/M Σ_k (s_k - s̄)²) of the replicates' slopes over the same window; without, the least-
    squares error of the fit, which sees only the scatter of x_s about its own line (correlated in
    time, so smaller than the member-to-member uncertainty). ``speed_se_kind`` says which.
    """
    s = x_s.dropna("time")
    if s.sizes["time"] < 3:
        return DevelopedSpeed()
    t_to = float(s.time[-1])
    if t_from is None:
        t_from = t_to - last_fraction * (t_to - float(s.time[0]))
    late = s.where(s.time >= t_from, drop=True)
    if late.sizes["time"] < 3:
        return DevelopedSpeed(t_from=t_from, t_to=t_to)
    fit = stats.linregress(late.time.values, late.values)
    out = DevelopedSpeed(speed=float(fit.slope), speed_se=float(fit.stderr), t_from=float(t_from), t_to=t_to,
               r_squared=float(fit.rvalue**2), speed_se_kind="fit", speed_se_fit=float(fit.stderr))
    if replicates is not None:
        window = replicates.sel(time=late.time)
        slopes = xr.DataArray([stats.linregress(window.time.values, r.values).slope
                               for r in window.transpose("member", "time") if np.isfinite(r.values).all()],
                              dims="member")
        m = slopes.sizes["member"]
        if m >= 3:
            out = dataclasses.replace(out, speed_se=float(jackknife_error(slopes)), speed_se_kind=f"jackknife over {m} members")
    return out


def _rebound(p: xr.DataArray, t_cross: float, rise_fraction: float, decay_fraction: float) -> tuple:
    """(p_peak, t_peak, p_trough, t_trough, rebound_fraction, repressurised) of one path's p(time)."""
    p = p.dropna("time").rolling(time=3, center=True, min_periods=1).mean()
    if np.isfinite(t_cross):
        p = p.where(p.time >= t_cross - 1e-9, drop=True)
    if p.sizes["time"]:
        p = p.isel(time=slice(int(np.argmax((p >= 0.5 * float(p.max())).values)), None))
    v, t = p.values, p.time.values
    runmax = np.maximum.accumulate(v) if v.size else v
    decayed = np.flatnonzero(v <= (1.0 - decay_fraction) * runmax)
    if v.size < 3:  # (no record to judge: undefined)
        return (float(np.max(v)) if v.size else np.nan, np.nan, np.nan, np.nan, np.nan, False)
    if decayed.size == 0:
        return (float(np.max(v)), np.nan, np.nan, np.nan, 0.0, False)
    i_decay = int(decayed[0])
    i_peak = int(np.argmax(v[: i_decay + 1]))
    tail = v[i_decay:]
    rise = tail - np.minimum.accumulate(tail)
    j = int(np.argmax(rise))
    k = int(np.argmin(tail[: j + 1]))
    p_peak = float(v[i_peak])
    return (p_peak, float(t[i_peak]), float(tail[k]), float(t[i_decay + k]),
            float(rise[j]) / p_peak, bool(rise[j] >= rise_fraction * p_peak))


def repressurisation(p_along: xr.DataArray, rise_fraction: float = RISE_FRACTION,
                     decay_fraction: float = DECAY_FRACTION, t_cross: xr.DataArray | None = None,
                     replicates: xr.DataArray | None = None) -> xr.Dataset:
    """Pressure rising again after its first decay, along each path (dims xi, time).

    The path's record starts at the shock: at ``t_cross`` (characteristics.front_crossing) when given,
    and in any case at the first sample with p ≥ ½ max p (so upstream jitter is no "decay").
    The first decay is the first time p falls ``decay_fraction`` below its running maximum; that
    maximum is the post-shock peak p_peak. After it, the largest rise of p above its running minimum
    is the rebound; the path is re-pressurised when rebound ≥ ``rise_fraction`` · p_peak. A path whose
    pressure never decays (or only rises) is not re-pressurised. A 3-sample running mean first.
    A path with fewer than 3 samples has an undefined (NaN) rebound.
    With ``replicates`` (p along the same paths of each leave-one-out ensemble, dims member, xi, time)
    also ``rebound_fraction_se``, the jackknife standard error of the rebound fraction (NaN without).
    It is conditional on the paths and the front crossings, which are taken from the whole ensemble;
    the rebound is a maximum, not a smooth statistic, so the error is an estimate of its scale.
    (Checked on the paper's u_p/u* = 1 case: a bootstrap over its 25 members, 200 resamples, gives
    errors 10-35 % smaller than the jackknife's, and shows the rebound biased upward by 0.005-0.01,
    the noise of the mean curve adding to its rises; the jackknife is the more cautious.)
    """
    def cross(xi):
        return float(t_cross.sel(xi=xi)) if t_cross is not None else np.nan

    rows = [_rebound(p_along.sel(xi=xi), cross(xi), rise_fraction, decay_fraction) for xi in p_along.xi.values]
    names = ("p_peak", "t_peak", "p_trough", "t_trough", "rebound_fraction", "repressurised")
    out = xr.Dataset({n: ("xi", np.array([r[i] for r in rows])) for i, n in enumerate(names)},
                     coords={"xi": p_along.xi.values})
    out["repressurised"] = out["repressurised"].astype(bool)
    out["rebound_fraction_se"] = xr.full_like(out["rebound_fraction"], np.nan)
    out.attrs = {"rise_fraction": rise_fraction, "decay_fraction": decay_fraction}
    if replicates is not None and replicates.sizes.get("member", 0) >= 3:
        fractions = xr.DataArray(
            [[_rebound(replicates.isel(member=m).sel(xi=xi), cross(xi), rise_fraction, decay_fraction)[4]
              for xi in p_along.xi.values] for m in range(replicates.sizes["member"])],
            dims=("member", "xi"), coords={"xi": p_along.xi.values})
        # (unknown where a replicate's rebound is: the jackknife would skip it and come out too small)
        out["rebound_fraction_se"] = jackknife_error(fractions).where(fractions.notnull().all("member") &
                                                                      out["rebound_fraction"].notnull())
        out.attrs["rebound_fraction_se_kind"] = f"jackknife over {replicates.sizes['member']} members"
    return out


def equilibrium_zone_start(ds: xr.Dataset, band=(0.0, 1.0), fraction: float = EQUILIBRIUM_FRACTION) -> Equilibrium:
    """Time the equilibrium zone starts at the piston: t_start, T_peak, T_eq (T/T1 in the band)."""
    T = ds["T"].where((ds.x >= band[0]) & (ds.x < band[1])).mean("x", skipna=True).dropna("time")
    if T.sizes["time"] < 5:
        return Equilibrium()
    t = T.time.values
    t_peak = float(T.idxmax("time"))
    T_eq = float(T.where(T.time >= t[0] + 0.8 * (t[-1] - t[0])).mean())
    T_peak = float(T.max())
    level = T_eq + fraction * (T_peak - T_eq)
    reached = T.where((T.time > t_peak) & (T <= level), drop=True)
    # no heating peak above the late level (e.g. no shock): nothing relaxes, the start is undefined
    peaked = T_peak - T_eq > 0.01 * abs(T_eq)
    t_start = float(reached.time[0]) if peaked and reached.sizes["time"] else np.nan
    return Equilibrium(t_start=t_start, T_peak=T_peak, T_eq=T_eq, t_peak=t_peak, band=list(band), fraction=fraction)


# ---- Stated tests of SPEC section 8 -------------------------------------------------------------------

LATE_WINDOW = 1.0  # a path's late pressure: its mean over the last time unit of the path
EVENT_ERRORS = 2.0  # a re-pressurisation maximum must exceed the late pressure by this many jackknife errors
PULLBACK_CELLS = 2  # deterministic runs: a retreat of at least this many cells ...
PULLBACK_SAMPLES = 3  # ... sustained over at least this many output samples
DEVELOPED_TOLERANCE = 0.10  # the developed stage: the front speed within this fraction of the developed speed
SPEED_WINDOW = 1.0  # the window of the front-speed fits that find the developed stage


def _event_statistics(p: xr.DataArray, t_cross: float, late_window: float) -> tuple:
    """(excess, overshoot, rise, t_min, t_max, p_late) of one path's pressure (3-sample running mean).

    The record starts at the front crossing (and at the first sample ≥ ½ max p, as in _rebound); the
    shock's own peak is the running maximum up to the first 10 % decay; the post-shock minimum is the
    trough of the largest rise between that decay and the late window (the last ``late_window`` of the
    path), and the candidate re-pressurisation is the top of that rise; ``overshoot`` is its excess
    over the late pressure (the mean over the late window). A monotone creep up to the late value has
    its top below the late mean: a negative overshoot. ``rise`` is the top's height above its trough, and
    ``excess`` = min(overshoot, rise), what the event test reads: a maximum above the late pressure that
    is also a maximum, not a sample of a decay still under way (whose top, a noise wiggle, can sit above
    a late mean taken while p still falls)."""
    p = p.dropna("time").rolling(time=3, center=True, min_periods=1).mean()
    if np.isfinite(t_cross):
        p = p.where(p.time >= t_cross - 1e-9, drop=True)
    nan = (np.nan,) * 6
    if p.sizes["time"] < 5:
        return nan
    p = p.isel(time=slice(int(np.argmax((p >= 0.5 * float(p.max())).values)), None))
    v, t = p.values, p.time.values
    late = t > t[-1] - late_window
    if late.all() or not late.any():
        return nan
    p_late = float(v[late].mean())
    runmax = np.maximum.accumulate(v)
    decayed = np.flatnonzero((v <= (1.0 - DECAY_FRACTION) * runmax) & ~late)
    none = (-np.inf, -np.inf, 0.0)
    if decayed.size == 0:  # no decay before the late window: no post-shock minimum to rise from
        return (*none, np.nan, np.nan, p_late)
    i0 = int(decayed[0])
    before_late = int(np.flatnonzero(~late)[-1])
    segment = v[i0:before_late + 1]
    if segment.size < 2:
        return (*none, np.nan, np.nan, p_late)
    rise = segment - np.minimum.accumulate(segment)  # the largest rise after the first decay ...
    j = int(np.argmax(rise))
    k = int(np.argmin(segment[: j + 1]))  # ... from its trough, the post-shock minimum
    if j == k:  # p only falls before the late window: no rise from a minimum
        return (*none, float(t[i0 + k]), np.nan, p_late)
    overshoot, rise = float(segment[j] - p_late), float(rise[j])
    return (min(overshoot, rise), overshoot, rise, float(t[i0 + k]), float(t[i0 + j]), p_late)


def repressurisation_event(p_along: xr.DataArray, t_cross: xr.DataArray | None = None,
                           replicates: xr.DataArray | None = None, errors: float = EVENT_ERRORS,
                           late_window: float = LATE_WINDOW) -> xr.Dataset:
    """SPEC section 8's re-pressurisation event along each path (dims xi, time).

    After the post-shock minimum of p, a local maximum that exceeds the path's late pressure (its mean
    over the last ``late_window``) by at least ``errors`` jackknife errors (``replicates``: p along the
    same paths of each leave-one-out ensemble, dims member, xi, time), read on ``excess`` (see
    _event_statistics; p1) with its jackknife error ``excess_se`` (a deterministic run's is 0: the sign
    alone decides). ``t_min`` is the start of the rise (the re-pressurisation time), ``t_max`` its top."""
    def cross(xi):
        return float(t_cross.sel(xi=xi)) if t_cross is not None else np.nan

    xis = p_along.xi.values
    rows = np.array([_event_statistics(p_along.sel(xi=xi), cross(xi), late_window) for xi in xis], float)
    names = ("excess", "overshoot", "rise", "t_min", "t_max", "p_late")
    out = xr.Dataset({n: ("xi", rows[:, i]) for i, n in enumerate(names)}, coords={"xi": xis})
    se = np.full(xis.size, np.nan)
    if replicates is not None and replicates.sizes.get("member", 0) >= 3:
        reps = xr.DataArray([[_event_statistics(replicates.isel(member=m).sel(xi=xi), cross(xi), late_window)[0]
                              for xi in xis] for m in range(replicates.sizes["member"])],
                            dims=("member", "xi"), coords={"xi": xis})
        finite = np.isfinite(reps).all("member")
        se = jackknife_error(reps.where(finite, 0.0)).where(finite).values
    out["excess_se"] = ("xi", se)
    out["relative_overshoot"] = out["overshoot"] / out["p_late"]
    out.attrs = {"errors": errors, "late_window": late_window,
                 "criterion": f"after the post-shock minimum, a maximum above the late pressure (mean over the "
                              f"last {late_window:g} of the path) and above its trough by >= {errors:g} jackknife "
                              "errors"}
    return out


def event_verdicts(event: xr.Dataset, errors: float | None = None) -> list:
    """Per path: True (an event), False (none) or None (undefined) at ``errors`` jackknife errors."""
    k = float(event.attrs.get("errors", EVENT_ERRORS)) if errors is None else errors
    out = []
    for o, e in zip(event["excess"].values, event["excess_se"].values):
        if np.isnan(o) or (np.isfinite(o) and np.isnan(e)):
            out.append(None)
        else:
            out.append(bool(o >= k * e and o > 0))
    return out


def pullback_deterministic(x_s: xr.DataArray, cell: float, cells: float = PULLBACK_CELLS,
                           samples: int = PULLBACK_SAMPLES) -> Pullback:
    """A retreat of the front (no smoothing) by at least ``cells`` grid cells below its running maximum,
    sustained over at least ``samples`` consecutive output samples: occurred, t_start (the running
    maximum before it), t_end (the deepest point), drop (the deepest retreat, λ1), x_peak, x_min."""
    s = x_s.dropna("time")
    if s.sizes["time"] < samples:
        return Pullback(min_drop=cells * cell, samples=samples)
    v, t = s.values, s.time.values
    runmax = np.maximum.accumulate(v)
    drawdown = runmax - v
    retreat = drawdown >= cells * cell
    run = np.convolve(retreat.astype(int), np.ones(samples, int), mode="valid")
    hits = np.flatnonzero(run == samples)
    if hits.size == 0:
        i_end = int(np.argmax(drawdown))
        i_start = int(np.argmax(v[: i_end + 1]))
        return Pullback(occurred=False, t_start=float(t[i_start]), t_end=float(t[i_end]), drop=float(drawdown[i_end]),
                        x_peak=float(v[i_start]), x_min=float(v[i_end]), min_drop=cells * cell, samples=samples)
    first = int(hits[0])
    i_start = int(np.argmax(v[: first + 1]))
    # the retreat lasts while the front stays below that maximum; its depth is the deepest point then
    below = np.flatnonzero(v[first:] >= runmax[i_start])
    stop = first + (int(below[0]) if below.size else v.size - first)
    i_end = first + int(np.argmax(drawdown[first:stop]))
    return Pullback(occurred=True, t_start=float(t[i_start]), t_end=float(t[i_end]), drop=float(drawdown[i_end]),
                    x_peak=float(v[i_start]), x_min=float(v[i_end]), min_drop=cells * cell, samples=samples)


def windowed_speed(x_s: xr.DataArray, window: float = SPEED_WINDOW) -> xr.Dataset:
    """Least-squares slope of x_s over [t - window/2, t + window/2] at every sample, with its fit error."""
    s = x_s.dropna("time")
    t, v = s.time.values, s.values
    speed, se = np.full(t.size, np.nan), np.full(t.size, np.nan)
    for i, ti in enumerate(t):
        inside = np.abs(t - ti) <= 0.5 * window + 1e-9
        if inside.sum() >= 4 and t[inside][0] < ti < t[inside][-1]:
            fit = stats.linregress(t[inside], v[inside])
            speed[i], se[i] = fit.slope, fit.stderr
    return xr.Dataset({"speed": ("time", speed), "speed_se": ("time", se)}, coords={"time": t})


def developed_stage_start(x_s: xr.DataArray, developed_speed: float, tolerance: float = DEVELOPED_TOLERANCE,
                          window: float = SPEED_WINDOW) -> float:
    """First time from which the front speed (windowed_speed) stays within ``tolerance`` of the developed
    speed (or within two of its own fit errors, where those are wider); NaN when it never does."""
    w = windowed_speed(x_s, window).dropna("time")
    if w.sizes["time"] == 0 or not np.isfinite(developed_speed):
        return np.nan
    allowed = np.maximum(tolerance * abs(developed_speed), 2.0 * w["speed_se"].values)
    inside = np.abs(w["speed"].values - developed_speed) <= allowed
    if not inside[-1]:
        return np.nan
    outside = np.flatnonzero(~inside)
    first = outside[-1] + 1 if outside.size else 0
    return float(w.time.values[first])


def late_speed_halves(x_s: xr.DataArray, t_from: float, t_to: float,
                      replicates: xr.DataArray | None = None) -> LateSpeed:
    """Slopes of x_s over the two halves of [t_from, t_to] and their difference with its error (the
    jackknife over members with ``replicates``, else the two fits' errors in quadrature)."""
    s = x_s.dropna("time")
    mid = 0.5 * (t_from + t_to)
    halves = [(t_from, mid), (mid, t_to)]

    def slopes(series):
        out = []
        for lo, hi in halves:
            part = series.where((series.time >= lo - 1e-9) & (series.time <= hi + 1e-9), drop=True)
            out.append(stats.linregress(part.time.values, part.values) if part.sizes["time"] >= 3 else None)
        return out

    first, second = slopes(s)
    if first is None or second is None:
        return LateSpeed(halves=halves)
    diff = float(second.slope - first.slope)
    se, kind = float(np.hypot(first.stderr, second.stderr)), "fits"
    if replicates is not None and replicates.sizes.get("member", 0) >= 3:
        reps = []
        for r in replicates.transpose("member", "time"):
            a, b = slopes(r.dropna("time"))
            if a is not None and b is not None:
                reps.append(b.slope - a.slope)
        if len(reps) >= 3:
            se, kind = float(jackknife_error(xr.DataArray(reps, dims="member"))), f"jackknife over {len(reps)} members"
    return LateSpeed(speed_first=float(first.slope), speed_second=float(second.slope), difference=diff,
                     difference_se=se, difference_se_kind=kind, halves=halves)

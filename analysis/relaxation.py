"""Relaxation time scales τ_R along particle paths (SPEC section 5; paper figures 6 and 7b).

Along each particle path ξ the temperature T/T1(t) is taken from its maximum after the path
crosses the shock front to the end of the data (or of the path) and fitted by least squares
(scipy.optimize.curve_fit) with

    T/T1 = A exp(-(t - t_max)/τ_R) + B,

i.e. the paper's A exp(-t/τ_R) + B with the time origin moved to the maximum (τ_R and B are the
same; the paper's amplitude is A exp(t_max/τ_R)); this keeps A the post-front amplitude and the fit
well conditioned. Standard errors are the square roots of the covariance diagonal, with the noise
estimated from the residuals, inflated by √((1+ρ)/(1-ρ)) for the residuals' lag-1 autocorrelation
ρ ≥ 0 (the variance factor of an AR(1) series): along an MD path the residuals are correlated in
time (ρ = 0.7-0.9), and the bare covariance, which assumes independent ones, gave errors about 3x
too small. The asymptote is bounded, B ≥ 0 (a temperature; unbounded, the short windows of the
last paths, which cross the front shortly before the end of the data, fitted a straight decline as
τ_R → large with B far below zero). A path is flagged ``ill_posed`` (its numbers kept, not dropped) when
it has fewer than ``min_points`` samples, the fit fails or has no finite covariance, the amplitude
is not significant (A < 3 σ_A: a flat path), τ_R ≤ 0 or below the sampling interval (a decay within
one sample: a spike, not a relaxation), τ_R is not determined to better than 100 %
(σ_τ > τ_R), τ_R exceeds 10 times the fitted time span (no decay seen), or (relaxation_times) its
window is shorter than twice the case's early τ_R (the median of the earliest third of its
well-posed paths): too short to tell τ_R from B. That last cut goes by the window alone, not by the
path's own τ_R, so that it selects no values: a cut at τ_R > span had kept only the paths that
happened to fit short times, and biased the late τ_R low (median 0.49 for a true 0.66 on windows
of 0.5).
"""
from __future__ import annotations

import warnings

import numpy as np
import xarray as xr
from scipy.optimize import OptimizeWarning, curve_fit

MIN_POINTS = 6
MIN_SPAN_EARLY_TAUS = 2.0  # a path's window must be at least this many early τ_R of its case
SHORT_WINDOW = f"window shorter than {MIN_SPAN_EARLY_TAUS:g} early tau_R"


def decay(t, A, tau, B):
    return A * np.exp(-t / tau) + B


def correlation_inflation(resid, rho_max: float = 0.95) -> float:
    """√((1+ρ)/(1-ρ)) for the lag-1 autocorrelation ρ of the residuals (clipped to [0, rho_max])."""
    r = np.asarray(resid, float) - np.mean(resid)
    denom = float(np.sum(r * r))
    rho = float(np.sum(r[1:] * r[:-1])) / denom if denom > 0 and r.size > 2 else 0.0
    rho = min(max(rho, 0.0), rho_max)
    return float(np.sqrt((1.0 + rho) / (1.0 - rho)))


def fit_relaxation(t, T, min_points: int = MIN_POINTS, noisy: bool = True, floor: float = 0.0) -> dict:
    """Fit one decaying series (t ascending, t measured from its first sample) by A exp(-t/τ) + B, B ≥ ``floor``.

    ``floor`` bounds the asymptote from below: 0 (a temperature) by default, or the equilibrium
    temperature of the piston zone, below which no path relaxes (SPEC section 8).
    ``noisy=False`` (a deterministic continuum profile) leaves the errors uninflated: its residuals
    are the smooth misfit of the exponential, correlated because smooth, not an AR(1) noise (the
    inflation would read the misfit's lag-1 correlation, at the 0.95 cap, as a factor 6)."""
    t, T = np.asarray(t, float), np.asarray(T, float)
    ok = np.isfinite(t) & np.isfinite(T)
    t, T = t[ok], T[ok]
    nan = dict(A=np.nan, A_se=np.nan, tau_R=np.nan, tau_R_se=np.nan, B=np.nan, B_se=np.nan, B_at_floor=False,
               rms_residual=np.nan, r_squared=np.nan, n_points=t.size, span=np.nan, ill_posed=True, reason="")
    if t.size < min_points:
        return {**nan, "reason": "too few points"}
    span = t[-1] - t[0]
    t = t - t[0]
    B0 = max(float(np.mean(T[-max(2, t.size // 5):])), floor)
    A0 = float(T[0] - B0)
    # Initial τ: time to fall to 1/e of the initial excess (or a third of the span).
    below = np.flatnonzero(T - B0 <= A0 / np.e) if A0 > 0 else []
    tau0 = float(t[below[0]]) if len(below) and t[below[0]] > 0 else span / 3.0
    tau_min = 1e-6 * span
    try:
        with warnings.catch_warnings():  # an infinite covariance is reported through ill_posed
            warnings.simplefilter("ignore", OptimizeWarning)
            popt, pcov = curve_fit(decay, t, T, p0=[A0, max(tau0, 1e-3 * span), B0],
                                   bounds=([-np.inf, tau_min, floor], [np.inf, np.inf, np.inf]), max_nfev=20000)
    except (RuntimeError, ValueError) as err:
        return {**nan, "reason": f"fit failed: {err}"[:80]}
    resid = T - decay(t, *popt)
    perr = np.sqrt(np.diag(pcov)) if np.all(np.isfinite(pcov)) else np.full(3, np.nan)
    if noisy:
        perr = perr * correlation_inflation(resid)
    ss_tot = float(np.sum((T - T.mean()) ** 2))
    r2 = 1.0 - float(np.sum(resid**2)) / ss_tot if ss_tot > 0 else np.nan
    A, tau, B = popt
    reasons = []
    if not np.all(np.isfinite(perr)):
        reasons.append("no finite covariance")
    else:
        if not A > 3.0 * perr[0]:
            reasons.append("amplitude not significant")
        if tau > 0 and perr[1] > tau:
            reasons.append("tau undetermined")
    if not tau > tau_min:
        reasons.append("tau not positive")
    elif tau < float(np.median(np.diff(t))):
        reasons.append("tau below the sampling interval")
    elif tau > 10.0 * span:
        reasons.append("no decay within the data")
    at_floor = bool(B <= floor + 1e-6 * max(abs(floor), 1.0))
    return dict(A=A, A_se=perr[0], tau_R=tau, tau_R_se=perr[1], B=B, B_se=perr[2], B_at_floor=at_floor,
                rms_residual=float(np.sqrt(np.mean(resid**2))), r_squared=r2, n_points=t.size, span=span,
                ill_posed=bool(reasons), reason="; ".join(reasons))


def relaxation_times(T_along: xr.DataArray, t_cross: xr.DataArray | None = None,
                     min_points: int = MIN_POINTS, noisy: bool = True, floor: float = 0.0) -> xr.Dataset:
    """τ_R(ξ) from T/T1 sampled along particle paths (dims xi, time), fitted from the post-front maximum.

    ``t_cross`` (on xi, from characteristics.front_crossing) restricts the maximum to after the
    front crossing; without it the maximum of the whole path is used (the upstream gas is at T1).
    """
    rows = []
    for xi in T_along.xi.values:
        series = T_along.sel(xi=xi).dropna("time")
        if t_cross is not None and np.isfinite(float(t_cross.sel(xi=xi))):
            series = series.where(series.time >= float(t_cross.sel(xi=xi)), drop=True)
        if series.sizes["time"] == 0:
            rows.append({**fit_relaxation([], [], min_points), "t_max": np.nan, "T_max": np.nan})
            continue
        t_max = float(series.idxmax("time"))
        tail = series.where(series.time >= t_max, drop=True)
        fit = fit_relaxation(tail.time.values, tail.values, min_points, noisy, floor)
        rows.append({**fit, "t_max": t_max, "T_max": float(series.max())})
    # Windows too short for the case's relaxation time (module docstring): by the window alone.
    good = [r["tau_R"] for r in rows if not r["ill_posed"]]
    if good:
        tau_early = float(np.median(good[:max(len(good) // 3, 1)]))
        for r in rows:
            if r["span"] < MIN_SPAN_EARLY_TAUS * tau_early:
                r["reason"] = "; ".join(filter(None, [r["reason"], SHORT_WINDOW]))
                r["ill_posed"] = True
    names = [k for k in rows[0] if k != "reason"] if rows else []
    out = xr.Dataset({k: ("xi", np.array([r[k] for r in rows])) for k in names},
                     coords={"xi": T_along.xi.values})
    out["reason"] = ("xi", np.array([r["reason"] for r in rows], dtype=str))
    out["tau_R"].attrs = {"units": "lambda1/u_rms1", "model": "T/T1 = A exp(-(t - t_max)/tau_R) + B"}
    out.attrs["floor"] = floor
    return out

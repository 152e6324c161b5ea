"""The paper's claims as stated tests (SPEC sections 6 and 8), evaluated from the cases' diagnostics.

Each claim is declared once in CLAIMS: its id, the statement, the paper's sentence it tests
(``paper_text``), the criterion with its numbers, the function that evaluates it, and the other
reasonable criteria it is also evaluated under (``robustness``: the criterion used before SPEC
section 8 among them). A verdict is True, False or None ("not decided": the data cannot decide at
their precision, or a case the claim needs is missing). A claim of agreement is an equivalence test
(``equivalent``): it holds when the difference and twice its standard error lie inside the tolerance,
fails when the difference lies outside it by more than that, and is undecided otherwise, so noisier
data never make agreement easier. A claim of order is a comparison beyond twice the standard error
(``beyond``). Times quoted as "t ≈ a" hold within ±TIME_TOLERANCE.

The readings of SPEC section 8 were written after the earlier verdicts had been seen: the records
say so (``post_hoc``), and a confirmation ensemble with a fresh seed base gives verdicts beside them.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterable, Mapping

import numpy as np
import xarray as xr

from . import manifest, structure
from .diagnostics import NEAR_PISTON, STABILITY_UNTIL, case_diagnostics, onset_near_piston, tau_summary
from .io import write_text
from .records import flag as _check, plain

TIME_TOLERANCE = 0.5
ERRORS = 2.0  # differences are read at twice their standard error
SPEED_TOLERANCE = 0.10  # "the same developed speed", "a constant speed": within 10 % of the developed speed
PLATEAU_TOLERANCE = 0.25  # "tends to a constant": τ_R changes by at most 25 % of its mean over the developed paths
ONSET_TOLERANCE = 0.3  # "coincides": |onset - t_C-| within 0.3 time units
WINDOW = (1.5, 2.7)  # "between t = 1.5 and t = 2.7"
GROWTH_TIMES = (2.7, 3.9)  # "grow from there": the snapshots at 2.7 and 3.9
RESOLUTION = 2.0  # the earlier criteria's resolution: two values differ beyond this many combined errors


# ---- three-valued logic ------------------------------------------------------------------------------

def _finite(*values) -> bool:
    return all(v is not None and np.isfinite(v) for v in values)


def equivalent(difference, se, tolerance, errors: float = ERRORS):
    """True when |difference| + errors·se ≤ tolerance, False when |difference| - errors·se > tolerance,
    else None (a difference or error that is undefined is None too)."""
    if not _finite(difference, se, tolerance):
        return None
    if abs(difference) + errors * se <= tolerance:
        return True
    return False if abs(difference) - errors * se > tolerance else None


def beyond(difference, se, errors: float = ERRORS):
    """True when difference > errors·se, False when difference < -errors·se, else None."""
    if not _finite(difference, se):
        return None
    return True if difference > errors * se else (False if difference < -errors * se else None)


def all_of(values):
    """Three-valued "and": False if one is False, else None if one is None, else True."""
    values = [_check(v) for v in (values.values() if isinstance(values, Mapping) else values)]
    return False if False in values else (None if None in values else True)


def any_of(values):
    """Three-valued "or": True if one is True, else None if one is None (or there are none), else False."""
    values = [_check(v) for v in values]
    return True if True in values else (None if None in values or not values else False)


def _not(v):
    v = _check(v)
    return None if v is None else not v


def _near(t, target, tol=TIME_TOLERANCE):
    return bool(abs(t - target) <= tol) if _finite(t) else None


# ---- the cases ---------------------------------------------------------------------------------------

class _Diagnosed:
    """A case known by its diagnostics alone (analysis.products.load_diagnostics), with the attrs of a Dataset."""

    def __init__(self, diag):
        self.attrs = {k: diag[k] for k in ("model", "up", "eps", "ustar")}


class Cases:
    """Diagnostics of the cases, looked up by (model, u_p, ε): given as reduced Datasets (diagnostics
    computed on first use) or as diagnostics already computed (analysis.records.CaseDiagnostics, or a
    mapping of the same keys)."""

    def __init__(self, datasets: Iterable[xr.Dataset | dict] | Mapping[str, xr.Dataset | dict],
                 continuum_gate: dict | None = None):
        # continuum_gate: the 2D continuum's onset convergence (continuum_gate below)
        self.continuum_gate = continuum_gate
        values = list(datasets.values() if isinstance(datasets, Mapping) else datasets)
        self.datasets = [v if isinstance(v, xr.Dataset) else _Diagnosed(v) for v in values]
        self._diag = {i: v for i, v in enumerate(values) if not isinstance(v, xr.Dataset)}

    def _diagnostics(self, i: int) -> dict:
        if i not in self._diag:
            self._diag[i] = case_diagnostics(self.datasets[i])
        return self._diag[i]

    def _find(self, match) -> dict | None:
        return next((self._diagnostics(i) for i, ds in enumerate(self.datasets) if match(ds.attrs)), None)

    def get(self, model: str, up: float, eps: float) -> dict | None:
        return self._find(lambda a: str(a.get("model")) == model and math.isclose(float(a["up"]), up)
                          and math.isclose(float(a["eps"]), eps))

    def ratio(self, model: str, up_over_ustar: float, eps: float) -> dict | None:
        return self._find(lambda a: str(a.get("model")) == model and math.isclose(float(a["eps"]), eps)
                          and math.isclose(float(a["up"]) / float(a["ustar"]), up_over_ustar))

    def of_model(self, model: str) -> list[dict]:
        """Every case of ``model``, each once (two cases may share u_p and ε: the map's wide strips)."""
        return [self._diagnostics(i) for i, ds in enumerate(self.datasets) if str(ds.attrs.get("model")) == model]

    def md_continuum_pairs(self):
        """(u_p, ε, MD diagnostics, continuum-1D diagnostics) of every MD case that has its 1D twin."""
        for md in self.of_model("md"):
            cont = self.get("cont1d", md["up"], md["eps"])
            if cont is not None:
                yield md["up"], md["eps"], md, cont


def _name(d) -> str:
    return f"{d['model']}_up{float(d['up']):g}_eps{float(d['eps']):g}"


def _missing(what):
    return None, dict(reason=f"no {what}")


# ---- the front: pullback, stall, speeds ----------------------------------------------------------------

def _front_summary(d):
    return dict(pullback=d["pullback"], stall=d["stall"], developed_speed=d["developed_speed"],
                late_speed=d.get("late_speed"), x_s_max=d["x_s_max"], t_x_s_max=d["t_x_s_max"])


def _constant_speed(d, tolerance=SPEED_TOLERANCE, earlier=False):
    """The slopes of x_s over the two halves of the late window agree within ``tolerance`` of the
    developed speed (equivalent); ``earlier``: one line over the late window with r² > 0.95."""
    dev = d["developed_speed"]
    if earlier:
        r2 = dev.get("r_squared")
        return bool(r2 > 0.95) if _finite(dev["speed"], r2) else None
    halves = d.get("late_speed") or {}
    return equivalent(halves.get("difference"), halves.get("difference_se"), tolerance * abs(dev["speed"]))


def eval_strong_pullback(cases: Cases, tolerance=SPEED_TOLERANCE, earlier=False):
    d = cases.ratio("md", 2.0, 0.95)
    if d is None:
        return _missing("MD case u_p/u* = 2, eps = 0.95")
    dev = d["developed_speed"]
    checks = dict(pullback=d["pullback"]["occurred"], stops_near_1_5=_near(d["pullback"]["t_start"], 1.5),
                  reaccelerates=bool(dev["speed"] > 3 * dev["speed_se"] and dev["speed"] > 0)
                  if _finite(dev["speed"], dev["speed_se"]) else None,
                  constant_late_speed=_constant_speed(d, tolerance, earlier),
                  equilibrium_near_2=_near(d["equilibrium"]["t_start"], 2.0))
    return all_of(checks), dict(checks=checks, **_front_summary(d), equilibrium=d["equilibrium"])


def _event(d, errors=structure.EVENT_ERRORS, earlier=False):
    """Per early path: a re-pressurisation event (SPEC section 8), or ``earlier``: the rebound-fraction
    test used before it (a rise of 0.1 of the peak, decided beyond RESOLUTION errors)."""
    if earlier:
        r = d.get("repressurisation")
        if r is None:
            return []
        se = r["rebound_fraction_se"].values if "rebound_fraction_se" in r else np.full(r.sizes["xi"], np.nan)
        margin = r.rebound_fraction.values - float(r.attrs["rise_fraction"])
        return [True if m >= RESOLUTION * e else (False if -m > RESOLUTION * e else None) for m, e in zip(margin, se)]
    ev = d.get("repressurisation_event")
    return [] if ev is None else structure.event_verdicts(ev, errors)


def _event_evidence(d):
    ev = d.get("repressurisation_event")
    if ev is None:
        return None
    return dict(xi=ev.xi.values, excess=ev.excess.values, excess_se=ev.excess_se.values, overshoot=ev.overshoot.values,
                rise=ev.rise.values, relative_overshoot=ev.relative_overshoot.values, t_min=ev.t_min.values,
                t_max=ev.t_max.values, event=_event(d))


def eval_weak_no_pullback(cases: Cases, errors=structure.EVENT_ERRORS, earlier=False):
    d = cases.ratio("md", 1.0, 0.95)
    if d is None:
        return _missing("MD case u_p/u* = 1, eps = 0.95")
    v = d["front_velocity"].dropna("time")
    n = max(v.sizes["time"] // 4, 1)
    early, late = float(v.isel(time=slice(0, n)).mean()), float(v.isel(time=slice(-n, None)).mean())
    events = _event(d, errors, earlier)
    checks = dict(no_pullback=_not(d["pullback"]["occurred"]), no_stall=_not(d["stall"]["stalled"]),
                  speed_decays=bool(late < early) if _finite(early, late) else None,
                  no_repressurisation=_not(any_of(events)))
    return all_of(checks), dict(checks=checks, early_speed=early, late_speed_mean=late, **_front_summary(d),
                                repressurisation=_event_evidence(d))


def eval_intermediate_stall(cases: Cases, errors=structure.EVENT_ERRORS, earlier=False):
    d = cases.ratio("md", 1.5, 0.95)
    if d is None:
        return _missing("MD case u_p/u* = 1.5, eps = 0.95")
    checks = dict(stall=d["stall"]["stalled"], repressurisation=any_of(_event(d, errors, earlier)))
    return all_of(checks), dict(checks=checks, **_front_summary(d), repressurisation=_event_evidence(d))


def eval_continuum_front_closer(cases: Cases, every_time=False):
    rows = []
    for up, eps, md, cont in cases.md_continuum_pairs():
        if every_time:  # closer at every output time from t = 1 to 6
            a, b = md["shock_front"], cont["shock_front"].interp(time=md["shock_front"].time)
            window = (a.time >= 1.0) & (a.time <= STABILITY_UNTIL)
            gap = (a - b).where(window, drop=True).dropna("time")
            holds = bool((gap > 0).all()) if gap.sizes["time"] else None
            rows.append(dict(up=up, eps=eps, min_gap=float(gap.min()) if gap.sizes["time"] else np.nan, holds=holds))
        else:
            holds = bool(cont["x_s_max"] < md["x_s_max"]) if _finite(cont["x_s_max"], md["x_s_max"]) else None
            rows.append(dict(up=up, eps=eps, md_x_s_max=md["x_s_max"], cont_x_s_max=cont["x_s_max"], holds=holds))
    return (all_of(r["holds"] for r in rows) if rows else None), dict(cases=rows)


def eval_lower_eps_earlier_pullback(cases: Cases, cells=structure.PULLBACK_CELLS, earlier=False):
    """Pullback start and the front's position then both decrease with ε, in MD (its own criterion) and
    in the continuum 1D (a retreat of ``cells`` grid cells, or ``earlier``: MD's smoothed criterion)."""
    verdicts, rows = {}, {}
    for m in ("md", "cont1d"):
        r = []
        for eps in (0.95, 0.90, 0.80):
            d = cases.get(m, 20.0, eps)
            if d is None:
                continue
            pb = d["pullback"] if m == "md" or earlier else d.get("pullback_cells", {}).get(f"cells{cells:g}")
            if pb is not None:
                r.append(dict(eps=eps, **pb))
        rows[m] = r
        if len(r) < 2:
            continue
        occurred = all_of(x["occurred"] for x in r)
        verdicts[m] = occurred if occurred is not True else bool(
            np.all(np.diff([x["t_start"] for x in r]) < 0) and np.all(np.diff([x["x_peak"] for x in r]) < 0))
    return (all_of(verdicts) if verdicts else None), dict(verdicts=verdicts, pullbacks=rows)


def eval_same_developed_speed(cases: Cases, tolerance=SPEED_TOLERANCE, earlier=False):
    """The spread of the developed speeds over ε equivalent to zero within ``tolerance`` of their mean;
    ``earlier``: spread ≤ max(10 % of the mean, 3 √2 max se), which widens with the noise."""
    verdicts, rows = {}, {}
    for m in ("md", "cont1d"):
        r = [dict(eps=eps, **cases.get(m, 20.0, eps)["developed_speed"])
             for eps in (0.95, 0.90, 0.80) if cases.get(m, 20.0, eps) is not None]
        rows[m] = r
        if len(r) < 2:
            continue
        s, se = np.array([x["speed"] for x in r]), np.array([x["speed_se"] for x in r])
        if not _finite(*s, *se):
            verdicts[m] = None
            continue
        spread, spread_se = s.max() - s.min(), float(np.hypot(se[s.argmax()], se[s.argmin()]))
        if earlier:
            verdicts[m] = bool(spread <= max(SPEED_TOLERANCE * abs(s.mean()), 3 * math.sqrt(2) * se.max()))
        else:
            verdicts[m] = equivalent(spread, spread_se, tolerance * abs(s.mean()))
        rows[m] = dict(speeds=r, spread=spread, spread_se=spread_se)
    return (all_of(verdicts) if verdicts else None), dict(verdicts=verdicts, speeds=rows)


# ---- relaxation times ----------------------------------------------------------------------------------

def _tau_by(cases, model, key, values, fixed, part):
    rows = []
    for v in values:
        d = cases.ratio(model, v, fixed["eps"]) if key == "up_over_ustar" else cases.get(model, fixed["up"], v)
        if d is not None and "relaxation" in d:
            rows.append({key: v, **tau_summary(d["relaxation"], part)})
    return rows


def _decreasing(rows, earlier):
    tau = np.array([r["tau_R"] for r in rows])
    se = np.array([r["tau_R_se"] for r in rows])
    if len(rows) < 2 or not np.all(np.isfinite(tau)):
        return None
    if earlier:
        return bool(np.all(np.diff(tau) < 0))
    return all_of(beyond(a - b, math.hypot(sa, sb)) for a, b, sa, sb in zip(tau, tau[1:], se, se[1:]))


def _tau_trend(cases, key, values, fixed, part="all", earlier=False):
    per_model = {m: _tau_by(cases, m, key, values, fixed, part) for m in ("md", "cont1d")}
    verdicts = {m: _decreasing(rows, earlier) for m, rows in per_model.items() if len(rows) >= 2}
    return (all_of(verdicts) if verdicts else None), dict(verdicts=verdicts, median_tau=per_model)


def eval_tau_vs_up(cases: Cases, part="all", earlier=False):
    return _tau_trend(cases, "up_over_ustar", [1.0, 1.5, 2.0], {"eps": 0.95}, part, earlier)


def eval_tau_vs_eps(cases: Cases, part="all", earlier=False):
    return _tau_trend(cases, "eps", [0.95, 0.90, 0.80], {"up": 20.0}, part, earlier)


def _developed_paths(d, floored=True):
    """The well-posed fits of the paths that cross the front once the developed stage has begun."""
    r = d.get("relaxation_floored" if floored else "relaxation")
    t_dev = d.get("developed_stage", {}).get("t_start", np.nan)
    if r is None or not _finite(t_dev) or "t_cross" not in r:
        return None, t_dev
    keep = (~r.ill_posed.astype(bool)) & (r.t_cross >= t_dev)
    return r.where(keep, drop=True), t_dev


def _plateau(r, tolerance):
    """τ_R(ξ) constant over the paths ``r``: the change of a weighted line across their ξ range
    equivalent to zero within ``tolerance`` of their mean τ_R; None below three paths."""
    if r is None or r.sizes.get("xi", 0) < 3:
        return None, dict(n=0 if r is None else int(r.sizes.get("xi", 0)))
    xi, tau, se = r.xi.values, r.tau_R.values, r.tau_R_se.values
    w = 1.0 / np.maximum(se, 1e-12) ** 2
    (slope, _), cov = np.polyfit(xi, tau, 1, w=np.sqrt(w), cov="unscaled")
    span = float(xi.max() - xi.min())
    change, change_se = slope * span, math.sqrt(cov[0, 0]) * span
    return equivalent(change, change_se, tolerance * float(np.mean(tau))), dict(
        n=int(xi.size), xi=[float(xi.min()), float(xi.max())], change=change, change_se=change_se,
        mean_tau=float(np.mean(tau)), at_floor=int(r["B_at_floor"].sum()) if "B_at_floor" in r else None)


def _late_trend_earlier(d):
    """The criterion before SPEC section 8: |linear trend| over the late half of the well-posed ξ ≤ 0.25."""
    r = d.get("relaxation")
    good = r.where(~r.ill_posed.astype(bool), drop=True)
    late = good.isel(xi=slice(good.sizes["xi"] // 2, None))
    if late.sizes["xi"] < 3:
        return None, {}
    slope, _ = np.polyfit(late.xi.values, late.tau_R.values, 1)
    change = abs(slope) * float(late.xi.max() - late.xi.min()) / float(late.tau_R.mean())
    return bool(change <= PLATEAU_TOLERANCE), dict(relative_change=change)


def eval_tau_plateau(cases: Cases, tolerance=PLATEAU_TOLERANCE, floored=True, earlier=False):
    rows = []
    for m in ("md", "cont1d"):
        for d in cases.of_model(m):
            if d.get("relaxation") is None:
                continue
            if earlier:
                holds, ev = _late_trend_earlier(d)
                rows.append(dict(case=_name(d), holds=holds, **ev))
                continue
            r, t_dev = _developed_paths(d, floored)
            holds, ev = _plateau(r, tolerance)
            rows.append(dict(case=_name(d), holds=holds, developed_from=t_dev, **ev))
    return (all_of(r["holds"] for r in rows) if rows else None), dict(cases=rows)


def _early_paths(md, n=None):
    """MD's well-posed paths shocked before its front has lost half its initial speed, at least three
    (or exactly the first ``n``), smallest ξ first."""
    r = md["relaxation"]
    good = r.where(~r.ill_posed.astype(bool), drop=True)
    if n is None:
        t_half = md.get("front_half_speed_time", np.nan)
        inside = int((good.t_cross <= t_half).sum()) if _finite(t_half) and "t_cross" in good else 0
        n = max(inside, 3)
    return good.isel(xi=slice(0, n))


def _lower_early(md, cont, n=None):
    """MD minus continuum τ_R over MD's early paths (the continuum interpolated in ξ between its
    well-posed paths, inside their range), beyond twice its standard error."""
    paths = _early_paths(md, n)
    c = cont["relaxation"].where(~cont["relaxation"].ill_posed.astype(bool), drop=True)
    if paths.sizes["xi"] == 0 or c.sizes["xi"] < 2:
        return None, {}
    inside = (paths.xi >= float(c.xi.min())) & (paths.xi <= float(c.xi.max()))
    paths = paths.where(inside, drop=True)
    if paths.sizes["xi"] == 0:
        return None, dict(reason="no early MD path inside the continuum's fitted range")
    tau_c = np.interp(paths.xi.values, c.xi.values, c.tau_R.values)
    se_c = np.interp(paths.xi.values, c.xi.values, c.tau_R_se.values)
    diff = float(np.mean(paths.tau_R.values - tau_c))
    se = float(np.sqrt(np.sum(paths.tau_R_se.values ** 2) + np.sum(se_c ** 2)) / paths.sizes["xi"])
    return beyond(diff, se), dict(xi=paths.xi.values, md=paths.tau_R.values, cont=tau_c, difference=diff,
                                  error=se)


def eval_continuum_tau_lower_early(cases: Cases, n=None, earlier=False):
    rows = []
    for up, eps, md, cont in cases.md_continuum_pairs():
        if "relaxation" not in md or "relaxation" not in cont:
            continue
        if earlier:  # median of the earliest third of each model's well-posed paths
            tm, tc = tau_summary(md["relaxation"], "early"), tau_summary(cont["relaxation"], "early")
            error, diff = math.hypot(tm["tau_R_se"], tc["tau_R_se"]), tm["tau_R"] - tc["tau_R"]
            rows.append(dict(up=up, eps=eps, difference=diff, error=error, holds=beyond(diff, error, RESOLUTION)))
            continue
        holds, ev = _lower_early(md, cont, n)
        rows.append(dict(up=up, eps=eps, holds=holds, **ev))
    return (all_of(r["holds"] for r in rows) if rows else None), dict(cases=rows)


# ---- the instability ---------------------------------------------------------------------------------

# SPEC section 9: the 2D continuum enters the instability claims only if its onset converges (changes
# by less than its seed-to-seed uncertainty between the two finest grids of the resolution study,
# analysis.resolution.convergence); otherwise its verdict is null, with the reason.
GATE_UNDECIDED = ("the resolution study (profile resolution, results/resolution/resolution/convergence.md) decides: the 2D "
                  "continuum enters when its onset changes by less than its seed-to-seed uncertainty between the "
                  "two finest grids (Δx = 0.086 and 0.039 λ1); no study result was given to this profile")


def continuum_gate(cases) -> dict:
    """{enters, reason} of the 2D continuum in the instability claims."""
    gate = getattr(cases, "continuum_gate", None)
    if gate is None:
        return dict(enters=False, reason=GATE_UNDECIDED)
    converged = gate.get("converged")
    mark = {True: "its onset converges", False: "its onset does not converge", None: "its convergence is not decided"}
    return dict(enters=converged is True, reason=f"resolution study: {mark[converged]} ({gate.get('reason', '')})")


def _gate_model(m, verdict, row, cases):
    """A model's verdict after the gate: the 2D continuum's is None unless its onset converges."""
    if m != "cont2d":
        return verdict
    gate = continuum_gate(cases)
    row["gate"] = gate
    row["ungated_verdict"] = verdict
    return verdict if gate["enters"] else None


def _entering(verdicts: dict, cases) -> dict:
    """The verdicts that decide a claim: the 2D continuum's only where it enters (continuum_gate)."""
    return {m: v for m, v in verdicts.items() if m != "cont2d" or continuum_gate(cases)["enters"]}


def _band_index(ins, lo, hi):
    for b, (a, c) in enumerate(ins["bands"]):
        if math.isclose(a, lo) and math.isclose(c, hi):
            return b
    return None


def _grows(d, dt_out):
    """Growth from 2.7 to 3.9: of the measure over [0, 5) λ1 beyond twice its error (0 for the
    deterministic continuum), or the onset spreading to the band [3, 5) λ1 by 3.9."""
    ins = d["instability"]
    t0, t1 = GROWTH_TIMES
    checks = {}
    whole = _band_index(ins, 0.0, 5.0)
    if whole is not None:
        s = ins["series"].sel(band=whole)
        a, b = float(s.sel(time=t0, method="nearest")), float(s.sel(time=t1, method="nearest"))
        se = 0.0
        if "series_se" in ins:
            sse = ins["series_se"].sel(band=whole)
            se = math.hypot(float(sse.sel(time=t0, method="nearest")), float(sse.sel(time=t1, method="nearest")))
        checks["measure_0_5"] = dict(at_2_7=a, at_3_9=b, se=se, grows=bool(b - a > ERRORS * se) if _finite(a, b, se) else None)
    outer = _band_index(ins, 3.0, 5.0)
    if outer is not None:
        t = ins["onset"].get(outer, np.nan)
        checks["spread_3_5"] = dict(onset=t, grows=bool(t <= t1 + 1e-9) if _finite(t) else False)
    return any_of(c["grows"] for c in checks.values()), checks


def eval_instability_window(cases: Cases, level="main", earlier=False):
    verdicts, rows = {}, {}
    for m in ("md", "cont2d"):
        d = cases.get(m, 20.0, 0.95)
        if d is None or d.get("instability") is None:
            continue
        dt = float(d["instability"]["series"].time.diff("time").median())
        if earlier:  # band [0, 1.5) onset in [1.0, 2.7] and the measure higher at the end than at onset
            t = d["instability"]["onset"].get(0, np.nan)
            s = d["instability"]["series"].sel(band=0)
            late = s.where(s.time >= t, drop=True) if _finite(t) else None
            grows = None if late is None or late.sizes["time"] < 2 else bool(float(late[-1]) > float(late[0]))
            rows[m] = dict(onset=t, grows=grows)
            verdicts[m] = _gate_model(m, grows if _finite(t) and WINDOW[0] - TIME_TOLERANCE <= t <= WINDOW[1] else False,
                                      rows[m], cases)
            continue
        t, se, band = onset_near_piston(d, level)
        delta = dt + (se if _finite(se) else 0.0)
        in_window = bool(WINDOW[0] - delta <= t <= WINDOW[1]) if _finite(t) else False
        grows, growth = _grows(d, dt)
        rows[m] = dict(onset=t, onset_se=se, band=band, delta=delta, in_window=in_window, grows=grows, growth=growth,
                       threshold=d["instability"]["threshold"])
        verdicts[m] = _gate_model(m, all_of([in_window, grows]), rows[m], cases)
    deciding = _entering(verdicts, cases)
    return (all_of(deciding) if deciding else None), dict(verdicts=verdicts, cases=rows)


def eval_weak_stable(cases: Cases, level="main"):
    rows, verdicts = {}, {}
    for m in ("md", "cont2d"):
        d = cases.ratio(m, 1.0, 0.95)
        if d is not None and d.get("instability") is not None:
            ins = d["instability"]
            onsets = ins["onset"] if level == "main" else ins["onset_at_level"][level]
            rows[m] = dict(onset=onsets, until=ins.get("until"))
            verdicts[m] = _gate_model(m, all(not _finite(t) for t in onsets.values()), rows[m], cases)
    deciding = _entering(verdicts, cases)
    holds = all(deciding.values()) if deciding else None
    return holds, dict(verdicts=verdicts, cases=rows)


def eval_onset_follows_c_minus(cases: Cases, tolerance=ONSET_TOLERANCE, sound_speed="eos"):
    """For every MD case whose front stops (pullback or stall): |onset - t_C-| equivalent to zero within
    ``tolerance`` in every case, and t_C- closer to the onsets (RMS) than t_stop and t_eq."""
    rows = []
    for d in cases.of_model("md"):
        cm = d.get("c_minus_from_stop", {})
        if cm.get("stopped_by", "none") == "none":
            continue
        onset, se, band = onset_near_piston(d)
        t_c = cm.get(f"t_c_minus_{sound_speed}", np.nan)
        events = _event_evidence(d) or {}
        first_event = [t for t, e in zip(events.get("t_min", []), events.get("event", [])) if e]
        row = dict(case=_name(d), t_stop=cm["t_stop"], stopped_by=cm["stopped_by"], t_c_minus=t_c,
                   t_repressurisation=first_event[0] if first_event else np.nan, t_eq=d["equilibrium"]["t_start"],
                   onset=onset, onset_se=se, onset_band=band)
        if _finite(onset):
            row["holds"] = equivalent(onset - t_c, se, tolerance) if _finite(t_c) else None
        else:  # no onset: the predicted instability did not come, if it was due inside the judged window
            until = d["instability"].get("until", STABILITY_UNTIL) if d.get("instability") else STABILITY_UNTIL
            row["holds"] = False if _finite(t_c) and t_c + tolerance <= until else None
        rows.append(row)
    if not rows:
        return None, dict(reason="no MD case whose front stops", cases=rows)
    timed = [r for r in rows if _finite(r["onset"])]

    def rms(key):
        v = [r["onset"] - r[key] for r in timed if _finite(r[key])]
        return float(np.sqrt(np.mean(np.square(v)))) if len(v) == len(timed) and v else np.nan

    rival = dict(t_c_minus=rms("t_c_minus"), t_stop=rms("t_stop"), t_eq=rms("t_eq"))
    best = (bool(rival["t_c_minus"] < min(rival["t_stop"], rival["t_eq"]))
            if _finite(*rival.values()) else None)
    return all_of([all_of(r["holds"] for r in rows), best]), dict(cases=rows, rms=rival, c_minus_best=best)


# ---- the Navier–Stokes model (SPEC section 10) ---------------------------------------------------------

FRONT_WINDOW = (0.0, 6.0)  # x_s compared over t in [0, 6], the paper's window


def _front_gap(md, cont, t_from=FRONT_WINDOW[0], stat="rms"):
    """RMS (or max |.|) over t in [t_from, 6] of the model's x_s minus MD's, on MD's output times."""
    a = md["shock_front"]
    b = cont["shock_front"].interp(time=a.time)
    window = (a.time >= t_from) & (a.time <= FRONT_WINDOW[1])
    gap = (b - a).where(window, drop=True).dropna("time")
    if not gap.sizes["time"]:
        return np.nan
    return float(np.sqrt(np.mean(np.square(gap.values)))) if stat == "rms" else float(np.abs(gap.values).max())


def _pullback_depth(d):
    """The front's retreat (λ1): MD by its smoothed drawdown, a continuum run by its 2-cell criterion; 0 if none."""
    pb = d["pullback"] if d["model"] == "md" else d.get("pullback_cells", {}).get(f"cells{structure.PULLBACK_CELLS:g}", {})
    return float(pb["drop"]) if pb and _check(pb.get("occurred")) else 0.0


def _early_tau(md, cont):
    """Mean τ_R over MD's early paths (as continuum_tau_lower_early), of MD and of the model."""
    if "relaxation" not in md or "relaxation" not in cont:
        return np.nan, np.nan
    _, ev = _lower_early(md, cont)
    if "md" not in ev:
        return np.nan, np.nan
    return float(np.mean(ev["md"])), float(np.mean(ev["cont"]))


def eval_navier_stokes_closer(cases: Cases, t_from=FRONT_WINDOW[0], stat="rms", x_s_max=False):
    rows = []
    for md in cases.of_model("md"):
        up, eps = md["up"], md["eps"]
        euler, ns = cases.get("cont1d", up, eps), cases.get("cont1d_ns", up, eps)
        if euler is None or ns is None:
            continue
        if x_s_max:  # the largest x_s nearer MD's
            e, n = (abs(m["x_s_max"] - md["x_s_max"]) for m in (euler, ns))
        else:
            e, n = _front_gap(md, euler, t_from, stat), _front_gap(md, ns, t_from, stat)
        tau_md, tau_e = _early_tau(md, euler)
        _, tau_n = _early_tau(md, ns)
        rows.append(dict(up=up, eps=eps, euler=e, navier_stokes=n, holds=bool(n < e) if _finite(e, n) else None,
                         pullback_md=_pullback_depth(md), pullback_euler=_pullback_depth(euler),
                         pullback_navier_stokes=_pullback_depth(ns), x_s_max_md=md["x_s_max"],
                         x_s_max_euler=euler["x_s_max"], x_s_max_navier_stokes=ns["x_s_max"],
                         tau_early_md=tau_md, tau_early_euler=tau_e, tau_early_navier_stokes=tau_n))
    if not rows:
        return _missing("MD case with both its Euler and its Navier-Stokes 1D twin")
    return all_of(r["holds"] for r in rows), dict(cases=rows, statistic="max |gap|" if stat != "rms" else "rms",
                                                  window=[t_from, FRONT_WINDOW[1]])


# ---- the registry -------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Claim:
    """One claim: what it says, what the paper says, the test, and the other tests it is put to."""
    id: str
    statement: str
    paper_text: str
    criterion: str
    evaluate: Callable
    robustness: tuple = field(default_factory=tuple)  # (criterion, options of evaluate)
    post_hoc: bool = True  # written after earlier verdicts were seen (SPEC section 8); False: before its first run


EARLIER = "the criterion used before SPEC section 8"
CLAIMS = (
    Claim("strong_pullback",
          "u_p/u* = 2, ε = 0.95: the front decelerates, stops (t ≈ 1.5) and pulls back toward the piston, then "
          "re-accelerates to a constant speed; the equilibrium zone begins at the piston near t ≈ 2.",
          "When the shock stops and begins pulling towards the piston, a C- wave extends to the piston. At the "
          "point where this characteristic meets the piston, the equilibrium zone begins. [...] beginning at "
          "t≈2. [...] a constant front velocity is attained.",
          f"MD: pullback detected; it starts within ±{TIME_TOLERANCE} of 1.5; late speed > 3 se; the slopes of x_s "
          f"over the two halves of the late window equivalent within {SPEED_TOLERANCE:.0%} of the developed speed "
          f"(at {ERRORS:g} jackknife errors); the equilibrium zone starts within ±{TIME_TOLERANCE} of 2.",
          eval_strong_pullback,
          (("constant speed within 5 % of the developed speed", dict(tolerance=0.05)),
           ("constant speed within 20 % of the developed speed", dict(tolerance=0.20)),
           (EARLIER + ": one line over the late window with r² > 0.95", dict(earlier=True)))),
    Claim("weak_no_pullback",
          "u_p/u* = 1: no pullback, a gradual decay of the front speed, no re-pressurisation at the piston.",
          "u_p/u*=1.0, which shows no pullback. Instead, the strong initial shock wave is followed by a gradual "
          "decay of the shock velocity. In this case, the early particle paths do not experience a "
          "re-pressurization along the piston face.",
          "MD: no pullback, no stall, the mean front speed over the last quarter below that over the first; along "
          f"none of the first three shocked paths a maximum after the post-shock minimum of p (the top of the "
          f"largest rise after p first falls 10 % below its peak) that exceeds both the path's late pressure "
          f"(mean over its last {structure.LATE_WINDOW:g} time unit) and its trough by "
          f"{structure.EVENT_ERRORS:g} jackknife errors (so the shock's own peak and a creep are no event).",
          eval_weak_no_pullback,
          (("the event at 1 jackknife error", dict(errors=1.0)), ("the event at 4 jackknife errors", dict(errors=4.0)),
           (EARLIER + ": a rebound of 0.1 of the post-shock peak, decided beyond 2 errors", dict(earlier=True)))),
    Claim("intermediate_stall",
          "u_p/u* = 1.5: a stall of the front, with re-pressurisation.",
          "for u_p/u*=1.5, there is a stall in the shock front from the increasing rate of decay. For this case "
          "there is also a re-pressurization event, similar to that seen for u_p/u*=2.0",
          "MD: the front speed stays ≤ 0.1 u_rms1 for ≥ 0.2 after its maximum; and a re-pressurisation event "
          f"(as in weak_no_pullback, {structure.EVENT_ERRORS:g} jackknife errors) along one of the first three "
          "shocked paths.",
          eval_intermediate_stall,
          (("the event at 1 jackknife error", dict(errors=1.0)), ("the event at 4 jackknife errors", dict(errors=4.0)),
           (EARLIER + ": a rebound of 0.1 of the post-shock peak, decided beyond 2 errors", dict(earlier=True)))),
    Claim("continuum_front_closer",
          "The continuum front does not get as far from the piston as the MD front.",
          "the shocks from the continuum model do not extend as far ahead of the piston as the MD solution, "
          "which is now seen for all values of ε.",
          "Per MD case with its 1D twin: the largest x_s of the continuum below MD's.",
          eval_continuum_front_closer,
          (("the continuum front behind MD's at every output time in [1, 6]", dict(every_time=True)),)),
    Claim("tau_decreases_with_up",
          "τ_R decreases with increasing u_p/u* (ε = 0.95).",
          "Results show that τ_R decreases with increasing u_p/u*",
          f"MD and continuum 1D: the median τ_R of the well-posed paths falls from each u_p/u* to the next by more "
          f"than {ERRORS:g} combined standard errors (median fit errors).",
          eval_tau_vs_up,
          (("medians over the earliest third of the paths", dict(part="early")),
           ("medians over the latest half of the paths", dict(part="late")),
           (EARLIER + ": medians strictly decreasing", dict(earlier=True)))),
    Claim("tau_decreases_with_lower_eps",
          "τ_R decreases with decreasing ε (u_p = 20).",
          "As expected, τ_R decreases with decreasing ε, representing a more rapid decay.",
          f"MD and continuum 1D: the median τ_R of the well-posed paths falls from each ε to the next lower by more "
          f"than {ERRORS:g} combined standard errors (median fit errors).",
          eval_tau_vs_eps,
          (("medians over the earliest third of the paths", dict(part="early")),
           ("medians over the latest half of the paths", dict(part="late")),
           (EARLIER + ": medians strictly decreasing", dict(earlier=True)))),
    Claim("tau_plateau",
          "τ_R tends to a constant at large ξ, for the paths crossing the front during the developed stage.",
          "Eventually, τ_R tends to a constant for each u_p/u*, corresponding to the particle paths crossing the "
          "shock front during the developed stage.",
          "MD and continuum 1D, every case: the well-posed paths that cross the front after the developed stage "
          f"has begun (the front speed over 1-unit windows within {structure.DEVELOPED_TOLERANCE:.0%} of the "
          "developed speed from then on), fitted with the asymptote B bounded below by the piston zone's "
          "equilibrium temperature; the change of a weighted line through τ_R(ξ) across them equivalent to zero "
          f"within {PLATEAU_TOLERANCE:.0%} of their mean τ_R; fewer than three such paths: not decided.",
          eval_tau_plateau,
          (("B bounded by 0 only", dict(floored=False)), ("within 12.5 %", dict(tolerance=0.125)),
           ("within 50 %", dict(tolerance=0.5)),
           (EARLIER + ": |trend| over the late half of all well-posed ξ ≤ 25 % of τ_R", dict(earlier=True)))),
    Claim("continuum_tau_lower_early",
          "Continuum τ_R is lower than MD τ_R at early ξ.",
          "The initial values of τ_R are lower for the continuum model",
          "Per MD case with its 1D twin: over MD's well-posed paths shocked before its front has lost half its "
          "initial speed (at least the first three), the mean of MD τ_R minus the continuum's (interpolated in ξ) "
          f"beyond {ERRORS:g} standard errors.",
          eval_continuum_tau_lower_early,
          (("the first path only", dict(n=1)), ("the first five paths", dict(n=5)),
           (EARLIER + ": medians over the earliest third, beyond 2 combined errors", dict(earlier=True)))),
    Claim("lower_eps_earlier_pullback",
          "Lower ε: earlier pullback, closer to the piston.",
          "decreasing ε generates a more rapid decay of the shock front. This is shown by the shock pulling "
          "towards the piston after a shorter time. These shocks are also closer to the piston",
          "u_p = 20, ε = 0.95, 0.90, 0.80: a pullback in each, its start time and the front position then both "
          "decreasing with ε; MD by its smoothed drawdown criterion (analysis.structure), the deterministic "
          f"continuum by a retreat of ≥ {structure.PULLBACK_CELLS} cells sustained over "
          f"≥ {structure.PULLBACK_SAMPLES} output samples, without smoothing.",
          eval_lower_eps_earlier_pullback,
          (("continuum retreat of 1 cell", dict(cells=1)), ("continuum retreat of 4 cells", dict(cells=4)),
           (EARLIER + ": the smoothed drawdown criterion for the continuum too", dict(earlier=True)))),
    Claim("same_developed_speed",
          "All ε reach the same developed front speed (u_p = 20).",
          "Although shocks develop faster with decreasing ε, all shocks tend to the same developed velocity.",
          "MD and continuum 1D: the spread (max - min) of the developed speeds over ε equivalent to zero within "
          f"{SPEED_TOLERANCE:.0%} of their mean, at {ERRORS:g} standard errors of the spread.",
          eval_same_developed_speed,
          (("within 5 %", dict(tolerance=0.05)), ("within 20 %", dict(tolerance=0.20)),
           (EARLIER + ": spread ≤ max(10 % of the mean, 3√2 max se)", dict(earlier=True)))),
    Claim("instability_window",
          "u_p = 20, ε = 0.95: the shock is planar up to t ≈ 1.5; density non-uniformities appear at the piston "
          "face between t = 1.5 and t = 2.7 and grow from there.",
          "For later times, high density non-homogeneities appear at the piston face. This is seen at t=2.7, "
          "confirming that these instabilities occur between t=1.5 and t=2.7. [...] Once the shock evolution "
          "enters to the developed stage, the clusters begin growing from the piston",
          "MD and continuum 2D: the earliest onset among the bands within 3 λ1 of the piston lies in "
          "[1.5 - δ, 2.7] (δ: one output interval plus the onset's jackknife error); and from 2.7 to 3.9 the "
          f"measure over [0, 5) λ1 grows by more than {ERRORS:g} errors, or the onset spreads to [3, 5) λ1. "
          "The 2D continuum enters only if its onset converges (SPEC section 9); else its verdict is null.",
          eval_instability_window,
          (("the onset level halved", dict(level="half")), ("the onset level doubled", dict(level="double")),
           (EARLIER + ": band [0, 1.5) onset in [1.0, 2.7], the measure higher at the end", dict(earlier=True)))),
    Claim("weak_stable",
          "u_p/u* ≤ 1 stays stable (no onset of transverse non-uniformity at the piston).",
          "Previous results have shown that for decreasing u_p the shocks become stable in the MD simulations "
          "for u_p/u* ≲ 1.",
          f"MD and continuum 2D at u_p/u* = 1: no onset in any band over t ≤ {STABILITY_UNTIL:g}. The 2D "
          "continuum enters only if its onset converges (SPEC section 9); else its verdict is null.",
          eval_weak_stable,
          (("the onset level halved", dict(level="half")), ("the onset level doubled", dict(level="double")))),
    Claim("onset_follows_c_minus",
          "The instability sets in when the rear-running waves from the stopping front reach the piston.",
          "Interestingly, this re-pressurization coincides with the time that rear running pressure waves from "
          "the pulling back shock front meet the piston, suggesting a possible relationship between these gas "
          "dynamic events and the ensuing instability.",
          "Every MD case whose front stops (pullback or stall): t_stop, t_C- (the C- launched from the front at "
          "t_stop reaches the piston), the onset (earliest among the bands within 3 λ1); |onset - t_C-| "
          f"equivalent to zero within {ONSET_TOLERANCE} (at {ERRORS:g} jackknife errors of the onset) in every case, "
          "and t_C- closer to the onsets (RMS over the cases) than t_stop and the equilibrium-zone start t_eq.",
          eval_onset_follows_c_minus,
          (("within 0.15", dict(tolerance=0.15)), ("within 0.5", dict(tolerance=0.5)),
           ("C- with the printed sound speed", dict(sound_speed="paper")))),
    Claim("navier_stokes_closer",
          "The Navier-Stokes continuum (Enskog viscosity and heat conduction, SPEC section 10) puts the front "
          "nearer the MD front than the Euler continuum does.",
          "For decreasing ε, discrepancies between the two models are more evident. This may be due to a "
          "combination of the equation of state that was used in the continuum model, and an increasing role "
          "that viscosity has for decreasing ε, with our continuum model unable to capture that.",
          f"Per MD case with both 1D twins (Euler and Navier-Stokes, the same grid): the RMS over t in "
          f"[{FRONT_WINDOW[0]:g}, {FRONT_WINDOW[1]:g}] (MD's output times, the model interpolated) of x_s - x_s,MD "
          "is smaller for Navier-Stokes than for Euler, in every case; the evidence gives both RMS values, the "
          "pullback depths and the early τ_R (MD's early paths, as continuum_tau_lower_early) of MD and both models.",
          eval_navier_stokes_closer,
          (("over t in [1, 6] (the first time unit left out)", dict(t_from=1.0)),
           ("the largest |x_s - x_s,MD| over [0, 6] in place of the RMS", dict(stat="max")),
           ("the largest x_s nearer MD's", dict(x_s_max=True))),
          post_hoc=False),
)
CLAIM_IDS = tuple(c.id for c in CLAIMS)


def _as_cases(x, continuum_gate=None):
    return x if hasattr(x, "ratio") else Cases(x, continuum_gate)


def evaluate_one(claim_id: str, cases, **options) -> dict:
    """One claim's {id, holds, evidence} under its criterion, or under ``options`` (a robustness entry's)."""
    claim = next(c for c in CLAIMS if c.id == claim_id)
    holds, evidence = claim.evaluate(_as_cases(cases), **options)
    return dict(id=claim_id, holds=_check(holds), evidence=plain(evidence, digits=4))


def _claim_record(claim: Claim, cases: Cases, extra_robustness=()) -> dict:
    """One claim as {id, statement, paper_text, criterion, holds, evidence, robustness, robust, post_hoc}:
    its verdict, and its robustness entries' (then ``extra_robustness``: (criterion, verdict) pairs decided
    on other cases)."""
    holds, evidence = claim.evaluate(cases)
    robustness = [dict(criterion=text, holds=claim.evaluate(cases, **opts)[0]) for text, opts in claim.robustness]
    robustness += [dict(criterion=text, holds=verdict) for text, verdict in extra_robustness]
    return dict(id=claim.id, statement=claim.statement, paper_text=claim.paper_text, criterion=claim.criterion,
                holds=_check(holds), evidence=plain(evidence, digits=4), robustness=robustness,
                robust=all(r["holds"] == _check(holds) for r in robustness), post_hoc=claim.post_hoc)


def evaluate_claims(datasets, density_front=None, confirmation=None, continuum_convergence=None) -> list[dict]:
    """Every claim as {id, statement, paper_text, criterion, holds, evidence, robustness, robust, post_hoc}.

    ``density_front``: the same cases diagnosed from the density criterion's front (a robustness entry
    of every claim). ``confirmation``: the cases with the MD ensembles of a fresh seed base; each record
    gains ``confirmation`` {holds, evidence}. ``continuum_convergence``: the resolution study's verdict
    (analysis.resolution.convergence), the gate of the 2D continuum in the instability claims."""
    cases = _as_cases(datasets, continuum_convergence)
    other = _as_cases(density_front, continuum_convergence) if density_front is not None else None
    fresh = _as_cases(confirmation, continuum_convergence) if confirmation is not None else None
    out = []
    for claim in CLAIMS:
        extra = ((("the density front (ρ/ρ1 ≥ 2) in place of the temperature front", claim.evaluate(other)[0]),)
                 if other is not None else ())
        record = _claim_record(claim, cases, extra)
        if fresh is not None:
            f_holds, f_evidence = claim.evaluate(fresh)
            record["confirmation"] = dict(holds=_check(f_holds), evidence=plain(f_evidence, digits=4))
        out.append(record)
    return out


MARK = {True: "holds", False: "does not hold", None: "not decided"}


def _verdict(holds, evidence):
    by_model = evidence.get("verdicts") if isinstance(evidence, dict) else None
    if not by_model:
        return MARK[holds]
    return MARK[holds] + " (" + ", ".join(f"{m}: {MARK[v]}" for m, v in by_model.items()) + ")"


def claims_markdown(claims: list[dict], superseded: dict | None = None) -> str:
    """A table of the verdicts (main, confirmation, robustness), then each claim's test and evidence.
    ``superseded`` (a profile's analysis.superseded_by): the claims another profile decides, and why."""
    confirmed = all("confirmation" in c for c in claims)
    lines = ["# Claims of the paper, evaluated from the data", "",
             "Every criterion below was written after the verdicts of earlier criteria had been seen (post hoc, "
             "SPEC section 8), except those marked pre-registered, written before their first run" + ("; the confirmation column is the same test on MD ensembles with a fresh "
                                  "seed base." if confirmed else "."), ""]
    def gate(c):
        cases = c.get("evidence", {}).get("cases") if isinstance(c.get("evidence"), dict) else None
        row = cases.get("cont2d") if isinstance(cases, dict) else None
        return row.get("gate") if isinstance(row, dict) else None

    gates = [g for g in map(gate, claims) if g]
    if gates:
        lines += [f"The 2D continuum in the instability claims: {'enters' if gates[0]['enters'] else 'no verdict'}; "
                  f"{gates[0]['reason']}.", ""]
    if superseded:
        lines += [f"The `{superseded['profile']}` profile decides {', '.join(superseded['claims'])}: "
                  f"{superseded['reason']} (`results/{superseded['profile']}/claims.md`).", ""]
    lines += [
             "| id | verdict | " + ("confirmation | " if confirmed else "") + "robust? |",
             "| --- | --- | " + ("--- | " if confirmed else "") + "--- |"]
    for c in claims:
        differing = [r["criterion"] for r in c["robustness"] if r["holds"] != c["holds"]]
        robust = "yes" if not differing else "hangs on: " + "; ".join(
            f"{r['criterion']} → {MARK[r['holds']]}" for r in c["robustness"] if r["holds"] != c["holds"])
        lines.append(f"| {c['id']} | {_verdict(c['holds'], c['evidence'])} | "
                     + (f"{_verdict(c['confirmation']['holds'], c['confirmation']['evidence'])} | " if confirmed else "")
                     + f"{robust} |")
    lines.append("")
    for c in claims:
        kind = "post hoc" if c.get("post_hoc", True) else "pre-registered"
        lines += [f"## {c['id']}: {MARK[c['holds']]} ({kind} criterion)", "", c["statement"], "",
                  f"> {c['paper_text']}", "", f"**Criterion.** {c['criterion']}", "", "**Robustness.**", ""]
        lines += [f"- {r['criterion']}: {MARK[r['holds']]}" for r in c["robustness"]]
        if "confirmation" in c:
            lines += ["", f"**Confirmation ensemble:** {MARK[c['confirmation']['holds']]}"]
        lines += ["", "```json", json.dumps(c["evidence"], indent=1, ensure_ascii=False), "```", ""]
    return "\n".join(lines)


def write_claims(claims: list[dict], json_path: str | Path, md_path: str | Path | None = None,
                 provenance: dict | None = None, superseded: dict | None = None) -> None:
    """claims.json as {"provenance", "claims", "superseded_by"} and claims.md with the same provenance line."""
    write_text(json_path, json.dumps({"provenance": provenance or {}, "claims": claims, "superseded_by": superseded},
                                     indent=1, ensure_ascii=False))
    if md_path is not None:
        write_text(md_path, claims_markdown(claims, superseded) + manifest.markdown_footer(provenance))


def read_claims(json_path: str | Path) -> list[dict]:
    return json.loads(Path(json_path).read_text())["claims"]


# ---- the instability map (SPEC section 11) ---------------------------------------------------------------
# Each map case is its MD diagnostics (analysis.diagnostics) with "instability_map", the map's measure
# (analysis.instability_map: long modes of wavelength 4-10 λ1 by DCT, against the no-structure level for
# its member count and strip), judged over t ≤ min(6, t_end). These criteria were written from the SPEC's
# and the paper's words before the map's verdicts were read (pre-registered, not post hoc).

MAP_STABLE_RATIO = 1.0  # "u_p/u* ≲ 1": the cases at or below it


def _map_measure(d: dict, measure: str) -> dict:
    """The case with the measure the claim reads as its "instability": "map" (instability_map) or
    "figure8" (the figure-8 measure of the same runs, long modes λ ≥ 4 λ1)."""
    return {**d, "instability": d.get("instability_map")} if measure == "map" else d


def _map_grid(cases: Cases, measure: str) -> list[dict]:
    return [_map_measure(d, measure) for d in cases.of_model("md") if d.get("map_set", "md_map") == "md_map"]


def eval_map_stable_below_threshold(cases: Cases, level="main", measure="map", ratio=MAP_STABLE_RATIO):
    """Every map case with u_p/u* ≤ ``ratio`` (each ε): no onset in any band over its judged window."""
    rows = []
    for d in _map_grid(cases, measure):
        if d["up_over_ustar"] > ratio + 1e-9:
            continue
        ins = d.get("instability")
        if ins is None:
            rows.append(dict(case=_name(d), onset=None, stable=None))
            continue
        onsets = ins["onset"] if level == "main" else ins["onset_at_level"][level]
        rows.append(dict(case=_name(d), onset=onsets, until=ins.get("until"), threshold=ins.get("threshold"),
                         stable=all(not _finite(t) for t in onsets.values())))
    if not rows:
        return None, dict(reason=f"no map case at u_p/u* ≤ {ratio:g}", cases=rows)
    return all_of(r["stable"] for r in rows), dict(cases=rows)


def eval_map_onset_follows_c_minus(cases: Cases, tolerance=ONSET_TOLERANCE, sound_speed="eos", measure="map"):
    """SPEC section 8's onset_follows_c_minus over the map's grid (eval_onset_follows_c_minus on its cases)."""
    grid = _map_grid(cases, measure)
    if not grid:
        return None, dict(reason="no map case")
    return eval_onset_follows_c_minus(Cases(grid), tolerance=tolerance, sound_speed=sound_speed)


MAP_CLAIMS = (
    Claim("map_stable_below_threshold",
          "Over the map, u_p/u* ≤ 1 stays stable at every ε (no onset of transverse structure at the piston).",
          "Previous results have shown that for decreasing u_p the shocks become stable in the MD simulations "
          "for u_p/u* ≲ 1.",
          f"Every MD case of the map's grid with u_p/u* ≤ {MAP_STABLE_RATIO:g} (every ε): no onset in any band of "
          "the map's measure (the pooled power of the transverse cosine modes of wavelength 4-10 λ1 over that of "
          "the short modes; onset: at or above max(the profile's onset level, the 99.9 % no-structure quantile for "
          "the member count and strip) for 3 consecutive samples) over t ≤ min(6, t_end).",
          eval_map_stable_below_threshold,
          (("the onset level halved (not below the no-structure quantile)", dict(level="half")),
           ("the onset level doubled", dict(level="double")),
           ("the figure-8 measure (long modes λ ≥ 4 λ1) of the same runs", dict(measure="figure8"))),
          post_hoc=False),
    Claim("map_onset_follows_c_minus",
          "Over the map, the instability sets in when the rear-running waves from the stopping front reach the "
          "piston.",
          "Interestingly, this re-pressurization coincides with the time that rear running pressure waves from "
          "the pulling back shock front meet the piston, suggesting a possible relationship between these gas "
          "dynamic events and the ensuing instability.",
          "Every MD case of the map's grid whose front stops (pullback or stall): t_stop, t_C- (the C- launched "
          "from the front at t_stop reaches the piston), the onset of the map's measure (earliest among the bands "
          f"within {NEAR_PISTON:g} λ1); |onset - t_C-| equivalent to zero within {ONSET_TOLERANCE} (at {ERRORS:g} "
          "jackknife errors of the onset) in every case, a case without onset failing if t_C- + the tolerance lies "
          "inside its judged window t ≤ min(6, t_end); and t_C- closer to the onsets (RMS over the cases) than "
          "t_stop and the equilibrium-zone start t_eq.",
          eval_map_onset_follows_c_minus,
          (("within 0.15", dict(tolerance=0.15)), ("within 0.5", dict(tolerance=0.5)),
           ("C- with the printed sound speed", dict(sound_speed="paper")),
           ("the figure-8 measure (long modes λ ≥ 4 λ1) of the same runs", dict(measure="figure8"))),
          post_hoc=False),
)
MAP_CLAIM_IDS = tuple(c.id for c in MAP_CLAIMS)


def evaluate_map_claims(cases) -> list[dict]:
    """The map's claims as evaluate_claims' records (pre-registered: post_hoc False)."""
    cases = _as_cases(cases)
    return [_claim_record(claim, cases) for claim in MAP_CLAIMS]

"""The claims of SPEC section 6 evaluated from the data into ``{id, statement, holds, evidence}`` records.

Input: the reduced Datasets of the cases (analysis.ensemble; attrs model, up, eps, ustar), any
subset. Every verdict is computed from diagnostics of the data (analysis.diagnostics), never from
constants; ``holds`` is None when a case the claim needs is missing or its diagnostic is undefined
(unless another of its checks fails, which alone refutes it: a three-valued "and", _all_checks),
or when the data do not decide (a comparison of τ_R, or a re-pressurisation rebound with its threshold,
within RESOLUTION of its uncertainty).
The tolerances on the paper's times are stated in each record's evidence (``criterion``):
times quoted as "t ≈ a" are taken to hold within ±0.5 λ1/u_rms1 (10 output intervals).
"""
from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Iterable, Mapping

import numpy as np
import xarray as xr

from . import manifest, relaxation
from .diagnostics import case_diagnostics, tau_summary
from .io import write_text
from .products import flag as _check  # (True, False or None: an undefined flag read back as NaN is None)

TIME_TOLERANCE = 0.5
SPEED_TOLERANCE = 0.10  # relative spread allowed for "the same developed speed"
PLATEAU_TOLERANCE = 0.25  # relative change of τ_R over the late half of ξ allowed for "constant"
RESOLUTION = 2.0  # two τ_R differ when they are this many combined standard errors apart (a rebound and its threshold too)


class _Diagnosed:
    """A case known by its diagnostics alone (analysis.products.load_diagnostics), with the attrs of a Dataset."""

    def __init__(self, diag: dict):
        self.attrs = {k: diag[k] for k in ("model", "up", "eps", "ustar")}


class Cases:
    """Diagnostics of the cases, looked up by (model, u_p, ε): given as reduced Datasets (diagnostics
    computed on first use) or as diagnostics dicts already computed."""

    def __init__(self, datasets: Iterable[xr.Dataset | dict] | Mapping[str, xr.Dataset | dict]):
        values = list(datasets.values() if isinstance(datasets, Mapping) else datasets)
        self.datasets = [_Diagnosed(v) if isinstance(v, dict) else v for v in values]
        self._diag = {i: v for i, v in enumerate(values) if isinstance(v, dict)}

    def get(self, model: str, up: float, eps: float) -> dict | None:
        for i, ds in enumerate(self.datasets):
            a = ds.attrs
            if str(a.get("model")) == model and math.isclose(float(a["up"]), up) and \
                    math.isclose(float(a["eps"]), eps):
                if i not in self._diag:
                    self._diag[i] = case_diagnostics(ds)
                return self._diag[i]
        return None

    def md_continuum_pairs(self):
        """(u_p, ε, MD diagnostics, continuum-1D diagnostics) of every MD case that has its 1D twin."""
        for ds in self.datasets:
            a = ds.attrs
            if a.get("model") != "md":
                continue
            up, eps = float(a["up"]), float(a["eps"])
            cont = self.get("cont1d", up, eps)
            if cont is not None:
                yield up, eps, self.get("md", up, eps), cont

    def ratio(self, model: str, up_over_ustar: float, eps: float) -> dict | None:
        for ds in self.datasets:
            a = ds.attrs
            if str(a.get("model")) == model and math.isclose(float(a["up"]) / float(a["ustar"]), up_over_ustar) \
                    and math.isclose(float(a["eps"]), eps):
                return self.get(model, float(a["up"]), eps)
        return None


def _record(cid, statement, holds, **evidence):
    return {"id": cid, "statement": statement, "holds": None if holds is None else bool(holds),
            "evidence": _plain(evidence)}


def _plain(v):
    if isinstance(v, dict):
        return {str(k): _plain(x) for k, x in v.items()}
    if isinstance(v, (list, tuple, np.ndarray)):
        return [_plain(x) for x in v]
    if isinstance(v, (np.bool_, bool)):
        return bool(v)
    if isinstance(v, (np.integer,)):
        return int(v)
    if isinstance(v, (float, np.floating)):
        return None if not np.isfinite(v) else round(float(v), 4)
    return v


def _near(t, target, tol=TIME_TOLERANCE):
    """t within tol of target; None when t is undefined (NaN: the event was not seen)."""
    return bool(abs(t - target) <= tol) if _finite(t) else None


def _all_checks(checks):
    """Three-valued "and" of the checks (a dict's values, or any iterable): False if one fails (that
    alone refutes the claim), else None if one is undefined (not decided), else True."""
    values = [_check(v) for v in (checks.values() if isinstance(checks, Mapping) else checks)]
    return False if False in values else (None if None in values else True)


def _negated(check):
    check = _check(check)
    return None if check is None else not check


def _finite(*values) -> bool:
    return all(v is not None and np.isfinite(v) for v in values)


def _front_summary(d):
    return dict(pullback=d["pullback"], stall=d["stall"], developed_speed=d["developed_speed"],
                x_s_max=d["x_s_max"], t_x_s_max=d["t_x_s_max"])


def claim_strong_pullback(cases: Cases) -> dict:
    st = ("u_p/u* = 2, ε = 0.95: the front decelerates, stops (t ≈ 1.5) and pulls back toward the piston, "
          "then re-accelerates to a constant speed; the equilibrium zone begins at the piston near t ≈ 2.")
    d = cases.ratio("md", 2.0, 0.95)
    if d is None:
        return _record("strong_pullback", st, None, reason="no MD case u_p/u* = 2, eps = 0.95")
    pb, dev, eq = d["pullback"], d["developed_speed"], d["equilibrium"]
    speed_known, r2 = _finite(dev["speed"], dev["speed_se"]), dev.get("r_squared")
    checks = dict(pullback=pb["occurred"], stops_near_1_5=_near(pb["t_start"], 1.5),
                  reaccelerates=bool(dev["speed"] > 3 * dev["speed_se"] and dev["speed"] > 0) if speed_known else None,
                  constant_late_speed=bool(r2 > 0.95) if speed_known and _finite(r2) else None,
                  equilibrium_near_2=_near(eq["t_start"], 2.0))
    holds = _all_checks(checks)
    return _record("strong_pullback", st, holds, checks=checks, **_front_summary(d),
                   equilibrium=eq, criterion=f"times within ±{TIME_TOLERANCE}; late speed > 3 se, r² > 0.95")


def _repress_paths(r):
    """Per early path: re-pressurised (True), not (False), or undecided (None) when its rebound is
    within RESOLUTION standard errors of the threshold (the jackknife over members; 0 for the
    deterministic continuum) or either is unknown (NaN: no path data, or an MD case without replicates)."""
    se = r["rebound_fraction_se"].values if "rebound_fraction_se" in r else np.full(r.sizes["xi"], np.nan)
    margin = r.rebound_fraction.values - float(r.attrs["rise_fraction"])
    return [True if m >= RESOLUTION * e else (False if -m > RESOLUTION * e else None) for m, e in zip(margin, se)]


def _repress_any(d):
    """Some early path is re-pressurised: True if one is, False if none is, else (or without paths) undecided."""
    r = d.get("repressurisation")
    if r is None:
        return None
    paths = _repress_paths(r)
    return True if True in paths else (False if paths and all(v is False for v in paths) else None)


def _repress_evidence(d):
    r = d.get("repressurisation")
    if r is None:
        return None
    out = dict(xi=r.xi.values, rebound_fraction=r.rebound_fraction.values, repressurised=_repress_paths(r),
               rise_fraction=r.attrs.get("rise_fraction"))
    if "rebound_fraction_se" in r:
        out.update(rebound_fraction_se=r.rebound_fraction_se.values,
                   criterion=f"re-pressurised: rebound above rise_fraction by {RESOLUTION} se (jackknife over "
                             "members; 0 for the deterministic continuum); not: below by as much; else undecided")
    return out


def claim_weak_no_pullback(cases: Cases) -> dict:
    st = "u_p/u* = 1: no pullback, a gradual decay of the front speed, no re-pressurisation at the piston."
    d = cases.ratio("md", 1.0, 0.95)
    if d is None:
        return _record("weak_no_pullback", st, None, reason="no MD case u_p/u* = 1, eps = 0.95")
    v = d["front_velocity"].dropna("time")
    n = v.sizes["time"]
    early, late = float(v.isel(time=slice(0, max(n // 4, 1))).mean()), float(v.isel(time=slice(-max(n // 4, 1), None)).mean())
    rep = _repress_any(d)
    checks = dict(no_pullback=_negated(d["pullback"]["occurred"]), no_stall=_negated(d["stall"]["stalled"]),
                  speed_decays=bool(late < early) if _finite(early, late) else None, no_repressurisation=_negated(rep))
    holds = _all_checks(checks)
    return _record("weak_no_pullback", st, holds, checks=checks, early_speed=early, late_speed=late,
                   **_front_summary(d), repressurisation=_repress_evidence(d))


def claim_intermediate_stall(cases: Cases) -> dict:
    st = "u_p/u* = 1.5: a stall of the front, with re-pressurisation."
    d = cases.ratio("md", 1.5, 0.95)
    if d is None:
        return _record("intermediate_stall", st, None, reason="no MD case u_p/u* = 1.5, eps = 0.95")
    rep = _repress_any(d)
    checks = dict(stall=d["stall"]["stalled"], repressurisation=rep)
    holds = _all_checks(checks)
    return _record("intermediate_stall", st, holds, checks=checks, **_front_summary(d),
                   repressurisation=_repress_evidence(d))


def claim_continuum_front_closer(cases: Cases) -> dict:
    st = "The continuum front does not get as far from the piston as the MD front."
    pairs = [dict(up=up, eps=eps, md_x_s_max=md["x_s_max"], cont_x_s_max=cont["x_s_max"],
                  holds=bool(cont["x_s_max"] < md["x_s_max"]) if _finite(cont["x_s_max"], md["x_s_max"]) else None)
             for up, eps, md, cont in cases.md_continuum_pairs()]
    holds = _all_checks(p["holds"] for p in pairs) if pairs else None
    return _record("continuum_front_closer", st, holds, cases=pairs, criterion="max over t of x_s, per case")


def _tau_by(cases: Cases, model: str, key: str, values, fixed: dict, part="all"):
    rows = []
    for v in values:
        d = cases.ratio(model, v, fixed["eps"]) if key == "up_over_ustar" else cases.get(model, fixed["up"], v)
        if d is not None and "relaxation" in d:
            rows.append({key: v, **tau_summary(d["relaxation"], part)})
    return rows


def _monotone(rows):
    tau = [r["tau_R"] for r in rows]
    if len(rows) < 2 or not np.all(np.isfinite(tau)):
        return None
    return bool(np.all(np.diff(tau) < 0))


def _tau_trend(cases: Cases, cid: str, statement: str, key: str, values, fixed: dict) -> dict:
    """τ_R (median of the well-posed paths) strictly decreasing along ``values`` of ``key``, MD and continuum."""
    per_model = {m: _tau_by(cases, m, key, values, fixed) for m in ("md", "cont1d")}
    # a model with fewer than two cases says nothing; one whose τ_R is undefined leaves it undecided
    verdicts = {m: _monotone(rows) for m, rows in per_model.items() if len(rows) >= 2}
    return _record(cid, statement, _all_checks(verdicts) if verdicts else None, verdicts=verdicts,
                   median_tau=per_model, criterion="median τ_R of well-posed paths strictly decreasing")


def claim_tau_vs_up(cases: Cases) -> dict:
    return _tau_trend(cases, "tau_decreases_with_up", "τ_R decreases with increasing u_p/u* (ε = 0.95).",
                      "up_over_ustar", [1.0, 1.5, 2.0], {"eps": 0.95})


def claim_tau_vs_eps(cases: Cases) -> dict:
    return _tau_trend(cases, "tau_decreases_with_lower_eps", "τ_R decreases with decreasing ε (u_p = 20).",
                      "eps", [0.95, 0.90, 0.80], {"up": 20.0})


def claim_tau_plateau(cases: Cases) -> dict:
    st = "τ_R tends to a constant at large ξ."
    rows = []
    for ds in cases.datasets:
        a = ds.attrs
        d = cases.get(str(a["model"]), float(a["up"]), float(a["eps"]))
        r = d.get("relaxation")
        if r is None:
            continue
        good = ~r.ill_posed.astype(bool)
        change = _late_trend(r.where(good, drop=True))
        if change is None:
            continue
        # the same with the paths whose window alone was too short (analysis.relaxation): the cut's effect
        reasons = r["reason"].values if "reason" in r else np.full(r.sizes["xi"], "")
        short = np.array([str(x) == relaxation.SHORT_WINDOW for x in reasons])
        with_short = _late_trend(r.where(good | xr.DataArray(short, dims="xi"), drop=True))
        rows.append(dict(case=f"{a['model']}_up{float(a['up']):g}_eps{float(a['eps']):g}",
                         relative_change=change, holds=bool(change <= PLATEAU_TOLERANCE),
                         relative_change_with_short_windows=with_short))
    holds = all(r["holds"] for r in rows) if rows else None
    return _record("tau_plateau", st, holds, cases=rows,
                   criterion=f"|linear trend| over the late half of the well-posed ξ ≤ {PLATEAU_TOLERANCE} of the "
                             "mean τ_R (relative_change_with_short_windows: with the paths whose window is "
                             "shorter than 2 early τ_R, for comparison)")


def _late_trend(good):
    """|slope| × ξ range / mean τ_R over the late half of the given paths; None below 3 paths."""
    late = good.isel(xi=slice(good.sizes["xi"] // 2, None))
    if late.sizes["xi"] < 3:
        return None
    slope, _ = np.polyfit(late.xi.values, late.tau_R.values, 1)
    return abs(slope) * float(late.xi.max() - late.xi.min()) / float(late.tau_R.mean())


def claim_continuum_tau_lower_early(cases: Cases) -> dict:
    st = "Continuum τ_R is lower than MD τ_R at early ξ."
    rows = []
    for up, eps, md, cont in cases.md_continuum_pairs():
        if "relaxation" not in md or "relaxation" not in cont:
            continue
        tm, tc = tau_summary(md["relaxation"], "early"), tau_summary(cont["relaxation"], "early")
        if np.isfinite(tm["tau_R"]) and np.isfinite(tc["tau_R"]):
            # (two MD realisations of the paper ensemble differ by about the fit error, so a difference
            # below a few of those is not a verdict: it flipped with the round-off of the cell size)
            error = math.hypot(tm["tau_R_se"], tc["tau_R_se"])
            difference = tm["tau_R"] - tc["tau_R"]
            resolved = abs(difference) > RESOLUTION * error
            rows.append(dict(up=up, eps=eps, md=tm, cont=tc, difference=difference,
                             error=error, holds=bool(difference > 0) if resolved else None))
    holds = _all_checks(r["holds"] for r in rows) if rows else None
    return _record("continuum_tau_lower_early", st, holds, cases=rows,
                   criterion=f"median τ_R of the earliest third of well-posed paths, MD - continuum beyond "
                             f"{RESOLUTION:g} combined standard errors (median fit errors of those paths); "
                             "within them a case does not decide")


def claim_lower_eps_earlier_pullback(cases: Cases) -> dict:
    st = "Lower ε: earlier pullback, closer to the piston."
    verdicts, rows = {}, {}
    for m in ("md", "cont1d"):
        r = []
        for eps in (0.95, 0.90, 0.80):
            d = cases.get(m, 20.0, eps)
            if d is not None:
                r.append(dict(eps=eps, **d["pullback"]))
        rows[m] = r
        if len(r) < 2:
            continue
        # a pullback missing at some ε refutes it; one too short to tell (None) leaves it undecided
        occurred = _all_checks(x["occurred"] for x in r)
        verdicts[m] = occurred if occurred is not True else bool(
            np.all(np.diff([x["t_start"] for x in r]) < 0) and np.all(np.diff([x["x_peak"] for x in r]) < 0))
    holds = _all_checks(verdicts) if verdicts else None
    return _record("lower_eps_earlier_pullback", st, holds, verdicts=verdicts, pullbacks=rows,
                   criterion="pullback start time and front position at the start both decrease with ε")


def claim_same_developed_speed(cases: Cases) -> dict:
    st = "All ε reach the same developed front speed (u_p = 20)."
    verdicts, rows = {}, {}
    for m in ("md", "cont1d"):
        r = [dict(eps=eps, **cases.get(m, 20.0, eps)["developed_speed"])
             for eps in (0.95, 0.90, 0.80) if cases.get(m, 20.0, eps) is not None]
        rows[m] = r
        if len(r) >= 2:
            s = np.array([x["speed"] for x in r])
            se = np.array([x["speed_se"] for x in r])
            if not _finite(*s, *se):  # a speed undefined: not decided
                verdicts[m] = None
                continue
            allowed = max(SPEED_TOLERANCE * abs(s.mean()), 3 * float(np.sqrt(2 * np.max(se) ** 2)))
            verdicts[m] = bool(s.max() - s.min() <= allowed)
    holds = _all_checks(verdicts) if verdicts else None
    return _record("same_developed_speed", st, holds, verdicts=verdicts, speeds=rows,
                   criterion=f"spread ≤ max({SPEED_TOLERANCE:.0%} of the mean, 3 √2 max se)")


def _onset(d, band=0):
    ins = d.get("instability")
    return None if ins is None else ins["onset"].get(band, np.nan)


def claim_instability_window(cases: Cases) -> dict:
    st = ("u_p = 20, ε = 0.95: the shock is planar up to t ≈ 1.5; density non-uniformities appear at the piston "
          "face between t = 1.5 and t = 2.7 and grow from there.")
    rows, verdicts = {}, {}
    for m in ("md", "cont2d"):
        d = cases.get(m, 20.0, 0.95)
        if d is None or d.get("instability") is None:
            continue
        series = d["instability"]["series"].sel(band=0)
        onset = _onset(d)
        late = series.where(series.time >= onset, drop=True) if np.isfinite(onset) else None
        grows = None if late is None or late.sizes["time"] < 2 else bool(float(late.isel(time=-1)) > float(late.isel(time=0)))
        ok = grows if np.isfinite(onset) and 1.5 - TIME_TOLERANCE <= onset <= 2.7 else False
        rows[m] = dict(onset=onset, grows=grows, measure=d["instability"]["measure"],
                       threshold=d["instability"]["threshold"], persist=d["instability"]["persist"])
        verdicts[m] = ok
    return _record("instability_window", st, _all_checks(verdicts) if verdicts else None, verdicts=verdicts, cases=rows,
                   criterion=f"onset (band [0, 1.5) λ1) in [1.5 - {TIME_TOLERANCE}, 2.7] and the measure larger at the end")


def claim_weak_stable(cases: Cases) -> dict:
    st = "u_p/u* ≤ 1 stays stable (no onset of transverse non-uniformity at the piston)."
    rows = {}
    for m in ("md", "cont2d"):
        d = cases.ratio(m, 1.0, 0.95)
        if d is not None and d.get("instability") is not None:
            rows[m] = dict(onset=d["instability"]["onset"], threshold=d["instability"]["threshold"])
    holds = all(all(not np.isfinite(t) for t in r["onset"].values()) for r in rows.values()) if rows else None
    return _record("weak_stable", st, holds, cases=rows, criterion="no onset in any band")


CLAIMS = (claim_strong_pullback, claim_weak_no_pullback, claim_intermediate_stall, claim_continuum_front_closer,
          claim_tau_vs_up, claim_tau_vs_eps, claim_tau_plateau, claim_continuum_tau_lower_early,
          claim_lower_eps_earlier_pullback, claim_same_developed_speed, claim_instability_window,
          claim_weak_stable)


def evaluate_claims(datasets: Iterable[xr.Dataset | dict] | Mapping[str, xr.Dataset | dict],
                    density_front: Iterable[xr.Dataset | dict] | None = None) -> list[dict]:
    """Every claim of SPEC section 6 as {id, statement, holds, evidence}.

    With ``density_front`` (the same cases diagnosed from the density criterion's front,
    analysis.diagnostics) each claim also gets ``holds_density_front`` and ``evidence_density_front``:
    its verdict there and the numbers behind it, the sensitivity check of SPEC section 5."""
    cases = datasets if isinstance(datasets, Cases) else Cases(datasets)
    out = [claim(cases) for claim in CLAIMS]
    if density_front is not None:
        other = density_front if isinstance(density_front, Cases) else Cases(density_front)
        for record, claim in zip(out, CLAIMS):
            again = claim(other)
            record["holds_density_front"] = again["holds"]
            record["evidence_density_front"] = again["evidence"]
    return out


def claims_markdown(claims: list[dict]) -> str:
    """A readable table of the verdicts with their evidence."""
    mark = {True: "holds", False: "does not hold", None: "not decided"}
    sensitivity = all("holds_density_front" in c for c in claims)
    head = "| id | statement | verdict |" + (" with the density front |" if sensitivity else "")
    lines = ["# Claims of the paper, evaluated from the data", "",
             head, "| --- | --- | --- |" + (" --- |" if sensitivity else "")]
    def verdict(holds, evidence):  # with the models' own verdicts where the claim has them
        by_model = evidence.get("verdicts") if isinstance(evidence, dict) else None
        if not by_model:
            return mark[holds]
        return mark[holds] + " (" + ", ".join(f"{m}: {mark[v]}" for m, v in by_model.items()) + ")"

    lines += [f"| {c['id']} | {c['statement']} | {verdict(c['holds'], c['evidence'])} |"
              + (f" {verdict(c['holds_density_front'], c['evidence_density_front'])} |" if sensitivity else "")
              for c in claims]
    if sensitivity:
        lines += ["", "The last column re-evaluates every claim with the shock front of the density "
                      "criterion (ρ/ρ1 ≥ 2, analysis.shock) in place of the temperature one: the sensitivity "
                      "check of SPEC section 5."]
    lines.append("")
    for c in claims:
        lines += [f"## {c['id']}: {mark[c['holds']]}", "", c["statement"], "", "```json",
                  json.dumps(c["evidence"], indent=1, ensure_ascii=False), "```", ""]
    return "\n".join(lines)


def write_claims(claims: list[dict], json_path: str | Path, md_path: str | Path | None = None,
                 provenance: dict | None = None) -> None:
    """claims.json as {"provenance": ..., "claims": [...]} and claims.md with the same provenance line."""
    write_text(json_path, json.dumps({"provenance": provenance or {}, "claims": claims}, indent=1, ensure_ascii=False))
    if md_path is not None:
        write_text(md_path, claims_markdown(claims) + manifest.markdown_footer(provenance))


def read_claims(json_path: str | Path) -> list[dict]:
    return json.loads(Path(json_path).read_text())["claims"]


"""Key numbers of the reproduction, with their uncertainties, from the diagnostics of every case:
pullback times and depth, stall, developed front speed, late-ξ τ_R, equilibrium-zone start,
instability onsets; plus the run parameters and the compute time. Feeds summary.json/.md and the
manuscript's numbers.tex.
"""
from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from . import manifest
from .diagnostics import tau_summary
from .products import flag


def tau_late(relax) -> dict:
    """τ_R over the late half of the well-posed paths: median, with the standard error of a median
    (1.2533 σ/√n). The paper reports a plateau there; whether τ_R is flat is the claim
    ``tau_plateau``'s to decide, not this number's."""
    late = tau_summary(relax, part="late")
    good = relax.where(~relax.ill_posed.astype(bool), drop=True)
    n = good.sizes.get("xi", 0)
    tail = good.tau_R.isel(xi=slice(n // 2, None)).values if n else np.array([])
    err = 1.2533 * np.std(tail, ddof=1) / np.sqrt(tail.size) if tail.size > 1 else np.nan
    return {"value": late["tau_R"], "error": float(err), "n_paths": int(late["n"])}


_flag = flag  # a verdict as JSON: None (undefined, also when read back as NaN) stays None


def case_summary(diag: dict) -> dict:
    pb, st, dev, eq = diag["pullback"], diag["stall"], diag["developed_speed"], diag["equilibrium"]
    out = {
        "model": diag["model"], "up": diag["up"], "eps": diag["eps"], "up_over_ustar": diag["up_over_ustar"],
        "front_max": {"value": diag["x_s_max"], "time": diag["t_x_s_max"]},
        "pullback": {"occurred": _flag(pb["occurred"]), "t_start": pb["t_start"], "t_end": pb["t_end"],
                     "depth": pb["drop"]},
        "stall": {"stalled": _flag(st["stalled"]), "t_start": st["t_start"], "t_end": st["t_end"]},
        "developed_speed": {"value": dev["speed"], "error": dev["speed_se"], "t_from": dev["t_from"],
                            "error_kind": dev.get("speed_se_kind", "fit")},
        "equilibrium_start": eq["t_start"],
    }
    if "relaxation" in diag:
        out["tau_late"] = tau_late(diag["relaxation"])
    if "instability" in diag:
        inst = diag["instability"]
        out["instability_onset"] = {f"{lo:g}-{hi:g}": inst["onset"][b]
                                    for b, (lo, hi) in zip(sorted(inst["onset"]), inst["bands"])}
        out["instability_measure"] = inst["measure"]
        out["instability_threshold"] = inst["threshold"]
    if "seed" in diag:  # continuum 2D: incoming RMS / seeded RMS, time mean and minimum over t > 0
        out["seed_reached"] = {k: diag["seed"][k] for k in ("seeded_rms", "reached", "reached_min")}
    return out


def compute_seconds(benchmark_files) -> float:
    """Total wall seconds of the engine jobs (each runs on one core), from Snakemake benchmark files."""
    total = 0.0
    for p in benchmark_files:
        with open(p) as f:
            rows = list(csv.DictReader(f, delimiter="\t"))
        total += sum(float(r["s"]) for r in rows)
    return total


def summarise(diagnostics: dict[str, dict], config: dict, benchmark_files=()) -> dict:
    """{"parameters", "compute", "cases": {name: case_summary}}; names like md_up20_eps0.95."""
    seconds = compute_seconds(benchmark_files)
    md = config["md"]
    return {
        "profile": config.get("profile"),
        "parameters": {"n": md["n"], "members": md["members"], "ly": md["ly"], "eta": config["gas"]["eta"],
                       "ustar": config["gas"]["ustar"], "strip_dx": md["dx"], "t_end": md["t_end"],
                       "cont1d_dx": config["continuum_1d"]["dx"], "cont2d_dx": config["continuum_2d"]["dx"]},
        "compute": {"engine_seconds": seconds, "engine_core_hours": seconds / 3600.0,
                    "engine_jobs": len(list(benchmark_files))},
        "cases": {name: case_summary(d) for name, d in sorted(diagnostics.items())},
    }


def _fmt(v, err=None):
    if v is None or (isinstance(v, float) and not np.isfinite(v)):
        return "n/a"
    return f"{v:.3g} ± {err:.2g}" if err is not None and np.isfinite(err) else f"{v:.3g}"


def summary_markdown(summary: dict) -> str:
    p, c = summary["parameters"], summary["compute"]
    lines = [f"# Key numbers ({summary['profile']} profile)", "",
             f"N = {p['n']}, {p['members']} members per case, L_y = {p['ly']} λ1, η1 = {p['eta']}, u* = {p['ustar']}; "
             f"continuum Δx = {p['cont1d_dx']} (1D), {p['cont2d_dx']} (2D). "
             f"Engine compute: {c['engine_core_hours']:.2f} core hours in {c['engine_jobs']} jobs.", "",
             "| case | pullback (t start – end, depth) | developed speed | late-ξ τ_R | equilibrium at piston | onset (bands) |",
             "| --- | --- | --- | --- | --- | --- |"]
    for name, s in summary["cases"].items():
        pb = s["pullback"]
        pull = (f"{_fmt(pb['t_start'])} – {_fmt(pb['t_end'])}, {_fmt(pb['depth'])} λ1" if pb["occurred"] else "none")
        tau = s.get("tau_late", {})
        # (an onset never reached is "none"; "–" a case without the 2D measure)
        onset = ", ".join(f"{b}: {_fmt(t) if t is not None and np.isfinite(t) else 'none'}"
                          for b, t in s.get("instability_onset", {}).items()) or "–"
        lines.append(f"| {name} | {pull} | {_fmt(s['developed_speed']['value'], s['developed_speed']['error'])} | "
                     f"{_fmt(tau.get('value'), tau.get('error'))} | {_fmt(s['equilibrium_start'])} | {onset} |")
    lines += ["", "Developed speed: slope of the front over the last third of the run; its error is the jackknife "
              "over members for MD, the least-squares error of the fit for the (deterministic) continuum."]
    return "\n".join(lines) + "\n" + manifest.markdown_footer(summary.get("provenance"))

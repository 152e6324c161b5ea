"""The resolution and solver study of the 2D continuum (SPEC section 9; profile ``resolution``, figure S2).

The study runs the 2D piston problem on grids Δx = 0.343, 0.172, 0.086, 0.039 λ1 with the default
solver for every case, the other Riemann solvers at the finest ``solver_grids`` grids for u_p =
``solver_up``, and ``len(seeds)`` perturbation seeds at the finest ``seed_grids`` grids (one seed,
the first, on the others), so that every onset there has a seed-to-seed uncertainty.

Per run (``run_summary``): the continuum instability measure of analysis.instability (the band RMS of
ρ/ρ̄ - 1 over its planar-window mean) per band, its onset per band (the level and persistence of the
instability claims, after the planar window's start), the earliest onset among the bands within
``NEAR_PISTON`` λ1 of the piston (diagnostics.onset_near_piston, the instability claims' onset), the seed that reached the front
(incoming RMS / seeded RMS, SPEC section 9) and, at each snapshot, the dominant transverse wavelength:
the wavelength of the strongest transverse cosine mode (reflective walls) of the x-mean density
over [0, 5) λ1.

Convergence (``convergence``): per case, the onset with the default solver at the two finest grids,
as the mean over seeds with its standard error (sample standard deviation / √n); the 2D continuum
converges when |onset(finest) - onset(next)| is below the uncertainty of that difference
(the two standard errors in quadrature) in every case. A seed without an onset makes that grid's
onset unknown (no verdict), unless no seed has one on either grid (the same outcome: converged) or
every seed has one on one grid and none on the other (not converged). Euler has no small-scale cut-off, so not converging is a legitimate
outcome: the 2D continuum then has no verdict in the instability claims (analysis.claims).
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import xarray as xr

from . import instability
from .config import case_tag
from .diagnostics import NEAR_PISTON, onset_near_piston
from .io import open_group, open_snapshots, provenance

WAVELENGTH_BAND = (0.0, 5.0)  # λ1: the x range whose mean density gives the dominant transverse wavelength
SEED_REACHED = 0.5         # the seed reaching the front must be at least this fraction of the seeded RMS


def grid_tag(dx: float) -> str:
    return f"dx{dx:g}"


def run_name(case: dict, dx: float, solver: str, seed: int) -> str:
    """File stem of one run of the study: up20_eps0.95_dx0.039_hybrid_s1."""
    return f"{case_tag(case['up'], case['eps'])}_{grid_tag(dx)}_{solver}_s{seed}"


def run_plan(study: dict) -> list[dict]:
    """Every run of the study: {name, case, up, eps, dx, solver, seed}, the default solver (the first of
    ``solvers``) first. Grids are ordered coarse to fine; the finest ones get the seeds and the solvers."""
    grids = sorted((float(g) for g in study["grids"]), reverse=True)
    seeded = set(grids[-int(study["seed_grids"]):])
    solver_grids = set(grids[-int(study["solver_grids"]):])
    plan = []
    for case in study["cases"]:
        for dx in grids:
            solvers = [study["solvers"][0]]
            if math.isclose(float(case["up"]), float(study["solver_up"])) and dx in solver_grids:
                solvers = list(study["solvers"])
            for solver in solvers:
                for seed in (study["seeds"] if dx in seeded else study["seeds"][:1]):
                    plan.append(dict(name=run_name(case, dx, solver, seed), case=case_tag(case["up"], case["eps"]),
                                     up=float(case["up"]), eps=float(case["eps"]), dx=dx, solver=solver, seed=int(seed)))
    return plan


def dominant_wavelength(density: xr.DataArray, band=WAVELENGTH_BAND, walls: str = "reflective") -> float:
    """Wavelength of the strongest transverse mode of the x-mean of ``density`` (x, y) over ``band``."""
    mean = instability.band_sum(density, [band], how="mean").isel(band=0)
    power = instability.transverse_spectrum(mean, walls=walls)
    return float(power["wavelength"].values[int(np.argmax(power.values))])


def run_summary(path: str | Path, bands, threshold: float = instability.THRESHOLD) -> xr.Dataset:
    """One run's measures (see the module docstring) as a Dataset: ``growth`` (time, band), ``onset``
    (band), ``dominant_wavelength`` (snapshot_time), ``seed_ratio`` (time), and attributes ``onset_near``,
    ``seed_reached`` (the time mean of ``seed_ratio`` over t > 0), ``seeded_rms`` and the run's parameters."""
    bands = [tuple(float(v) for v in b) for b in bands]
    prof = open_group(path, "profiles")
    attrs = provenance(path)
    growth = instability.rms_growth(prof["density_rms"], bands=bands, threshold=threshold)
    after = float(growth.attrs["planar_window"][0])
    onsets = {b: instability.onset_time(growth.sel(band=b), threshold=threshold, after=after) for b in range(len(bands))}
    near, _, band = onset_near_piston(dict(instability=dict(onset=onsets, bands=bands)))
    seeded = float(attrs["seeded_rms"])
    ratio = (prof["incoming_rms"] / seeded).rename("seed_ratio")
    snaps = open_snapshots(path)
    times = [float(s.attrs["time"]) for s in snaps]
    walls = str(attrs.get("walls", "reflective"))
    wl = [dominant_wavelength(s["density"], walls=walls) for s in snaps]
    out = xr.Dataset({"growth": growth.drop_vars([c for c in growth.coords if c not in ("time", "band")]),
                      "onset": ("band", [onsets[b] for b in range(len(bands))]),
                      "dominant_wavelength": ("snapshot_time", wl), "seed_ratio": ratio},
                     coords={"band_lo": ("band", [b[0] for b in bands]), "band_hi": ("band", [b[1] for b in bands]),
                             "snapshot_time": times})
    out.attrs = dict(onset_near=near, onset_band=-1 if band is None else band, seeded_rms=seeded,
                     seed_reached=float(ratio.where(ratio.time > 0).mean()), threshold=threshold,
                     dx=float(attrs["dx_cell"]), riemann=str(attrs["riemann"]), seed=int(attrs["seed"]),
                     up=float(attrs["up"]), eps=float(attrs["eps"]), perturb_mode=str(attrs["perturb_mode"]),
                     wall_seconds=float(attrs.get("wall_seconds", 0.0)))
    return out


def study(paths, plan: list[dict], bands, threshold: float = instability.THRESHOLD,
          wall_seconds=None) -> xr.Dataset:
    """The runs of ``plan`` (in its order, one path each) stacked on dim ``run`` with their labels;
    ``wall_seconds`` (one per run, e.g. from the workflow's benchmark files) in place of the runs' own."""
    parts = [run_summary(p, bands, threshold) for p in paths]
    runs = [r["name"] for r in plan]
    ds = xr.concat(parts, "run", join="outer", combine_attrs="drop")
    ds = ds.assign_coords(run=runs, case=("run", [r["case"] for r in plan]), dx=("run", [r["dx"] for r in plan]),
                          solver=("run", [r["solver"] for r in plan]), seed=("run", [r["seed"] for r in plan]))
    for key in ("onset_near", "seed_reached", "seeded_rms", "wall_seconds"):
        ds[key] = ("run", [float(p.attrs[key]) for p in parts])
    if wall_seconds is not None:
        ds["wall_seconds"] = ("run", [float(w) for w in wall_seconds])
    ds.attrs = dict(threshold=threshold, near_piston=NEAR_PISTON, perturb_mode=parts[0].attrs["perturb_mode"])
    return ds


def _mean_se(values) -> tuple[float, float, int]:
    v = np.asarray(values, float)
    if v.size == 0 or not np.isfinite(v).all():
        return float("nan"), float("nan"), int(v.size)
    se = float(np.std(v, ddof=1) / math.sqrt(v.size)) if v.size > 1 else float("nan")
    return float(v.mean()), se, int(v.size)


def convergence(ds: xr.Dataset, default_solver: str, grids=None) -> dict:
    """The convergence test of SPEC section 9 (module docstring): {converged, reason, cases}, between the
    two finest of ``grids`` (the study's; default: those of ``ds``)."""
    grids = sorted(float(v) for v in (grids if grids is not None else set(ds.dx.values.tolist())))
    rows, verdicts = [], []
    if len(grids) < 2:
        return dict(converged=None, reason="fewer than two grids", cases=[])
    fine, next_ = grids[0], grids[1]
    for case in dict.fromkeys(ds.case.values.tolist()):
        row = dict(case=case, grids=[fine, next_])
        for tag, dx in (("finest", fine), ("next", next_)):
            sel = ds.where((ds.case == case) & (ds.solver == default_solver) & np.isclose(ds.dx, dx), drop=True)
            m, se, n = _mean_se(sel["onset_near"].values)
            row[tag] = dict(dx=dx, onset=m, se=se, seeds=n, onsets=[float(v) for v in sel["onset_near"].values])
        a, b = row["finest"], row["next"]
        none_a, none_b = (not np.isfinite(g["onsets"]).any() for g in (a, b))
        if a["seeds"] == 0 or b["seeds"] == 0:
            row["converged"] = None
            row["why"] = f"no finished run on Δx = {fine if a['seeds'] == 0 else next_:g} λ1"
        elif none_a and none_b:
            row["converged"] = True
            row["why"] = "no onset in any seed on either grid"
        elif (none_a and np.isfinite(b["onset"])) or (none_b and np.isfinite(a["onset"])):
            row["converged"] = False
            row["why"] = f"an onset in every seed on one of Δx = {next_:g}, {fine:g} λ1 and in none on the other"
        elif not (np.isfinite(a["onset"]) and np.isfinite(b["onset"])):
            row["converged"] = None
            row["why"] = "an onset in some seeds only, on one of the two finest grids"
        elif not (np.isfinite(a["se"]) and np.isfinite(b["se"])):
            row["converged"] = None
            row["why"] = "fewer than two seeds: no seed-to-seed uncertainty"
        else:
            diff, err = a["onset"] - b["onset"], math.hypot(a["se"], b["se"])
            row.update(difference=diff, uncertainty=err, converged=bool(abs(diff) < err))
            row["why"] = (f"the onset changes by {diff:+.3f} between Δx = {next_:g} and {fine:g} λ1, "
                          f"{'less' if abs(diff) < err else 'more'} than its seed-to-seed uncertainty {err:.3f}")
        rows.append(row)
        verdicts.append(row["converged"])
    if any(v is False for v in verdicts):
        converged = False
    elif verdicts and all(v is True for v in verdicts):
        converged = True
    else:
        converged = None
    reason = "; ".join(f"{r['case']}: {r['why']}" for r in rows)
    return dict(converged=converged, reason=reason, cases=rows, default_solver=default_solver,
                criterion="|onset(finest) - onset(next)| < the two seed-to-seed standard errors in quadrature, "
                          "every case (default solver; onset: the earliest among the bands within "
                          f"{NEAR_PISTON:g} λ1 of the piston)")


def seed_summary(ds: xr.Dataset) -> list[dict]:
    """Per case and grid (default solver, first seed): the seed that reached the front over the seeded RMS."""
    rows = []
    for r in range(ds.sizes["run"]):
        rows.append(dict(run=str(ds.run.values[r]), seeded_rms=float(ds.seeded_rms[r]),
                         reached=float(ds.seed_reached[r]), wall_seconds=float(ds.wall_seconds[r])))
    return rows


def convergence_markdown(result: dict, seeds: list[dict]) -> str:
    mark = {True: "converges", False: "does not converge", None: "not decided"}
    lines = ["# Resolution and solver study of the 2D continuum (SPEC section 9)", "",
             f"**Onset convergence: {mark[result['converged']]}.** {result['reason']}.", "",
             f"Criterion: {result.get('criterion', '')}.", "",
             "| case | Δx | onsets (seeds) | mean ± se |", "| --- | --- | --- | --- |"]
    for row in result["cases"]:
        for tag in ("next", "finest"):
            g = row[tag]
            lines.append(f"| {row['case']} | {g['dx']:g} | {', '.join(f'{t:.2f}' for t in g['onsets'])} | "
                         f"{g['onset']:.3f} ± {g['se']:.3f} |")
    lines += ["", "Seed reaching the front (time mean of the incoming RMS over the seeded RMS, SPEC section 9; "
              f"required ≥ {SEED_REACHED:g}) and wall time per run:", "", "| run | seeded RMS | reached | wall s |",
              "| --- | --- | --- | --- |"]
    lines += [f"| {s['run']} | {s['seeded_rms']:.4f} | {s['reached']:.3f} | {s['wall_seconds']:.1f} |" for s in seeds]
    return "\n".join(lines) + "\n"


def read_convergence(path: str | Path | None) -> dict | None:
    """A study's convergence.json, or None when there is none (the study not run)."""
    if path is None or not Path(path).is_file():
        return None
    return json.loads(Path(path).read_text())

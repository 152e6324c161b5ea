"""The figures of SPEC section 6, each declared once: its name, the workflow files it is drawn from, how its
draw function (analysis/figures.py) is called on them, and its caption. rules/figures.smk builds the figure
rules' inputs from it, workflow/scripts/figure.py draws through it, the manuscript's captions and the tests'
list of figures come from it.

To add a figure: write its draw function in figures.py and append one `Figure` to FIGURES.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

from . import characteristics, closures, figures, io


@dataclass(frozen=True)
class Cases:
    """The workflow's case names and path helpers (rules/common.smk, rules/figures.smk) the inputs are built from.

    main: the paper's main case (u_p = 20, ε = 0.95); up_series: the MD cases at ε = 0.95 by u_p;
    eps_series: the MD cases at u_p = 20 by ε; md_cases, cont2d_cases: every case of those models;
    study, study_runs: the 2D continuum's resolution study (rules/resolution.smk), if the profile has one.
    diag(name) -> [json, nc] of a diagnose product; reduced(name) -> its reduced fields;
    families(name, kind) -> its characteristic families; run(path) -> an engine run below runs/.
    """
    main: str
    up_series: list[str]
    eps_series: list[str]
    md_cases: list[str]
    cont2d_cases: list[str]
    diag: Callable[[str], list[str]]
    reduced: Callable[[str], str]
    families: Callable[..., str]
    run: Callable[[str], str]
    # The resolution study's products (study.nc, convergence.json) and the runs whose snapshots figure S2
    # shows; empty where the profile has no study (the figure is then not drawn).
    study: tuple = ()
    study_runs: tuple = ()


@dataclass(frozen=True)
class Figure:
    """One figure. inputs(cases) -> {"reduced", "diagnostics", "families", "runs": [paths]} (the keys it uses);
    draw(loaded, params) -> (matplotlib Figure, Dataset of the data drawn), where `loaded` holds the same keys
    opened (figure.py: reduced fields and families as Datasets, diagnostics as dicts, one per [json, nc] pair,
    runs as paths) and `params` = {"style", "ly", "gas"}; caption: a template formatted with the run's
    parameters (analysis.manuscript.figure_captions)."""
    name: str
    inputs: Callable[[Cases], dict[str, list[str]]]
    draw: Callable[[dict, dict], tuple]
    caption: str


def _diags(c: Cases, names) -> list[str]:
    return sum((c.diag(n) for n in names), [])


def _md_then_continuum(c: Cases, names) -> dict[str, list[str]]:
    """The diagnostics of the MD cases `names`, then those of the continuum 1D cases of the same names."""
    return dict(diagnostics=_diags(c, (f"{m}_{n}" for m in ("md", "cont1d") for n in names)))


def _md_and_continuum(draw):
    """A draw(md_diags, cont_diags) called on diagnostics listed as by `_md_then_continuum`."""
    def adaptor(x: dict, p: dict):
        half = len(x["diagnostics"]) // 2
        return draw(x["diagnostics"][:half], x["diagnostics"][half:], style_name=p["style"])
    return adaptor


def _fig4(x: dict, p: dict):
    md_run, cont_run = x["runs"]
    n1 = closures.number_density(float(p["gas"]["eta"]))
    return figures.fig4_morphology(io.open_snapshots(md_run), io.open_snapshots(cont_run), p["ly"], n1=n1,
                                   style_name=p["style"])


def _fig8(x: dict, p: dict):
    diags = x["diagnostics"]
    return figures.fig8_instability([d for d in diags if d["model"] == "md"], [d for d in diags if d["model"] != "md"],
                                    style_name=p["style"])


def _figS1(x: dict, p: dict):
    eos, paper = x["families"]
    shift = {k: float(characteristics.family_shift(eos[k], paper[k]).max()) for k in ("c_plus", "c_minus")}
    return figures.figS1_sound_speed_characteristics(x["reduced"][0], x["diagnostics"][0], eos, paper, shift,
                                                     style_name=p["style"])


MODELS_1D = ("md", "cont1d", "cont1d_ns")  # MD, Euler and Navier-Stokes 1D: the order of figure 9's inputs


def _fig9_inputs(c: Cases) -> dict[str, list[str]]:
    return dict(diagnostics=_diags(c, (f"{m}_{n}" for n in [*c.up_series, *c.eps_series] for m in MODELS_1D)))


def _fig9(x: dict, p: dict):
    d = x["diagnostics"]
    triples = [tuple(d[i:i + len(MODELS_1D)]) for i in range(0, len(d), len(MODELS_1D))]
    # (the u_p series runs up to the main case u_p = 20, ε = 0.95, with which the ε series starts again)
    n_up = next((i + 1 for i, t in enumerate(triples) if math.isclose(float(t[0]["up"]), 20.0)), len(triples))
    return figures.fig9_navier_stokes(triples[:n_up], triples[n_up:], style_name=p["style"])


def _figS2(x: dict, p: dict):
    study, convergence = x["study"]
    snaps = []
    for path in x["runs"]:
        a = io.provenance(path)
        snaps.append((f"Δx = {float(a['dx_cell']):.3g}, {a['riemann']}", io.open_snapshots(path)))
    return figures.figS2_resolution(study, convergence, snaps, style_name=p["style"])


def _study_inputs(c: Cases) -> dict[str, list[str]]:
    return dict(study=list(c.study), runs=list(c.study_runs)) if c.study else {}


# Captions written from the paper's, with the run's own parameters; figure 8 and S1 go beyond the paper.
FIGURES = (
    Figure(
        "fig1_developed_structures",
        lambda c: dict(reduced=[c.reduced(f"inelastic1d_{c.main}"), c.reduced(f"cont1d_{c.main}")],
                       diagnostics=c.diag(f"inelastic1d_{c.main}") + c.diag(f"cont1d_{c.main}")),
        lambda x, p: figures.fig1_developed_structures(*x["reduced"], *x["diagnostics"], style_name=p["style"]),
        "Developed shock structures for media governed by purely inelastic ($u^*=0$, collisions elastic above "
        "$\\eta = {eta_elastic}$) and viscoelastic ($u^*={ustar}$) collisions, continuum 1D, $u_p={up}$, "
        "$\\varepsilon={eps}$: temperature on the $x$--$t$ plane with the shock front $x_s$ (green, dashed; top) "
        "and the profiles at the last time (bottom). "
        "(The paper's figure 1 is a sketch; this one is drawn from runs.)"),
    Figure(
        "fig2_xt_temperature",
        lambda c: dict(reduced=[c.reduced(f"md_{c.main}"), c.reduced(f"cont1d_{c.main}")],
                       diagnostics=c.diag(f"md_{c.main}") + c.diag(f"cont1d_{c.main}"),
                       families=[c.families(f"md_{c.main}"), c.families(f"cont1d_{c.main}")]),
        lambda x, p: figures.fig2_xt_temperature(*x["reduced"], *x["diagnostics"], *x["families"],
                                                 style_name=p["style"]),
        "Evolution of temperature on an $x$ vs.~$t$ plane, in the piston frame of reference, comparing MD (left, "
        "{members} members of $N={n}$) and continuum (right, $\\Delta x={dx1}\\,\\lambda_1$) models for $u_p={up}$, "
        "$u^*={ustar}$ and $\\varepsilon={eps}$. Also shown are select particle paths (white), forward (black) and "
        "backward (light blue) running characteristics ({sound_speed} sound speed), and the shock front $x_s$ (green, "
        "dashed: the largest $x$ where $T$ is half way from $T_1$ to its peak). The forward characteristics end where "
        "they reach $x_s$, which in MD lies behind the foot of the temperature rise, a front several mean free "
        "paths wide; with the paper's printed sound speed, $\\sqrt{{2}}$ faster in the dilute limit, they would reach "
        "it sooner (figure S1)."),
    Figure(
        "fig3_xt_density_pressure",
        lambda c: dict(reduced=[c.reduced(f"md_{c.main}")], diagnostics=c.diag(f"md_{c.main}"),
                       families=[c.families(f"md_{c.main}")]),
        lambda x, p: figures.fig3_xt_density_pressure(x["reduced"][0], x["diagnostics"][0], x["families"][0],
                                                      style_name=p["style"]),
        "Evolution of density and measured pressure (kinetic plus collisional) on an $x$ vs.~$t$ plane, in the piston "
        "frame of reference, from the MD model, for $u_p={up}$, $u^*={ustar}$ and $\\varepsilon={eps}$. Also shown "
        "are select particle paths (white), forward (black) and backward (light blue) running characteristics, and "
        "the shock front $x_s$ (green, dashed)."),
    Figure(
        "fig4_morphology",
        lambda c: dict(runs=[c.run(f"md/{c.main}/member0.h5"), c.run(f"cont2d/{c.main}.h5")]),
        _fig4,
        "Comparison of the evolution of shock morphology from MD (top, one member) and continuum 2D (bottom, "
        "$\\Delta x={dx2}\\,\\lambda_1$, density perturbations of standard deviation {perturb}) models for "
        "$u_p={up}$, $u^*={ustar}$ and $\\varepsilon={eps}$, within $10\\,\\lambda_1$ of the piston. MD: the local "
        "density $\\rho/\\rho_1$ of the disks in $0.25\\,\\lambda_1$ bins (a linear scale, on which the clusters of "
        "the dense layer show); continuum: $\\rho/\\langle\\rho\\rangle_y$, the density relative to its mean across "
        "the strip, so that a transverse structure of a few per cent shows."),
    Figure(
        "fig5_xt_up_ratio",
        lambda c: dict(reduced=[c.reduced(f"md_{n}") for n in c.up_series],
                       diagnostics=_diags(c, (f"md_{n}" for n in c.up_series)),
                       families=[c.families(f"md_{n}") for n in c.up_series]),
        lambda x, p: figures.fig5_xt_up_ratio(list(zip(x["reduced"], x["diagnostics"], x["families"])),
                                              style_name=p["style"]),
        "Comparison of the shock evolution for temperature (top) and pressure (bottom) obtained from MD for varying "
        "$u_p/u^*$, with $u^*={ustar}$, $\\varepsilon=0.95$ and $\\eta_1={eta}$. Selected particle paths (white) and "
        "forward running characteristics (black) are shown, where $\\xi=x(t=0)$. Temperature on a log scale with one "
        "colour range for the three panels; pressure over the piston's ram pressure $\\rho_1 u_p^2$, which scales out "
        "$u_p$, on one linear scale for the three panels (so that a re-pressurisation of 10--25\\,\\% shows)."),
    Figure(
        "fig6_relaxation_up_ratio",
        lambda c: _md_then_continuum(c, c.up_series),
        _md_and_continuum(figures.fig6_relaxation_up_ratio),
        "Relaxation time scales $\\tau_R$ obtained for each shocked particle path, where $\\xi=x(t=0)$, for varying "
        "$u_p/u^*$ and $\\varepsilon=0.95$: MD (points, standard errors of the fit) and continuum (lines). Crosses: "
        "paths left out (ill-posed fits, or windows shorter than twice the early $\\tau_R$), at their fitted value; "
        "squares: fits whose asymptote sits at its bound $B=0$."),
    Figure(
        "fig7_front_relaxation_eps",
        lambda c: _md_then_continuum(c, c.eps_series),
        _md_and_continuum(figures.fig7_front_relaxation_eps),
        "Evolution of the shock front (left) for varying $\\varepsilon$, with $u^*={ustar}$ and $u_p={up}$, MD "
        "(solid) and continuum (dashed), along with relaxation time scales $\\tau_R$ obtained for each shocked "
        "particle path (right), where $\\xi=x(t=0)$; crosses and squares as in figure 6."),
    Figure(
        "fig8_instability",
        lambda c: dict(diagnostics=_diags(c, (f"md_{n}" for n in c.md_cases)) +
                       _diags(c, (f"cont2d_{n}" for n in c.cont2d_cases))),
        _fig8,
        "Instability measure near the piston face versus time for every case (beyond the paper, which shows the "
        "instability in pictures only): MD ratio of the mean power of long (wavelength $\\geq 4\\,\\lambda_1$) to "
        "short transverse density modes, pooled over the members with its jackknife standard error (left), and "
        "the growth of the transverse density RMS of the continuum 2D runs (right), in bands of distance from the "
        "piston (the last band, $[0, 5)\\,\\lambda_1$, is the growth test of the claims). The continuum measure is "
        "drawn from the start of its normalisation window ($t > 0.25$; before it, the seed's first compression at "
        "the piston). Dotted lines: onset times; dashed: the onset level of each measure."),
    Figure(
        "figS1_sound_speed_characteristics",
        lambda c: dict(reduced=[c.reduced(f"md_{c.main}")], diagnostics=c.diag(f"md_{c.main}"),
                       families=[c.families(f"md_{c.main}", "eos"), c.families(f"md_{c.main}", "paper")]),
        _figS1,
        "Forward and backward characteristics of the MD case $u_p={up}$, $\\varepsilon={eps}$ with the sound "
        "speed consistent with the equation of state (solid) and with the paper's printed formula (dashed), which "
        "is $\\sqrt{{2}}$ faster in the dilute limit."),
    Figure(
        "fig9_navier_stokes",
        _fig9_inputs,
        _fig9,
        "The Navier--Stokes continuum model (Enskog shear and bulk viscosity and heat conduction of elastic hard "
        "disks, beyond the paper) against the Euler continuum and MD, all 1D continuum runs at "
        "$\\Delta x={dx1}\\,\\lambda_1$: the shock front $x_s(t)$ (left) and the relaxation times $\\tau_R(\\xi)$ "
        "(right) for varying $u_p/u^*$ at $\\varepsilon=0.95$ (top) and for varying $\\varepsilon$ at $u_p={up}$ "
        "(bottom). MD solid (its $\\tau_R$ as points with fit errors), Euler dashed, Navier--Stokes dotted; "
        "crosses and squares as in figure 6."),
    Figure(
        "figS2_resolution",
        _study_inputs,
        _figS2,
        "Resolution and solver study of the continuum 2D model (beyond the paper): the growth of the transverse "
        "density RMS against time in the bands nearest the piston for every grid and seed (top), the onset against "
        "the cell size per Riemann solver with its seed-to-seed standard error, the dominant transverse wavelength "
        "within $5\\,\\lambda_1$ of the piston, and the seed reaching the front (middle), and the density relative "
        "to its mean across the strip near the piston at $t = 2.7$ and $3.9$ (bottom). The continuum model enters "
        "the instability claims only if its onset changes by less than its seed-to-seed uncertainty between the "
        "two finest grids."),
)

BY_NAME = {f.name: f for f in FIGURES}
NAMES = [f.name for f in FIGURES]
if len(BY_NAME) != len(FIGURES):
    raise ValueError(f"figure_registry: a figure name is declared twice in {NAMES}")

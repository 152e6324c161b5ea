"""Draw one figure of SPEC section 6 from its inputs (rules/figures.smk) at screen or manuscript size."""
import sys
from pathlib import Path

import xarray as xr

from analysis import characteristics, closures, ensemble, figures, io, manifest, products

sm = snakemake  # noqa: F821 (injected by Snakemake)
sys.stderr = open(sm.log[0], "w")
name, style = sm.wildcards.figure, sm.params.style
config_gas = sm.config["gas"]
# (every figure keeps the paper's t <= 6 window, whatever the runs' length)
reduced = [figures.paper_window(ensemble.open_reduced(p)) for p in sm.input.get("reduced", [])]
diags = [figures.paper_window(products.load_diagnostics(Path(p).with_suffix("")))
         for p in sm.input.get("diagnostics", [])[::2]]
fams = [figures.paper_window(io.open_netcdf(p)) for p in sm.input.get("families", [])]


def md_and_continuum(diags):
    """Split diagnostics listed as all-MD then all-continuum into pairs (md, continuum)."""
    half = len(diags) // 2
    return diags[:half], diags[half:]


if name == "fig1_developed_structures":
    fig, data = figures.fig1_developed_structures(*reduced, *diags, style_name=style)
elif name == "fig2_xt_temperature":
    fig, data = figures.fig2_xt_temperature(*reduced, *diags, *fams, style_name=style)
elif name == "fig3_xt_density_pressure":
    fig, data = figures.fig3_xt_density_pressure(reduced[0], diags[0], fams[0], style_name=style)
elif name == "fig4_morphology":
    md_run, cont_run = sm.input.runs
    n1 = closures.number_density(float(config_gas["eta"]))
    fig, data = figures.fig4_morphology(io.open_snapshots(md_run), io.open_snapshots(cont_run), sm.params.ly, n1=n1,
                                        style_name=style)
elif name == "fig5_xt_up_ratio":
    fig, data = figures.fig5_xt_up_ratio(list(zip(reduced, diags, fams)), style_name=style)
elif name == "fig6_relaxation_up_ratio":
    fig, data = figures.fig6_relaxation_up_ratio(*md_and_continuum(diags), style_name=style)
elif name == "fig7_front_relaxation_eps":
    fig, data = figures.fig7_front_relaxation_eps(*md_and_continuum(diags), style_name=style)
elif name == "fig8_instability":
    md = diags[:len(reduced)]
    for d, r in zip(md, reduced):
        d["instability_se"] = r.get("instability_ratio_se")
    fig, data = figures.fig8_instability(md, diags[len(reduced):], style_name=style)
elif name == "figS1_sound_speed_characteristics":
    eos, paper = fams
    shift = {k: float(characteristics.family_shift(eos[k], paper[k]).max()) for k in ("c_plus", "c_minus")}
    fig, data = figures.figS1_sound_speed_characteristics(reduced[0], diags[0], eos, paper, shift, style_name=style)
else:
    raise SystemExit(f"figure.py: unknown figure {name}")

# The drawn data say where they came from (and not, through a copied run's attributes, one run's statistics).
data.attrs = {**{k: v for k, v in data.attrs.items() if k.startswith("max_shift_")},
              **manifest.stamp(sm.input, sm.config, "workflow/scripts/figure.py"), "figure": name}
if style == "manuscript":
    figures.save(fig, Path(sm.output.pdf).with_suffix(""), None, formats=("pdf",))
else:
    figures.save(fig, Path(sm.output.png).with_suffix(""), data)

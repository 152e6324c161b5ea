"""Draw one figure of SPEC section 6 from its inputs (rules/figures.smk) at screen or manuscript size, through
its entry in analysis/figure_registry.py."""
import json
import sys
from pathlib import Path

from analysis import ensemble, figure_registry, figures, io, manifest, products

sm = snakemake  # noqa: F821 (injected by Snakemake)
sys.stderr = open(sm.log[0], "w")
name, style = sm.wildcards.figure, sm.params.style
# (every figure keeps the paper's t <= 6 window, whatever the runs' length)
loaded = dict(
    reduced=[figures.paper_window(ensemble.open_reduced(p)) for p in sm.input.get("reduced", [])],
    diagnostics=[figures.paper_window(products.load_diagnostics(Path(p).with_suffix("")))
                 for p in sm.input.get("diagnostics", [])[::2]],
    families=[figures.paper_window(io.open_netcdf(p)) for p in sm.input.get("families", [])],
    runs=list(sm.input.get("runs", [])),
    study=[io.open_netcdf(p) if p.endswith(".nc") else json.loads(Path(p).read_text()) for p in sm.input.get("study", [])],
    map=[io.open_netcdf(p) for p in sm.input.get("map", [])])
if name not in figure_registry.BY_NAME:
    raise SystemExit(f"figure.py: unknown figure {name}")
fig, data = figure_registry.BY_NAME[name].draw(loaded, dict(style=style, ly=sm.params.ly, gas=sm.config["gas"]))

# The drawn data say where they came from (and not, through a copied run's attributes, one run's statistics).
data.attrs = {**{k: v for k, v in data.attrs.items() if k.startswith("max_shift_")},
              **manifest.stamp(sm.input, sm.config, "workflow/scripts/figure.py"), "figure": name}
if style == "manuscript":
    figures.save(fig, Path(sm.output.pdf).with_suffix(""), None, formats=("pdf",))
else:
    figures.save(fig, Path(sm.output.png).with_suffix(""), data)

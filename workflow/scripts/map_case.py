"""The map's measure of one case (analysis.instability_map) from its members' 2D fields and its diagnostics."""
import sys
from pathlib import Path

import xarray as xr

from analysis import config, instability_map, io, manifest, products, records

sm = snakemake  # noqa: F821 (injected by Snakemake)
sys.stderr = open(sm.log[0], "w")
case = sm.params.case
bands = [tuple(b) for b in sm.params.bands]
spectra = []
for path in sm.input.runs:
    field = io.open_group(path, "field2d")
    spectra.append(instability_map.band_spectra(field["count"].astype(float), bands=bands,
                                                walls=str(field.attrs.get("walls", "reflective")),
                                                ly=float(field.attrs["ly"])))
spectra = xr.concat(spectra, dim="member")
diag = products.load_diagnostics(Path(sm.input.diagnostics[0]).with_suffix(""))
out = instability_map.case_map(spectra, diag, t_end=float(case["t_end"]), stability_until=float(sm.params.stability_until),
                               long_band=tuple(sm.params.long_band), threshold=float(sm.params.threshold),
                               common_delay=float(sm.params.common_delay))
out.pop("series")
lx = config.box_length(int(case["n"]), float(case["ly"]), float(sm.config["gas"]["eta"]))
out.update(model="md", up=float(case["up"]), eps=float(case["eps"]), ustar=float(diag["ustar"]),
           up_over_ustar=float(case["ratio"]), map_set=sm.wildcards.mapset, ly=float(case["ly"]), n=int(case["n"]),
           t_end=float(case["t_end"]), lx=lx,
           # SPEC section 8's rule checked on the data: the front's furthest reach plus the piston's travel
           # against the far wall (at least 5 λ1 to spare)
           far_wall_margin=lx - (out["x_s_max"] + float(case["up"]) * float(case["t_end"])))
products.save_diagnostics(records.MapCase(**out), Path(sm.output.json).with_suffix(""),
                          provenance=manifest.stamp(sm.input, sm.config, "workflow/scripts/map_case.py"))

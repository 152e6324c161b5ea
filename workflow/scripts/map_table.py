"""map.nc, map.md and the map's claims (map_claims.json, .md) from every map case (rules/map.smk)."""
import sys
from pathlib import Path

from analysis import claims, instability_map, io, manifest, products, records

sm = snakemake  # noqa: F821 (injected by Snakemake)
sys.stderr = open(sm.log[0], "w")
diags = products.load_case_diagnostics(sm.input.diagnostics)
mapped = {s.name: products.load_diagnostics(s, kind=records.MapCase)
          for s in sorted({Path(p).with_suffix("") for p in sm.input.cases})}
records = [instability_map.case_record(diags[name], mapped[name]) for name in mapped]
provenance = manifest.stamp([*sm.input.cases, *sm.input.diagnostics], sm.config, "workflow/scripts/map_table.py")
ds = instability_map.map_dataset(records)
ds.attrs.update(provenance)
io.write_netcdf(ds, sm.output.nc)
verdicts = claims.evaluate_map_claims(records)
claims.write_claims(verdicts, sm.output.claims, sm.output.claims_md, provenance=provenance)
io.write_text(sm.output.md, instability_map.map_markdown(ds) + "\n" + "\n".join(
    ["## Claims", ""] + [f"- `{c['id']}`: {claims.MARK[c['holds']]} (robustness: "
                         + "; ".join(f"{r['criterion']} → {claims.MARK[r['holds']]}" for r in c["robustness"]) + ")"
                         for c in verdicts]) + "\n" + manifest.markdown_footer(provenance))

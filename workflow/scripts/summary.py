"""Key numbers (pullback, developed speeds, late-ξ τ_R, onsets, compute time) with uncertainties."""
import json

from analysis import manifest, products, summary
from analysis.io import write_text

sm = snakemake  # noqa: F821 (injected by Snakemake)
result = summary.summarise(products.load_case_diagnostics(sm.input.diagnostics), sm.config, sm.input.benchmarks)
result["provenance"] = manifest.stamp(sm.input, sm.config, "workflow/scripts/summary.py")
write_text(sm.output.json, json.dumps(products.plain(result), indent=1))
write_text(sm.output.md, summary.summary_markdown(result))

"""Key numbers (pullback, developed speeds, τ_R plateaus, onsets, compute time) with uncertainties."""
import json
from pathlib import Path

from analysis import manifest, products, summary

sm = snakemake  # noqa: F821 (injected by Snakemake)
stems = sorted({Path(p).with_suffix("") for p in sm.input.diagnostics})
result = summary.summarise({s.name: products.load_diagnostics(s) for s in stems}, sm.config, sm.input.benchmarks)
result["provenance"] = manifest.stamp(sm.input, sm.config, "workflow/scripts/summary.py")
Path(sm.output.json).write_text(json.dumps(products.plain(result), indent=1))
Path(sm.output.md).write_text(summary.summary_markdown(result))

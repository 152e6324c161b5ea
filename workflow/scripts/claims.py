"""The claims of SPEC section 6, evaluated from the diagnostics of every case."""
from pathlib import Path

from analysis import claims, manifest, products

sm = snakemake  # noqa: F821 (injected by Snakemake)
stems = sorted({Path(p).with_suffix("") for p in sm.input.diagnostics})
verdicts = claims.evaluate_claims([products.load_diagnostics(s) for s in stems])
claims.write_claims(verdicts, sm.output.json, sm.output.md,
                    provenance=manifest.stamp(sm.input.diagnostics, sm.config, "workflow/scripts/claims.py"))

"""The resolution study of the 2D continuum (rules/resolution.smk, SPEC section 9): every run's measures
in one file, and the convergence verdict of its onset (JSON for the claims, Markdown for people)."""
import csv
import json
import sys

from analysis import io, manifest, products, resolution

sm = snakemake  # noqa: F821 (injected by Snakemake)
sys.stderr = open(sm.log[0], "w")


def wall_seconds(tsv):
    """The wall time of a job from its Snakemake benchmark file (column s)."""
    with open(tsv) as f:
        return float(next(csv.DictReader(f, delimiter="\t"))["s"])


ds = resolution.study(sm.input.runs, sm.params.plan, sm.params.bands, float(sm.params.threshold),
                      wall_seconds=[wall_seconds(p) for p in sm.input.benchmarks])
result = resolution.convergence(ds, sm.params.default_solver, sm.params.grids)
stamp = manifest.stamp(sm.input.runs, sm.config, "workflow/scripts/resolution.py")
ds.attrs.update(stamp, converged=str(result["converged"]), reason=result["reason"])
io.write_netcdf(ds, sm.output.study)
io.write_text(sm.output.json, json.dumps({"provenance": stamp, **products.plain(result),
                                          "runs": resolution.seed_summary(ds)}, indent=1, ensure_ascii=False))
io.write_text(sm.output.md, resolution.convergence_markdown(result, resolution.seed_summary(ds))
              + manifest.markdown_footer(stamp))

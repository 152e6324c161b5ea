"""Reduce the runs of one case (MD members, or one continuum run) into results/<profile>/reduced/."""
import sys

from analysis import ensemble, manifest

sm = snakemake  # noqa: F821 (injected by Snakemake)
sys.stderr = open(sm.log[0], "w")
bands = [tuple(b) for b in sm.params.bands]
# (the MD onset level is at least the no-structure ratio's 99.9 % quantile for the member count)
level = float(sm.params.threshold)
try:
    if sm.wildcards.model.startswith("md"):  # (md, md_confirmation: MD ensembles)
        reduced = ensemble.reduce_md(sm.input.runs, bands=bands, threshold=level, case=sm.wildcards.case,
                                     seeds=sm.params.seeds)
    else:
        reduced = ensemble.reduce_continuum(sm.input.runs[0], bands=bands, threshold=level)
except ensemble.MemberError as e:  # (one line naming the file, in the log and on the terminal)
    for stream in (sys.stderr, sys.__stderr__):
        print(f"reduce: {e}", file=stream, flush=True)
    sys.exit(1)
# (a confirmation ensemble is MD like the main one; its files and claims keep them apart)
reduced.attrs["model"] = "md" if sm.wildcards.model.startswith("md") else sm.wildcards.model
reduced.attrs["ensemble"] = sm.wildcards.model
reduced.attrs.update(manifest.stamp(sm.input.runs, sm.config, "workflow/scripts/reduce.py"))
ensemble.write_reduced(reduced, sm.output[0])

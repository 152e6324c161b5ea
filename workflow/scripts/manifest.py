"""Provenance manifest: git commit, configuration, packages, checksums of every artifact and raw run."""
import json

from analysis import manifest
from analysis.io import write_text

sm = snakemake  # noqa: F821 (injected by Snakemake)
record = manifest.manifest(sm.input.artifacts, sm.input.runs, sm.config, sm.config["profile"])
write_text(sm.output[0], json.dumps(record, indent=1))

"""Provenance manifest: git commit, configuration, packages, checksums of every artifact and raw run."""
import json

from analysis import manifest
from analysis.io import temporary_path

sm = snakemake  # noqa: F821 (injected by Snakemake)
record = manifest.manifest(sm.input.artifacts, sm.input.runs, sm.config, sm.config["profile"])
tmp = temporary_path(sm.output[0])
tmp.write_text(json.dumps(record, indent=1))
tmp.replace(sm.output[0])

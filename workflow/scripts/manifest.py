"""Provenance manifest: git commit, configuration, packages, checksums of every artifact and raw run."""
import json
from pathlib import Path

from analysis import manifest

sm = snakemake  # noqa: F821 (injected by Snakemake)
record = manifest.manifest(sm.input.artifacts, sm.input.runs, sm.config, sm.config["profile"])
tmp = Path(sm.output[0] + ".tmp")
tmp.write_text(json.dumps(record, indent=1))
tmp.replace(sm.output[0])

"""The claims as an HTML page of the report (analysis.report), from claims.json."""
import json

from analysis import report
from analysis.io import write_text

sm = snakemake  # noqa: F821 (injected by Snakemake)
write_text(sm.output[0], report.claims_table(json.loads(open(sm.input.claims).read())))

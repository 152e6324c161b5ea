"""The claims as a page of Snakemake's HTML report (workflow/report): one table row per claim of
claims.json (SPEC sections 6 and 8), with its verdict by the temperature and the density front and
the checks behind it; the page opens from the report's first page (workflow/report/workflow.rst)."""
from __future__ import annotations

from html import escape

VERDICT = {True: "holds", False: "does not hold", None: "not decided"}


def _checks(evidence: dict) -> str:
    checks = evidence.get("checks", {}) if isinstance(evidence, dict) else {}
    return ", ".join(f"{escape(str(k))}: {VERDICT.get(v, escape(str(v)))}" for k, v in checks.items())


def claims_table(record: dict) -> str:
    """A standalone HTML page of claims.json's {provenance, claims}."""
    rows = "\n".join(
        f"<tr id=\"{escape(c['id'])}\"><td><code>{escape(c['id'])}</code></td><td>{escape(c['statement'])}</td>"
        f"<td>{VERDICT[c['holds']]}</td><td>{VERDICT[c.get('holds_density_front')]}</td>"
        f"<td>{_checks(c.get('evidence', {}))}</td></tr>" for c in record["claims"])
    p = record.get("provenance", {})
    origin = escape(f"git commit {p.get('git_commit', '?')}, profile {p.get('profile', '?')}, "
                    f"config sha256 {p.get('config_sha256', '?')}")
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>Claims</title>
<style>body{{font-family:sans-serif;font-size:14px}} table{{border-collapse:collapse}}
td,th{{border:1px solid #ccc;padding:4px;vertical-align:top;text-align:left}}</style></head>
<body><h1>The paper's claims, checked against the data</h1>
<table id="claims"><thead><tr><th>claim</th><th>statement</th><th>verdict</th><th>by the density front</th>
<th>checks</th></tr></thead>
<tbody>
{rows}
</tbody></table>
<p>From claims.json ({origin}); claims.md has the evidence in full.</p></body></html>
"""

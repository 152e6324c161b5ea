"""workflow/scripts/report writes Snakemake's HTML report offline (workflow/report/offline.py).

Builds a throwaway one-rule workflow in a tmp dir (a matplotlib PNG marked report(...)), runs it,
then runs the offline report command with every proxy variable pointing at a dead loopback port,
so any real HTTP(S) request would fail, and checks what went into the HTML.
"""
import base64
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
REPORT_DIR = ROOT / "workflow" / "report"
REPORT_CMD = ROOT / "workflow" / "scripts" / "report"
DEAD_PROXY = "http://127.0.0.1:9"

sys.path.insert(0, str(REPORT_DIR))
import offline  # noqa: E402


def _offline_env():
    env = dict(os.environ, MPLBACKEND="Agg")
    for var in ("http_proxy", "https_proxy", "HTTP_PROXY", "HTTPS_PROXY", "all_proxy", "ALL_PROXY"):
        env[var] = DEAD_PROXY
    for var in ("no_proxy", "NO_PROXY"):
        env.pop(var, None)
    return env


def _run(cmd, cwd, timeout=120):
    return subprocess.run([str(c) for c in cmd], cwd=cwd, env=_offline_env(), capture_output=True,
                          text=True, timeout=timeout)


@pytest.fixture(scope="module")
def assets():
    """The npm assets and the Tailwind build; installed (npm ci) if missing, else a clear failure."""
    if offline.missing():
        r = subprocess.run([str(offline.INSTALL)], capture_output=True, text=True, timeout=600)
        if r.returncode != 0 or offline.missing():
            pytest.fail("offline report assets missing and workflow/report/install-assets failed "
                        f"(rc={r.returncode}); missing: {[str(p) for p in offline.missing()]}\n"
                        f"{r.stderr[-2000:]}")
    return offline.RESOURCES


@pytest.fixture(scope="module")
def workflow(tmp_path_factory):
    wd = tmp_path_factory.mktemp("report_wf")
    (wd / "Snakefile").write_text(textwrap.dedent("""\
        rule all:
            input: "fig.png"

        rule plot:
            output: report("fig.png", caption="caption.rst", category="Figures")
            run:
                import matplotlib
                matplotlib.use("Agg")
                import matplotlib.pyplot as plt
                fig, ax = plt.subplots(figsize=(3, 2))
                ax.plot([0, 1, 2], [0, 1, 4])
                fig.savefig(output[0])
        """))
    (wd / "caption.rst").write_text("A parabola, for the offline report test.\n")
    r = _run(["/usr/bin/python3", "-m", "snakemake", "--cores", "1", "--quiet"], wd)
    assert r.returncode == 0, r.stderr[-3000:]
    assert (wd / "fig.png").stat().st_size > 0
    return wd


def test_report_offline(assets, workflow):
    out = workflow / "report.html"
    r = _run([REPORT_CMD, out.name], workflow)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-3000:]
    assert out.is_file()
    html = out.read_text(encoding="utf-8")
    log = r.stdout + r.stderr
    # Nothing tried the network: a request through the dead proxy would have failed loudly.
    assert "ProxyError" not in log and "Failed to download" not in log and "127.0.0.1:9" not in log

    # The PNG is embedded (as base64 data, possibly wrapped in a data URI).
    png = base64.b64encode((workflow / "fig.png").read_bytes()).decode()
    assert png[:200] in html and png[-200:] in html

    # The inlined libraries are the npm files, byte for byte.
    for url in (u for u in assets if u.endswith(".js") or "tailwindcss.com" in u):
        body = assets[url].read_text(encoding="utf-8")
        assert body in html, f"{assets[url]} (for {url}) not inlined"
    assert "react.production.min.js" in assets[
        "https://cdnjs.cloudflare.com/ajax/libs/react/18.2.0/umd/react.production.min.js"].name
    assert "tailwindcss v3.0.23" in html  # the offline Tailwind build's banner
    assert "cdn.tailwindcss.com" not in html.split("var packages")[0]  # no remote script tags

    # Licence texts (JSON-encoded inside `var packages = {...}`).
    assert "Copyright (c) Facebook, Inc. and its affiliates." in html or "Meta Platforms" in html
    assert "University of Washington Interactive Data Lab" in html  # vega family
    assert "Tailwind Labs" in html  # tailwindcss
    assert "Refactoring UI Inc." in html  # heroicons
    assert "Johannes K" in html and "Upstream-Name: snakemake" in html  # Debian copyright file
    assert "Upstream-Name: Pygments" in html or "Upstream-Name: pygments" in html


def test_dead_proxy_blocks_plain_snakemake(workflow):
    """Control: the environment really is offline for requests, so the test above proves something."""
    r = _run(["/usr/bin/python3", "-m", "snakemake", "--report", "plain.html"], workflow)
    assert r.returncode != 0 and not (workflow / "plain.html").exists()
    assert "ProxyError" in r.stdout + r.stderr or "Failed to download" in r.stdout + r.stderr


def test_unknown_url_fails_clearly(assets):
    offline.patch()
    import snakemake.report.data.packages as packages
    from snakemake.exceptions import WorkflowError

    url = "https://example.invalid/not-a-known-asset.js"
    with pytest.raises(WorkflowError) as e:
        packages.get_resource_as_string(url)
    msg = str(e.value)
    assert url in msg and "\n" not in msg.strip()
    # Template files still come from Snakemake's own package.
    assert ".vega-embed summary" in packages.get_resource_as_string("style.css")

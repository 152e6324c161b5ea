"""The workflow end to end on the ``ci`` profile, in a scratch results directory: every figure, the claims,
the manifest, the manuscript and the HTML report come from the run's own outputs; an interrupted run resumes
without redoing finished members; editing a source reruns exactly what depends on it.

These tests run the real engines (small systems): a few minutes in all.
"""
import hashlib
import json
import os
import re
import signal
import subprocess
import time
from pathlib import Path

import h5py
import pytest

from analysis import figure_registry
from conftest import ROOT

FIGURES = figure_registry.NAMES
CLAIM_IDS = 14
SNAKEMAKE = ["snakemake", "--cores", "2", "--config", "profile=ci"]


def snakemake(results, *args, config=(), check=True, **kw):
    cmd = SNAKEMAKE + [f"results={results}", *config, *args]
    r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, env={**os.environ, "MPLBACKEND": "Agg"}, **kw)
    if check and r.returncode != 0:
        pytest.fail(f"{' '.join(cmd)} failed:\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}")
    return r


def sha256(path):
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def job_counts(dry_run_output: str) -> dict:
    """Rule -> job count from the 'Job stats' table of a dry run."""
    table = dry_run_output.split("Job stats:")[-1]
    return {m.group(1): int(m.group(2)) for m in re.finditer(r"^(\w+)\s+(\d+)\s+\d+\s+\d+\s*$", table, re.M)}


@pytest.fixture(scope="module")
def ci_run(tmp_path_factory):
    results = tmp_path_factory.mktemp("results")
    snakemake(results)
    return results / "ci"


def test_every_figure_and_artifact_exists(ci_run):
    for name in FIGURES:
        for ext in ("png", "pdf", "nc"):
            f = ci_run / "figures" / f"{name}.{ext}"
            assert f.is_file() and f.stat().st_size > 0, f
    for name in ("claims.json", "claims.md", "summary.json", "summary.md", "manifest.json",
                 "manuscript/reproduction.pdf", "manuscript/numbers.tex", "manuscript/claims.tex"):
        assert (ci_run / name).is_file(), name
    for case in ("md_up20_eps0.95", "cont1d_up20_eps0.95", "cont2d_up20_eps0.95", "cont1d_ns_up20_eps0.95"):
        assert (ci_run / "reduced" / f"{case}.nc").is_file()


def test_claims_are_records_computed_from_data(ci_run):
    claims = json.loads((ci_run / "claims.json").read_text())["claims"]
    assert len(claims) == CLAIM_IDS
    assert len({c["id"] for c in claims}) == CLAIM_IDS
    for c in claims:
        assert {"id", "statement", "paper_text", "criterion", "holds", "evidence", "robustness", "robust",
                "confirmation"} <= set(c)
        assert c["holds"] in (True, False, None) and c["confirmation"]["holds"] in (True, False, None)
        assert len(c["robustness"]) >= 2 and all(r["holds"] in (True, False, None) for r in c["robustness"])
        assert c["robust"] == all(r["holds"] == c["holds"] for r in c["robustness"])
        assert c["evidence"], c["id"]  # every verdict quotes the numbers it was read from


def test_the_map_products(ci_run):
    import xarray as xr
    ds = xr.open_dataset(ci_run / "map.nc", engine="h5netcdf")
    assert list(ds.ratio.values) == [1.0, 2.0] and list(ds.eps.values) == [0.95, 0.8] and ds.sizes["wide"] == 1
    assert ds.attrs["dof_long"] == 3 and ds.attrs["wide_dof_long"] == 5  # modes of 4-10 λ1 at L_y = 8 and 16
    # the no-structure level for 3 members and those modes; the onset level at least that
    assert (ds.no_structure_level > 1).all() and (ds.threshold >= ds.no_structure_level - 1e-12).all()
    assert float(ds.wide_no_structure_level[0]) < float(ds.no_structure_level.max())
    assert (ds.far_wall_margin >= 5).all()
    rows = [line for line in (ci_run / "map.md").read_text().splitlines() if line.startswith("| 1 |") or line.startswith("| 2 |")]
    assert len(rows) == 4 + 2  # the grid's cases, and the wide strip beside its narrow twin
    claims = json.loads((ci_run / "map_claims.json").read_text())["claims"]
    assert [c["id"] for c in claims] == ["map_stable_below_threshold", "map_onset_follows_c_minus"]
    assert all(c["post_hoc"] is False and len(c["robustness"]) >= 3 for c in claims)
    assert "pre-registered criterion" in (ci_run / "map_claims.md").read_text()
    assert "Over the map" in (ci_run / "manuscript" / "claims.tex").read_text()


def test_artifacts_come_from_this_runs_outputs(ci_run):
    manifest = json.loads((ci_run / "manifest.json").read_text())
    # Every artifact and every raw run is listed with the checksum it has now.
    for entry in manifest["artifacts"] + manifest["inputs"]:
        assert sha256(entry["path"]) == entry["sha256"], entry["path"]
    runs = sorted(str(p) for p in (ci_run / "runs").rglob("*.h5"))
    assert sorted(e["path"] for e in manifest["inputs"]) == runs
    # Each figure's data names its sources, all inside this run, all older than the figure.
    for name in FIGURES:
        with h5py.File(ci_run / "figures" / f"{name}.nc", "r") as f:
            sources = f.attrs["inputs"]
        sources = (sources.decode() if isinstance(sources, bytes) else sources).split(",")
        assert sources and all(str(ci_run) in s for s in sources), name
        png = (ci_run / "figures" / f"{name}.png").stat().st_mtime
        assert all(Path(s).stat().st_mtime <= png for s in sources), name
    # The raw runs record the engine, its commit and their seed.
    with h5py.File(runs[0], "r") as f:
        assert {"engine", "version", "git_commit", "seed"} <= set(f.attrs)


def test_every_product_says_where_it_came_from(ci_run):
    # Every derived file names the commit, profile and configuration it was made with, the script, its
    # data inputs and the engines behind them; none carries one run's statistics as the case's.
    from analysis import manifest

    commit = manifest.git_commit(ROOT)
    config = json.loads((ci_run / "manifest.json").read_text())["config_sha256"]
    stamps = {}
    for path in [*(ci_run / "reduced").glob("*.nc"), *(ci_run / "analysis").glob("*.nc"),
                 *(ci_run / "figures").glob("*.nc")]:
        with h5py.File(path, "r") as f:
            stamps[path] = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f.attrs.items()}
    for path in [*(ci_run / "analysis").glob("*.json"), ci_run / "claims.json", ci_run / "summary.json"]:
        stamps[path] = json.loads(path.read_text())["provenance"]
    assert len(stamps) > 30
    for path, a in stamps.items():
        assert a["git_commit"] == commit and a["profile"] == "ci" and a["config_sha256"] == config, path
        assert a["produced_by"].startswith("workflow/scripts/") and a["inputs"], path
        assert all(str(ci_run) in p for p in a["inputs"].split(",")), path
        assert "wall_seconds" not in a and "n_events" not in a, path
    md = stamps[ci_run / "reduced" / "md_up20_eps0.95.nc"]
    assert md["engines"].startswith("granular-md ") and md["engine"] == "granular-md" and len(md["seeds"]) == 2
    assert "seed" not in md  # (the first member's)
    for path in (ci_run / "figures" / "fig2_xt_temperature.nc", ci_run / "claims.json", ci_run / "summary.json"):
        assert "granular-md" in stamps[path]["engines"] and "granular-continuum" in stamps[path]["engines"], path
    for name in ("claims.md", "summary.md"):
        assert f"git commit {commit}" in (ci_run / name).read_text().splitlines()[-1], name


def test_manuscript_numbers_and_figures(ci_run):
    numbers = (ci_run / "manuscript" / "numbers.tex").read_text()
    names = re.findall(r"\\newcommand\{\\(\w+)\}", numbers)
    assert names and len(names) == len(set(names)), "a macro is defined twice"
    assert numbers.startswith("%") and "git commit:" in numbers.splitlines()[1]
    text = subprocess.run(["pdftotext", str(ci_run / "manuscript" / "reproduction.pdf"), "-"],
                          capture_output=True, text=True, check=True).stdout
    captions = re.findall(r"^Figure (\d+):", text, re.M)
    assert sorted(map(int, captions)) == list(range(1, len(FIGURES) + 1))
    n = json.loads((ci_run / "summary.json").read_text())["parameters"]["n"]
    assert re.search(rf"\\newcommand\{{\\NumDisks\}}\{{\\ensuremath\{{{n}\}}\}}", numbers)


def test_changed_config_value_changes_its_number(ci_run):
    from analysis import manuscript

    # The workflow reruns exactly the chain that depends on the value: the 2D runs, not the MD ones ...
    counts = job_counts(snakemake(ci_run.parent, "-n", config=["continuum_2d={dx: 0.6}"]).stdout)
    assert counts.get("continuum") == 2 and counts.get("manuscript_tex") == 1
    assert not {"md_member", "build_engine"} & set(counts)
    # ... and the number the text quotes follows the value.
    summary = json.loads((ci_run / "summary.json").read_text())
    before = manuscript.numbers_from(summary, lx=1.0)["ContDxTwoD"]["value"]
    summary["parameters"]["cont2d_dx"] = 0.6
    after = manuscript.numbers_from(summary, lx=1.0)["ContDxTwoD"]["value"]
    assert before == 0.5 and after == 0.6


@pytest.fixture(scope="module")
def report_html(ci_run):
    out = ci_run / "report.html"
    r = subprocess.run([str(ROOT / "workflow/scripts/report"), str(out), "--config", "profile=ci",
                        f"results={ci_run.parent}"], cwd=ROOT, capture_output=True, text=True,
                       env={**os.environ, "https_proxy": "http://127.0.0.1:9", "http_proxy": "http://127.0.0.1:9"})
    assert r.returncode == 0, r.stderr[-2000:]
    return out


def test_offline_html_report(report_html):
    html = report_html.read_text(errors="replace")
    assert all(f"{name}.png" in html for name in FIGURES)
    assert html.count("data:image/png;") >= len(FIGURES)  # the figures themselves are embedded (base64)


# In the report's own page, once its scripts have run: each figure's PNG decoded by the browser (its
# pixel size), the first page's link to the claims, and what the claims page it lists holds.
FIGURES_DECODED = """Promise.all(Object.values(results).filter(r => r.mime_type == "image/png").map(r =>
  new Promise(done => { const img = new Image(); img.onload = () => done([r.name, img.naturalWidth]);
                        img.onerror = () => done([r.name, 0]); img.src = r.data_uri; })))"""
OPEN_CLAIMS = """(async () => {
  const link = [...document.querySelectorAll("a")].find(a => a.textContent.trim() == "Claims");
  if (!link) return "no link named Claims on the first page";
  link.click();
  await new Promise(done => setTimeout(done, 500));
  return document.body.innerText; })()"""
CLAIMS_ROWS = """(() => {
  const page = Object.values(results).find(r => r.name == "claims.html");
  const html = new TextDecoder().decode(Uint8Array.from(atob(page.data_uri.split(",")[1]), c => c.charCodeAt(0)));
  return new DOMParser().parseFromString(html, "text/html").querySelectorAll("#claims tbody tr").length; })()"""


def test_report_in_a_browser(report_html, tmp_path):
    import browser
    if browser.chromium() is None:
        pytest.skip("chromium is not installed: environment.txt lists it and scripts/bootstrap installs it")
    with browser.Page(report_html.as_uri(), tmp_path / "profile") as page:
        widths = dict(page.evaluate(FIGURES_DECODED))
        assert {f"{name}.png" for name in FIGURES} <= set(widths), sorted(widths)
        assert all(w > 100 for w in widths.values()), widths
        shown = page.evaluate(OPEN_CLAIMS)
        assert "claims.html" in shown, shown[-2000:]
        assert page.evaluate(CLAIMS_ROWS) == CLAIM_IDS
        assert page.failed_loads == [] and page.errors == [], (page.failed_loads, page.errors)


def test_reordered_snapshots_rerun_nothing(ci_run):
    # (the list reaches the engines sorted and once: changing its order or repeating a time is no change)
    assert job_counts(snakemake(ci_run.parent, "-n", config=["md={snapshots: [1.5, 0.3, 1.5]}"]).stdout) == {}


def test_editing_a_source_reruns_exactly_its_dependents(ci_run):
    def dry_run_after_editing(path, comment):
        # A real edit (Snakemake ignores a bare touch of a file whose checksum it recorded), then undone.
        path = ROOT / path
        text, st = path.read_bytes(), path.stat()
        try:
            path.write_bytes(text + comment.encode())
            os.utime(path, (st.st_atime, time.time() + 5))
            return job_counts(snakemake(ci_run.parent, "-n").stdout)
        finally:
            path.write_bytes(text)
            os.utime(path, (st.st_atime, st.st_mtime))

    assert job_counts(snakemake(ci_run.parent, "-n").stdout) == {}  # up to date
    engine = dry_run_after_editing("engines/continuum/main.cpp", "// edited by a test\n")
    assert engine.get("build_engine") == 1 and engine.get("continuum") == 13  # (8 Euler, 5 Navier-Stokes)
    assert "md_member" not in engine
    analysis = dry_run_after_editing("analysis/relaxation.py", "# edited by a test\n")
    assert analysis.get("diagnose") == 28, analysis  # 18 cases (5 Navier-Stokes), 5 of the confirmation ensemble, the map's 5
    assert not {"md_member", "continuum", "reduce", "build_engine"} & set(analysis)


def test_interrupted_workflow_resumes_without_redoing_members(tmp_path):
    results = tmp_path / "results"
    members = [f"{results}/ci/runs/md/up20_eps0.95/member{m}.h5" for m in range(2)] + \
              [f"{results}/ci/runs/md/up15_eps0.95/member{m}.h5" for m in range(2)] + \
              [f"{results}/ci/runs/md/up10_eps0.95/member{m}.h5" for m in range(2)]
    cmd = ["snakemake", *members, "--cores", "1", "--config", "profile=ci", f"results={results}"]
    log_path = tmp_path / "snakemake.log"
    log = open(log_path, "w")
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=log, stderr=log, start_new_session=True)
    deadline = time.time() + 120
    # Kill once Snakemake has recorded a finished member (a member whose file exists but whose job
    # Snakemake had not yet closed is rightly redone as incomplete).
    while time.time() < deadline and proc.poll() is None and "Finished job" not in log_path.read_text():
        time.sleep(0.005)
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGKILL)  # the hardest interruption: no clean-up at all
    proc.wait()
    resume = ["snakemake", *members, "--cores", "2", "--rerun-incomplete", "--config", "profile=ci", f"results={results}"]
    # A SIGKILL leaves Snakemake's lock behind (a Ctrl-C does not): release it as its message says.
    subprocess.run(resume + ["--unlock"], cwd=ROOT, capture_output=True, check=True)
    text = log_path.read_text()
    outputs = dict(re.findall(r"output: (\S+)\n(?:.*\n)*?\s+jobid: (\d+)", text))
    jobs = {jobid: out for out, jobid in outputs.items()}
    finished = [jobs[j] for j in re.findall(r"Finished job (\d+)\.", text) if j in jobs]
    done = {m: Path(m).stat().st_mtime for m in finished}
    assert 0 < len(done) < len(members), "the kill did not land mid-run: " + text[-2000:]
    for m in done:  # what exists under a final name is complete
        with h5py.File(m, "r") as f:  # (every output time to the run's own t_end: 2, or 2.5 for up20)
            assert f["profiles/time"].shape[0] == round(float(f.attrs["t_end"]) / float(f.attrs["dt_out"])) + 1
    r = subprocess.run(resume, cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[-2000:]
    assert all(Path(m).exists() for m in members)
    assert all(Path(m).stat().st_mtime == t for m, t in done.items()), "a finished member was redone"
    assert not list((results / "ci" / "runs").rglob("*.tmp-*")), "a temporary file was left behind"


def test_ctrl_c_resumes_as_the_readme_says(tmp_path):
    # Ctrl-C (SIGINT to the whole process group) the moment a member's file appears under its final
    # name, before Snakemake has recorded its job as finished: Snakemake then counts that complete
    # file as incomplete, the plain rerun stops naming --rerun-incomplete, and that rerun redoes it.
    results = tmp_path / "results"
    members = [f"{results}/ci/runs/md/{c}/member{m}.h5" for c in ("up20_eps0.95", "up15_eps0.95") for m in range(2)]
    cmd = ["snakemake", *members, "--cores", "1", "--config", "profile=ci", f"results={results}"]
    # (SIGINT as at a terminal: a suite started in the background by a non-interactive shell has it ignored,
    # and a child would inherit that)
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.time() + 120
    while time.time() < deadline and proc.poll() is None and not any(Path(m).exists() for m in members):
        time.sleep(0.001)
    os.killpg(proc.pid, signal.SIGINT)
    proc.wait()
    assert 0 < sum(Path(m).exists() for m in members) < len(members)
    plain = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    assert plain.returncode == 0 or "--rerun-incomplete" in plain.stderr, plain.stderr[-2000:]
    resumed = subprocess.run(cmd + ["--rerun-incomplete"], cwd=ROOT, capture_output=True, text=True)
    assert resumed.returncode == 0, resumed.stderr[-2000:]
    assert all(Path(m).exists() for m in members)
    assert not list((results / "ci" / "runs").rglob("*.tmp-*")), "a temporary file was left behind"


def test_slurm_profile_plans_one_job_per_member(tmp_path):
    r = subprocess.run(["snakemake", "--profile", "workflow/profiles/slurm", "-n", "--config", "profile=ci",
                        f"results={tmp_path}"], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[-2000:]
    counts = job_counts(r.stdout)
    assert counts["md_member"] == 20 and counts["continuum"] == 13  # (main and confirmation ensembles; 8 Euler, 5 Navier-Stokes)
    assert counts["map_member"] == 15  # the mini map's 4 cases and 1 wide strip, 3 members each


def test_rerun_gives_the_same_bytes(ci_run):
    # Every job but the build redone in place: the manifest's checksums, raw runs included, must not
    # change (but the products that quote the run's compute time, manifest.TIMED).
    from analysis import manifest
    before = json.loads((ci_run / "manifest.json").read_text())
    listed = snakemake(ci_run.parent, "--list").stdout.splitlines()  # (with Snakemake's notes on the configs)
    rules = [r for r in listed if re.fullmatch(r"\w+", r) and r not in ("all", "build_engine")]
    assert "md_member" in rules and "figure" in rules
    snakemake(ci_run.parent, "--forcerun", *rules)
    after = json.loads((ci_run / "manifest.json").read_text())
    differences = manifest.differences(before, after)
    assert differences == [], "\n".join(differences)
    assert len(after["inputs"]) == 66 and len(after["artifacts"]) > 100  # 20 + 15 MD members, 13 continuum runs, 18 of the resolution study
    timed = {e["path"] for e in after["artifacts"] if e.get("timed")}
    assert {str(ci_run / name) for name in manifest.TIMED} == timed

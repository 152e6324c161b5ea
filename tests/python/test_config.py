"""The configuration is checked before anything runs: an unknown profile names the valid ones, and a bad
--config value (wrong type, misspelt key) fails a dry run with a message naming the key, checked against
workflow/schemas/config.schema.yaml. Every shipped profile passes.

Dry runs only (``snakemake -n``): a few seconds each, no engine is built.
"""
import os
import re
import subprocess

import pytest

from conftest import ROOT

PROFILES = ["ci", "extended", "paper", "quick", "resolution"]
SCHEMA = "workflow/schemas/config.schema.yaml"


def dry_run(results, *config, args=()):
    """`snakemake -n` with these --config entries; the exit code, and stdout and stderr together."""
    cmd = ["snakemake", "-n", "--cores", "2", *args, "--config", f"results={results}", *config]
    r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, env={**os.environ, "MPLBACKEND": "Agg"})
    return r.returncode, r.stdout + r.stderr


def error_line(output, start):
    """The line of the output that starts with `start` (Snakemake's message), or fail showing the output."""
    lines = [line for line in output.splitlines() if line.startswith(start)]
    assert lines, output[-3000:]
    return lines[0]


def assert_failed_before_planning(code, output):
    assert code != 0, output[-3000:]
    assert "Job stats:" not in output  # nothing was planned, let alone run
    assert "Traceback (most recent call last)" not in output, output[-3000:]


def refusal(tmp_path, override):
    """The dry run of the ci profile with this override must fail before planning: the output, and the
    line of its "invalid configuration" message."""
    code, output = dry_run(tmp_path, "profile=ci", override)
    assert_failed_before_planning(code, output)
    return output, error_line(output, "invalid configuration")


def test_shipped_profiles_are_the_files_of_the_profiles_directory():
    assert sorted(p.stem for p in (ROOT / "workflow/config/profiles").glob("*.yaml")) == PROFILES


@pytest.mark.parametrize("profile", PROFILES)
def test_shipped_profile_passes_a_dry_run(tmp_path, profile):
    code, output = dry_run(tmp_path, f"profile={profile}")
    assert code == 0, output[-3000:]
    assert "Job stats:" in output and "invalid configuration" not in output


@pytest.mark.parametrize("value, shown", [("nosuch", "unknown profile 'nosuch'"), ("", "no profile given")])
def test_unknown_profile_names_the_valid_ones(tmp_path, value, shown):
    code, output = dry_run(tmp_path, f"profile={value}")
    assert_failed_before_planning(code, output)
    message = output.splitlines()[output.splitlines().index(error_line(output, "WorkflowError")) + 1]
    assert message == f"--config profile={value}: {shown}; valid profiles: ci, extended, paper, quick, resolution " \
                      "(the files of workflow/config/profiles/)"
    assert "None.yaml" not in output and "not present or accessible" not in output


@pytest.mark.parametrize("override, key, problem", [
    ("md={n: abc}", "md.n", "'abc' is not of type 'integer'"),
    ("md={members: two}", "md.members", "'two' is not of type 'integer'"),
    ("md={nn: 100}", "md", "Additional properties are not allowed ('nn' was unexpected); allowed keys: n, ly,"),
    ("md={cases: [{up: 20, eps: 1.5}]}", "md.cases[0].eps", "1.5 is greater than the maximum of 1"),
    ("continuum_1d={dx: 0}", "continuum_1d.dx", "0 is less than or equal to the minimum of 0"),
])
def test_bad_override_fails_the_dry_run_naming_the_key(tmp_path, override, key, problem):
    output, line = refusal(tmp_path, override)
    assert line.startswith(f"invalid configuration, {key}: {problem}"), line
    assert line.endswith(f"(checked against {SCHEMA})"), line
    assert "TypeError" not in output


def test_nested_override_is_read_as_numbers(tmp_path):
    # Snakemake reads md={members: 3} as {'members': '3'}: the workflow must see the number 3.
    code, output = dry_run(tmp_path, "profile=ci", "md={members: 3, snapshots: [0.3, 1.2]}", args=["-p"])
    assert code == 0, output[-3000:]
    md_jobs = [line.split() for line in output.splitlines() if line.startswith("md_member ")]
    assert md_jobs and md_jobs[0][1] == "30", output[-3000:]  # 5 cases x 3 members x 2 ensembles (main, confirmation)
    assert output.count("--snapshots 0.3,1.2 ") == 30  # each member's engine command


@pytest.mark.parametrize("override, key, problem", [
    # (each of these had passed the dry run: every MD job then failed, or figure 4 came out blank)
    ("md={snapshots: []}", "md.snapshots", "[] is too short"),
    ("gas={eta: 0.6}", "gas.eta", "0.6 is greater than the maximum of 0.53"),
    ("md={snapshots: [0.3, 2.5]}", "md.snapshots", "2.5 is after md.t_end = 2"),
    ("md={dt_out: 0.3}", "md.t_end", "2 is not a whole number of md.dt_out = 0.3 intervals"),
    ("continuum_1d={dt_out: 0.3}", "continuum_1d.t_end",
     "2 is not a whole number of continuum_1d.dt_out = 0.3 intervals"),
    ("inelastic_1d={t_end: 1.95}", "inelastic_1d.t_end", "1.95 is not a whole number of continuum_1d.dt_out"),
])
def test_values_the_engines_would_refuse_fail_the_dry_run(tmp_path, override, key, problem):
    # (the engines refuse these only when the job runs: the dry run must catch them first)
    _, line = refusal(tmp_path, override)
    assert line.startswith(f"invalid configuration, {key}: {problem}"), line


def test_snapshot_lists_reach_the_jobs_sorted_and_once(tmp_path):
    code, output = dry_run(tmp_path, "profile=ci", "md={snapshots: [1.5, 0.3, 1.5]}", args=["-p"])
    assert code == 0, output[-3000:]
    lists = [m for line in output.splitlines() if "granular-md" in line or "runs/cont2d/" in line
             for m in re.findall(r"--snapshots (\S+) ", line)]
    assert len(lists) == 22 and set(lists) == {"0.3,1.5"}  # 20 MD members (main and confirmation) and 2 continuum 2D runs


@pytest.mark.parametrize("override, key, problem", [
    # (ε = 0.951 had been named up20_eps0.95 and overwritten the main case's runs, with its seeds)
    ("md={cases: [{up: 20, eps: 0.95}, {up: 20, eps: 0.951}]}", "md.cases[1]",
     "{up: 20, eps: 0.951} is not spelt exactly by its file name up20_eps0.95"),
    ("md={cases: [{up: 20, eps: 0.95}, {up: 20, eps: 0.95}]}", "md.cases[1]", "the case up20_eps0.95 is given twice"),
    # (these had failed with a KeyError traceback in a rule's input function)
    ("md={cases: [{up: 10, eps: 0.95}]}", "md.cases", "no {up: 20, eps: 0.95}, the paper's main case"),
    ("md={cases: [{up: 20, eps: 0.95}, {up: 25, eps: 0.95}]}", "continuum_1d.cases",
     "no {up: 25, eps: 0.95}, the 1D twin of that md case"),
    ("analysis={instability_bands: [[1.5, 0.0]]}", "analysis.instability_bands[0]", "[1.5, 0) is empty"),
    ("analysis={xi_paths: {start: 50, stop: 10, step: 4}}", "analysis.xi_paths", "start 50 is not below stop 10"),
])
def test_case_lists_and_ranges_the_figures_cannot_use_fail_the_dry_run(tmp_path, override, key, problem):
    output, line = refusal(tmp_path, override)
    assert line.startswith(f"invalid configuration, {key}: {problem}"), line
    assert "KeyError" not in output


def test_a_section_given_as_a_value_is_named(tmp_path):
    # (md=5 replaced the section, and Snakemake's merge of the profile failed with a TypeError)
    output, line = refusal(tmp_path, "md=5")
    assert line.startswith("invalid configuration, md: 5 where a section (a mapping) is expected"), line
    assert "TypeError" not in output


@pytest.mark.parametrize("args, where", [
    ([], "results/paper"),
    (["--cores", "1", "--config", "profile=quick"], "results/quick"),
    (["--config", "profile=ci", "results=/tmp/r"], "/tmp/r/ci"),
    (["--config=profile=ci", "results=/tmp/r"], "results/ci"),  # (as Snakemake: results=... is then a target)
    (["--configfile", "{ci}"], "results/ci"),  # (scripts/reproduce had written the report to results/paper)
    (["--configfile", "{ci}", "--config", "profile=quick"], "results/quick"),  # --config wins
    (["-Cprofile=ci"], "results/ci"), (["-C=profile=ci"], "results/ci"), (["-pC", "profile=ci"], "results/ci"),
    (["-C", "profile=ci", 'results="/tmp/a b"'], "/tmp/a b/ci"), (["-C", "profile=ci", "results=null"], "null/ci"),
    (["--config", "profile=ci", "--config", "results=/tmp/x"], "/tmp/x/paper"),  # (Snakemake keeps the last)
])
def test_scripts_reproduce_finds_the_results_of_its_options(tmp_path, args, where):
    ci = tmp_path / "use-ci.yaml"
    ci.write_text("profile: ci\n")
    r = subprocess.run([ROOT / "workflow/scripts/results_dir", *(a.format(ci=ci) for a in args)], cwd=ROOT,
                       capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout.strip() == where, r.stderr

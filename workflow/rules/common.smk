# Configuration, case lists, seeds and the final targets. Configs are data: workflow/config/.
import getpass
import os
import re
import subprocess
import sys
from glob import glob
from pathlib import Path

ROOT = Path(workflow.basedir).parent  # the repository
# The analysis package, for this file and for every script the rules run.
sys.path.insert(0, str(ROOT))
os.environ["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT), os.environ.get("PYTHONPATH")]))

from snakemake.exceptions import WorkflowError
from snakemake.utils import update_config

from analysis import config as configuration

# Configs are data (workflow/config/); their checks are analysis/config.py's, here in the order
# Snakemake allows: the profile before its file is read, the merged configuration before any rule.
SCHEMA = configuration.load_schema(Path(workflow.basedir, "schemas/config.schema.yaml"))


def checked(check, *args):
    """A check of analysis.config, its ConfigError shown as Snakemake shows a workflow's errors."""
    try:
        return check(*args)
    except configuration.ConfigError as e:
        raise WorkflowError(str(e)) from None


# (Snakemake keeps the user's own account name in $USER, which its SLURM executor reads: unset in
# some batch and CI environments, where it stopped the executor with a KeyError)
os.environ.setdefault("USER", getpass.getuser())

# Dates written into products (the PDFs of matplotlib and pdfTeX) are the commit's, not the clock's, so
# that the same inputs give the same bytes (the reproducible-builds SOURCE_DATE_EPOCH convention).
_commit_time = subprocess.run(["git", "-C", str(ROOT), "log", "-1", "--format=%ct"], capture_output=True, text=True)
os.environ.setdefault("SOURCE_DATE_EPOCH", _commit_time.stdout.strip() or "0")
os.environ.setdefault("FORCE_SOURCE_DATE", "1")

configfile: "workflow/config/default.yaml"

checked(configuration.check_profile, config.get("profile"), configuration.PROFILES_DIR)
checked(configuration.check_sections_given_whole, workflow.overwrite_config, SCHEMA)

configfile: f"{configuration.PROFILES_DIR}/{config['profile']}.yaml"

update_config(config, {k: configuration.numbers_from_strings(v) for k, v in workflow.overwrite_config.items()
                       if isinstance(v, (dict, list))})
CASES = checked(configuration.check_merged, config, SCHEMA, configuration.SCHEMA)

PROFILE = config["profile"]
R = f"{config['results']}/{PROFILE}"  # every output of this profile lands here
PY = "/usr/bin/python3"            # Debian's interpreter (the one on PATH cannot see numpy & co.)


def case_name(case):
    """File-name form of a configured case, as in SPEC section 7: up20_eps0.95."""
    return configuration.case_tag(case["up"], case["eps"])


MD_CASES, CONT1D_CASES, CONT2D_CASES, INELASTIC_CASES = (CASES[s] for s in configuration.SECTIONS)
CONT2D_NS_CASES = {configuration.case_tag(c["up"], c["eps"]): c for c in config["continuum_2d"].get("navier_stokes_cases", [])}
# The cases the figures draw (figures.smk): the paper's main case, the MD series by u_p and by ε.
MAIN = case_name(configuration.MAIN_CASE)
UP_SERIES, EPS_SERIES = configuration.series(MD_CASES)
MEMBERS = list(range(config["md"]["members"]))
# The MD ensembles: the main one, and the confirmation ensemble of a fresh seed base where the profile
# asks for one (SPEC section 8): the same cases and member count, its own runs and reduced files.
SEED_BASES = configuration.seed_bases(config)
ENSEMBLES = list(SEED_BASES)
# The instability map (SPEC section 11; rules/map.smk): its ensembles md_map (the grid) and md_wide (the wide
# strips), each {case name: {up, eps, ratio, t_end, n, ly}}, empty without a map section.
MAP_CASES = checked(configuration.map_cases, config)
TARGETS = checked(configuration.targets, config)

wildcard_constraints:
    case=r"up[0-9.]+_eps[0-9.]+",
    member=r"[0-9]+",
    ensemble="|".join(ENSEMBLES),


def member_seed(case, member, ensemble="md"):
    """The seed of one member of one of ENSEMBLES (analysis.config.member_seed)."""
    return configuration.member_seed(case, member, SEED_BASES[ensemble])


def flags(values):
    """Engine command-line flags from a dict of {flag_name: value} (lists become comma lists)."""
    out = []
    for k, v in values.items():
        v = ",".join(f"{x:g}" for x in v) if isinstance(v, (list, tuple)) else v
        out.append(f"--{k.replace('_', '-')} {v}")
    return " ".join(out)


def analysis_code(*modules):
    """The analysis modules a script imports, and those they import in turn (read from their
    `from . import` / `from .x import` lines): inputs, so that editing one reruns what depends on it."""
    seen, todo = set(), ["io", *modules]
    while todo:
        m = todo.pop()
        if m in seen:
            continue
        seen.add(m)
        text = Path(f"analysis/{m}.py").read_text()
        todo += re.findall(r"^from \.(\w+) import", text, flags=re.M)
        for names in re.findall(r"^from \. import ([\w, ]+)", text, flags=re.M):
            todo += [n.strip() for n in names.split(",")]
    return ["analysis/__init__.py"] + [f"analysis/{m}.py" for m in sorted(seen)]


def final_targets():
    """Everything `snakemake` with no target builds: for "paper", the figures, claims, summary, manifest,
    manuscript; for "map", the map's products (map_targets of rules/map.smk); with a resolution study
    (rules/resolution.smk) its products too, or those alone (resolution.only)."""
    if config.get("resolution", {}).get("only"):
        return RESOLUTION_PRODUCTS + [f"{R}/figures/figS2_resolution.{ext}" for ext in ("png", "pdf", "nc")]
    out = []
    if "paper" in TARGETS:
        out += all_figures() + [f"{R}/{name}" for name in ("claims.json", "claims.md", "summary.json", "manifest.json",
                                                          "manuscript/reproduction.pdf", "report/claims.html")]
    if "map" in TARGETS:
        out += map_targets()
    return out + (RESOLUTION_PRODUCTS if config.get("resolution") else [])

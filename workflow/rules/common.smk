# Configuration, case lists, seeds and the final targets. Configs are data: workflow/config/.
import hashlib
import json
import math
import os
import re
import sys
from glob import glob
from pathlib import Path

ROOT = Path(workflow.basedir).parent  # the repository
# The analysis package, for this file and for every script the rules run.
sys.path.insert(0, str(ROOT))
os.environ["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT), os.environ.get("PYTHONPATH")]))

from snakemake.exceptions import WorkflowError
from snakemake.utils import update_config, validate

PROFILES_DIR = "workflow/config/profiles"  # relative to the working directory, as configfile paths are

configfile: "workflow/config/default.yaml"


def check_profile(profile):
    """A one-line error naming the valid profiles (the files of PROFILES_DIR) unless `profile` is one."""
    valid = sorted(p.stem for p in Path(PROFILES_DIR).glob("*.yaml"))
    if not isinstance(profile, str) or profile not in valid:
        given = "no profile given" if profile in (None, "") else f"unknown profile {profile!r}"
        raise WorkflowError(f"--config profile={'' if profile is None else profile}: {given}; "
                            f"valid profiles: {', '.join(valid)} (the files of {PROFILES_DIR}/)")


check_profile(config.get("profile"))


def check_sections_given_whole():
    """`--config md=5` (or `md: 5` in a --configfile) replaces the section md by a number, and
    Snakemake's own merge of the profile then fails with a TypeError: named here instead."""
    import yaml
    schema = yaml.safe_load(Path(workflow.basedir, "schemas/config.schema.yaml").read_text())["properties"]
    for key, value in workflow.overwrite_config.items():
        section = schema.get(key, {})
        if section.get("type") == "object" and not isinstance(value, dict):
            raise WorkflowError(f"invalid configuration, {key}: {value!r} where a section (a mapping) is expected, "
                                f"e.g. --config '{key}={{{next(iter(section['properties']))}: ...}}'")


check_sections_given_whole()

configfile: f"{PROFILES_DIR}/{config['profile']}.yaml"


def numbers_from_strings(value):
    """A nested --config value with its numeric strings read as numbers. Snakemake 7 reads
    `md={members: 5}` with YAML's BaseLoader, which leaves every nested scalar a string ('5'), where the
    same line in a config file gives 5; other strings ('reflective', or 'two', for the schema to reject)
    stay strings."""
    if isinstance(value, dict):
        return {k: numbers_from_strings(v) for k, v in value.items()}
    if isinstance(value, list):
        return [numbers_from_strings(v) for v in value]
    if isinstance(value, str):
        for number in (int, float):
            try:
                if math.isfinite(number(value)):  # 'nan' and 'inf' stay strings (and are rejected)
                    return number(value)
            except ValueError:
                pass
    return value


update_config(config, {k: numbers_from_strings(v) for k, v in workflow.overwrite_config.items()
                       if isinstance(v, (dict, list))})


def validate_config():
    """The merged configuration (default, profile, --config) against its schema, before any rule reads
    it. Snakemake's own message prints the whole failing sub-schema and instance (for a misspelt md key,
    sixty lines): this one names the key, what is wrong, and for a misspelt key the allowed ones."""
    schema = "workflow/schemas/config.schema.yaml"
    try:
        validate(config, "../schemas/config.schema.yaml")
    except WorkflowError as e:
        error = e.__context__  # the jsonschema ValidationError Snakemake's message was made from
        if not hasattr(error, "absolute_path"):
            raise
        key = "".join(f"[{k}]" if isinstance(k, int) else f".{k}" for k in error.absolute_path)[1:] or "(top level)"
        allowed = ""
        if error.validator == "additionalProperties":
            allowed = f"; allowed keys: {', '.join(error.schema.get('properties', {}))}"
        raise WorkflowError(f"invalid configuration, {key}: {error.message}{allowed} (checked against {schema})") \
            from None


validate_config()


def check_output_grids():
    """What the schema cannot say and the engines would refuse only when their job runs: each run's
    t_end (its section's, or its case's own) must be a whole number of its output intervals (the
    inelastic 1D runs use continuum_1d's)."""
    for section in ("md", "continuum_1d", "continuum_2d", "inelastic_1d"):
        dt_section = "continuum_1d" if section == "inelastic_1d" else section
        dt_out = config[dt_section]["dt_out"]
        ends = [(f"{section}.t_end", config[section]["t_end"])] + [
            (f"{section}.cases[{k}].t_end", c["t_end"]) for k, c in enumerate(config[section]["cases"]) if "t_end" in c]
        for key, t_end in ends:
            k = t_end / dt_out
            if abs(k - round(k)) > 1e-9 * max(1.0, k):
                raise WorkflowError(f"invalid configuration, {key}: {t_end:g} is not a whole number of "
                                    f"{dt_section}.dt_out = {dt_out:g} intervals (the engines would refuse the run)")


check_output_grids()


def check_analysis_ranges():
    """Orders the schema cannot state: each instability band [lo, hi) with lo < hi, ξ paths start < stop."""
    a = config["analysis"]
    for k, (lo, hi) in enumerate(a["instability_bands"]):
        if not lo < hi:
            raise WorkflowError(f"invalid configuration, analysis.instability_bands[{k}]: [{lo:g}, {hi:g}) is empty "
                                "(the lower bound must be below the upper)")
    if not a["xi_paths"]["start"] < a["xi_paths"]["stop"]:
        raise WorkflowError(f"invalid configuration, analysis.xi_paths: start {a['xi_paths']['start']:g} is not below "
                            f"stop {a['xi_paths']['stop']:g} (no particle path would be drawn)")


check_analysis_ranges()

PROFILE = config["profile"]
R = f"{config['results']}/{PROFILE}"  # every output of this profile lands here
PY = "/usr/bin/python3"            # Debian's interpreter (the one on PATH cannot see numpy & co.)


from analysis.ensemble import case_tag


def case_name(case):
    """File-name form of a configured case, as in SPEC section 7: up20_eps0.95."""
    return case_tag(case["up"], case["eps"])


def cases_by_name(section):
    """The cases of a config section by file name. A name keeps u_p as %g and ε to two decimals
    (SPEC section 7), so a case it does not spell exactly (ε = 0.951 as eps0.95), or one given twice,
    would overwrite another's files: refused."""
    named = {}
    for k, c in enumerate(config[section]["cases"]):
        name = case_name(c)
        if float(name.split("_eps")[1]) != c["eps"] or float(name.split("_")[0][2:]) != c["up"]:
            raise WorkflowError(f"invalid configuration, {section}.cases[{k}]: {{up: {c['up']}, eps: {c['eps']}}} is not "
                                f"spelt exactly by its file name {name} (u_p to 6 digits, eps to 2 decimals)")
        if name in named:
            raise WorkflowError(f"invalid configuration, {section}.cases[{k}]: the case {name} is given twice")
        named[name] = c
    return named


MD_CASES, CONT1D_CASES, CONT2D_CASES, INELASTIC_CASES = (
    cases_by_name(s) for s in ("md", "continuum_1d", "continuum_2d", "inelastic_1d"))


# The cases the figures draw (figures.smk): the paper's main case, the MD cases at ε = 0.95 by u_p
# (figures 5, 6) and at u_p = 20 by ε (figure 7).
MAIN = case_name({"up": 20, "eps": 0.95})
UP_SERIES = [name for name, c in sorted(MD_CASES.items(), key=lambda nc: nc[1]["up"]) if c["eps"] == 0.95]
EPS_SERIES = [name for name, c in sorted(MD_CASES.items(), key=lambda nc: -nc[1]["eps"]) if c["up"] == 20]


def check_case_lists():
    """What the figures read off the case lists: the main case in every section, and a 1D twin for each
    MD case of the u_p and ε series (figures 6 and 7 pair them)."""
    for section, cases in (("md", MD_CASES), ("continuum_1d", CONT1D_CASES), ("continuum_2d", CONT2D_CASES),
                           ("inelastic_1d", INELASTIC_CASES)):
        if MAIN not in cases:
            raise WorkflowError(f"invalid configuration, {section}.cases: no {{up: 20, eps: 0.95}}, the paper's main "
                                "case, which figures 1-4 and S1 draw")
    for name in dict.fromkeys(UP_SERIES + EPS_SERIES):
        if name not in CONT1D_CASES:
            c = MD_CASES[name]
            raise WorkflowError(f"invalid configuration, continuum_1d.cases: no {{up: {c['up']}, eps: {c['eps']}}}, the "
                                "1D twin of that md case (figures 6 and 7 pair every MD case at eps = 0.95 or u_p = 20 with it)")


check_case_lists()
MEMBERS = list(range(config["md"]["members"]))
# The MD ensembles: the main one, and the confirmation ensemble of a fresh seed base where the profile
# asks for one (SPEC section 8): the same cases and member count, its own runs and reduced files.
SEED_BASES = {"md": "md"}
if config["md"].get("confirmation_seed_base"):
    SEED_BASES["md_confirmation"] = f"{config['md']['confirmation_seed_base']}/md"
ENSEMBLES = list(SEED_BASES)

wildcard_constraints:
    case=r"up[0-9.]+_eps[0-9.]+",
    member=r"[0-9]+",
    ensemble="|".join(ENSEMBLES),


def member_seed(case, member, ensemble="md"):
    """Seed of one MD member: the first 8 hex digits of SHA-256("<base>/<case>/<member>"), base "md" for
    the main ensemble and "<confirmation_seed_base>/md" for the confirmation one, so seeds are
    deterministic, distinct across cases, members and ensembles, and independent of the profile."""
    return int(hashlib.sha256(f"{SEED_BASES[ensemble]}/{case}/{member}".encode()).hexdigest()[:8], 16)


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
    """Everything `snakemake` with no target builds: figures, claims, summary, manifest, manuscript."""
    return all_figures() + [f"{R}/{name}" for name in ("claims.json", "claims.md", "summary.json", "manifest.json",
                                                       "manuscript/reproduction.pdf")]

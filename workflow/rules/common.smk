# Configuration, case lists, seeds and the final targets. Configs are data: workflow/config/.
import hashlib
import json
import os
import re
import sys
from glob import glob
from pathlib import Path

ROOT = Path(workflow.basedir).parent  # the repository
# The analysis package, for this file and for every script the rules run.
sys.path.insert(0, str(ROOT))
os.environ["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT), os.environ.get("PYTHONPATH")]))

configfile: "workflow/config/default.yaml"
configfile: f"workflow/config/profiles/{config['profile']}.yaml"

PROFILE = config["profile"]
R = f"{config['results']}/{PROFILE}"  # every output of this profile lands here
PY = "/usr/bin/python3"            # Debian's interpreter (the one on PATH cannot see numpy & co.)


from analysis.ensemble import case_tag


def case_name(case):
    """File-name form of a configured case, as in SPEC section 7: up20_eps0.95."""
    return case_tag(case["up"], case["eps"])


MD_CASES = {case_name(c): c for c in config["md"]["cases"]}
CONT1D_CASES = {case_name(c): c for c in config["continuum_1d"]["cases"]}
CONT2D_CASES = {case_name(c): c for c in config["continuum_2d"]["cases"]}
INELASTIC_CASES = {case_name(c): c for c in config["inelastic_1d"]["cases"]}
MEMBERS = list(range(config["md"]["members"]))

wildcard_constraints:
    case=r"up[0-9.]+_eps[0-9.]+",
    member=r"[0-9]+",


def member_seed(case, member):
    """Seed of one MD member: the first 8 hex digits of SHA-256("md/<case>/<member>"), so seeds are
    deterministic, distinct across cases and members, and independent of the profile."""
    return int(hashlib.sha256(f"md/{case}/{member}".encode()).hexdigest()[:8], 16)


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

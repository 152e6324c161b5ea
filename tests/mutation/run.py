#!/usr/bin/python3
"""Mutation check of the analysis tests: seeds each plausible bug of analysis_mutants.py (a wrong
factor, sign, window, a misprinted formula of the paper), one at a time, into a scratch git worktree
of HEAD and runs the analysis tests there; a mutant the tests do not catch is reported SURVIVED.

Usage: /usr/bin/python3 tests/mutation/run.py [ID ...]   (default: all; needs build/ for the engines)
Prints one tab-separated line per mutant: id, file:line, killed/SURVIVED/error, what it does, failing
tests. The tests run once without a mutant first and must pass; "killed" means a named test failed
("error": pytest stopped otherwise, e.g. an import error). A mutant whose text no longer occurs exactly
once (the code moved on) is reported as stale. The scratch worktree is removed on exit or Ctrl-C
(after a kill -9: `git worktree prune`).
"""
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(HERE))
from analysis_mutants import M  # noqa: E402


def main(selected):
    with tempfile.TemporaryDirectory() as scratch:
        work = Path(scratch) / "tree"
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", "-q", str(work), "HEAD"], check=True)
        try:
            (work / "build").symlink_to(ROOT / "build")
            tests = sorted(str(p.relative_to(work)) for p in (work / "tests" / "python").glob("test_analysis_*.py"))
            def pytest():
                run = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", *tests],
                                     cwd=work, capture_output=True, text=True, env={**os.environ, "MPLBACKEND": "Agg"})
                return run, sorted({f.split("::")[-1] for f in re.findall(r"^FAILED (\S+)", run.stdout, re.M)})
            base, _ = pytest()
            if base.returncode != 0:  # a mutant is caught only against a green baseline
                print("the analysis tests fail without any mutant: fix that first", file=sys.stderr)
                return 2
            survived = 0
            for mid, name, old, new, note in M:
                if selected and mid not in selected:
                    continue
                path = work / "analysis" / name
                src = path.read_text()
                if src.count(old) != 1:
                    print(f"{mid}\t{name}\tstale\t{note}\t(text found {src.count(old)} times)", flush=True)
                    continue
                line = src[:src.index(old)].count("\n") + 1
                path.write_text(src.replace(old, new))
                run, failed = pytest()
                path.write_text(src)
                # killed: a named test fails; an error (import, collection, crash) is not a kill
                status = "killed" if run.returncode == 1 and failed else ("SURVIVED" if run.returncode == 0 else "error")
                survived += status == "SURVIVED"
                print(f"{mid}\t{name}:{line}\t{status}\t{note}\t{' '.join(failed)}", flush=True)
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(work)])
    return 1 if survived else 0


if __name__ == "__main__":
    sys.exit(main(set(sys.argv[1:])))

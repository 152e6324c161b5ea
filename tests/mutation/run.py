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
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from analysis_mutants import M  # noqa: E402
from harness import ROOT, pytest, run_mutants, scratch_worktree, test_files  # noqa: E402


def main(selected):
    with scratch_worktree() as (_, work):
        (work / "build").symlink_to(ROOT / "build")
        tests = test_files(work, "test_analysis_*.py")
        base, _ = pytest(work, tests)
        if base.returncode != 0:  # a mutant is caught only against a green baseline
            print("the analysis tests fail without any mutant: fix that first", file=sys.stderr)
            return 2

        def check():
            # killed: a named test fails; an error (import, collection, crash) is not a kill
            done, failed = pytest(work, tests)
            return ("killed" if done.returncode == 1 and failed else
                    ("SURVIVED" if done.returncode == 0 else "error")), failed
        return run_mutants(M, selected, work / "analysis", check)


if __name__ == "__main__":
    sys.exit(main(set(sys.argv[1:])))

#!/usr/bin/python3
"""Mutation check of the MD engine's tests: seeds each plausible bug of md_mutants.py (the collision
rule, the collision, prediction, sampling, set-up), one at a time, into a scratch git worktree of
HEAD, rebuilds granular-md, granular-continuum and test_md there (one compile job) and runs the engine's C++ tests and its
Python tests (tests/python/test_md_*.py); a mutant they do not catch is reported SURVIVED. The
unmutated tree must build and pass first. A test run that hangs (past 120 s, 180 s) or crashes counts
as caught, and says so ("(hang)"); a mutant that does not compile is reported "error". The scratch
worktree is removed on exit or Ctrl-C (after a kill -9: `git worktree prune`).

Usage: /usr/bin/python3 tests/mutation/run_md.py [ID ...]   (default: all; 20-40 s per mutant)
Prints one tab-separated line per mutant: id, file:line, killed/SURVIVED, what it does, what caught it.
"""
import re
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from harness import pytest, run, run_mutants, scratch_worktree, test_files  # noqa: E402
from md_mutants import M  # noqa: E402


def main(selected):
    with scratch_worktree() as (scratch, work):
        build = scratch / "build"
        subprocess.run(["cmake", "-S", str(work), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release"], check=True,
                       capture_output=True)
        (work / "build").symlink_to(build)
        py_tests = test_files(work, "test_md_*.py")
        make = ["make", "-C", build, "-j1", "granular-md", "granular-continuum", "test_md"]  # (an MD output test also runs granular-continuum)
        made = run(make, work, 1800)
        if made is None or made.returncode != 0:
            print("the unmutated engine does not build", file=sys.stderr)
            return 2
        gtest = run([build / "bin" / "test_md"], work, 120)
        py, _ = pytest(work, py_tests, 180)
        if gtest is None or gtest.returncode != 0 or py is None or py.returncode != 0:
            print("the MD tests fail without any mutant: fix that first", file=sys.stderr)
            return 2

        def check():
            made = run(make, work, 900)
            if made is None or made.returncode != 0:  # (not a test's catch)
                return "error", ["build error"]
            caught = []
            gtest = run([build / "bin" / "test_md"], work, 120)
            if gtest is None:
                caught.append("test_md (hang)")
            elif gtest.returncode != 0:
                caught += sorted(set(re.findall(r"^\[  FAILED  \] (\w+\.\w+)", gtest.stdout, re.M)))[:6] or ["test_md"]
            py, failed = pytest(work, py_tests, 180, errors=True)
            if py is None:
                caught.append("pytest (hang)")
            elif py.returncode != 0:
                caught += failed[:6] or ["pytest"]
            return ("killed" if caught else "SURVIVED"), caught
        return run_mutants(M, selected, work / "engines" / "md", check)


if __name__ == "__main__":
    sys.exit(main(set(sys.argv[1:])))

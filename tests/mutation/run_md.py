#!/usr/bin/python3
"""Mutation check of the MD engine's tests: seeds each plausible bug of md_mutants.py (the collision
rule, the collision, prediction, sampling, set-up), one at a time, into a scratch git worktree of
HEAD, rebuilds granular-md and test_md there (one compile job) and runs the engine's C++ tests and its
Python tests (tests/python/test_md_*.py); a mutant they do not catch is reported SURVIVED. The
unmutated tree must build and pass first. A test run that hangs (past 120 s, 180 s) or crashes counts
as caught, and says so ("(hang)"); a mutant that does not compile is reported "error". The scratch
worktree is removed on exit or Ctrl-C (after a kill -9: `git worktree prune`).

Usage: /usr/bin/python3 tests/mutation/run_md.py [ID ...]   (default: all; 20-40 s per mutant)
Prints one tab-separated line per mutant: id, file:line, killed/SURVIVED, what it does, what caught it.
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
from md_mutants import M  # noqa: E402


def run(cmd, cwd, timeout):
    try:
        return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout,
                              env={**os.environ, "MPLBACKEND": "Agg"})
    except subprocess.TimeoutExpired:
        return None


def main(selected):
    with tempfile.TemporaryDirectory() as scratch:
        work, build = Path(scratch) / "tree", Path(scratch) / "build"
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", "-q", str(work), "HEAD"], check=True)
        try:
            subprocess.run(["cmake", "-S", str(work), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release"], check=True,
                           capture_output=True)
            (work / "build").symlink_to(build)
            py_tests = sorted(str(p.relative_to(work)) for p in (work / "tests" / "python").glob("test_md_*.py"))
            made = run(["make", "-C", str(build), "-j1", "granular-md", "test_md"], work, 1800)
            if made is None or made.returncode != 0:
                print("the unmutated engine does not build", file=sys.stderr)
                return 2
            gtest = run([str(build / "bin" / "test_md")], work, 120)
            pytest = run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", *py_tests], work, 180)
            if gtest is None or gtest.returncode != 0 or pytest is None or pytest.returncode != 0:
                print("the MD tests fail without any mutant: fix that first", file=sys.stderr)
                return 2
            survived = 0
            for mid, name, old, new, note in M:
                if selected and mid not in selected:
                    continue
                path = work / "engines" / "md" / name
                src = path.read_text()
                if src.count(old) != 1:
                    print(f"{mid}\t{name}\tstale\t{note}\t(text found {src.count(old)} times)", flush=True)
                    continue
                line = src[:src.index(old)].count("\n") + 1
                path.write_text(src.replace(old, new))
                caught = []
                made = run(["make", "-C", str(build), "-j1", "granular-md", "test_md"], work, 900)
                if made is None or made.returncode != 0:  # (not a test's catch: reported as "error")
                    caught = ["build error"]
                else:
                    gtest = run([str(build / "bin" / "test_md")], work, 120)
                    if gtest is None:
                        caught.append("test_md (hang)")
                    elif gtest.returncode != 0:
                        caught += sorted(set(re.findall(r"^\[  FAILED  \] (\w+\.\w+)", gtest.stdout, re.M)))[:6] or ["test_md"]
                    pytest = run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", *py_tests], work, 180)
                    if pytest is None:
                        caught.append("pytest (hang)")
                    elif pytest.returncode != 0:
                        caught += sorted({f.split("::")[-1] for f in
                                          re.findall(r"^(?:FAILED|ERROR) (\S+)", pytest.stdout, re.M)})[:6] or ["pytest"]
                path.write_text(src)
                status = "error" if caught == ["build error"] else ("killed" if caught else "SURVIVED")
                survived += not caught
                print(f"{mid}\t{name}:{line}\t{status}\t{note}\t{' '.join(caught)}", flush=True)
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(work)])
    return 1 if survived else 0


if __name__ == "__main__":
    sys.exit(main(set(sys.argv[1:])))

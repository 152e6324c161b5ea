"""What the mutation checks (run.py, run_md.py) share: a scratch git worktree of HEAD, the loop that
seeds one mutant at a time into it, and running pytest there."""
import contextlib
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


@contextlib.contextmanager
def scratch_worktree():
    """A scratch directory holding a worktree of HEAD at <scratch>/tree, removed on exit or Ctrl-C
    (after a kill -9: `git worktree prune`)."""
    with tempfile.TemporaryDirectory() as scratch:
        work = Path(scratch) / "tree"
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", "-q", str(work), "HEAD"], check=True)
        try:
            yield Path(scratch), work
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(work)])


def run(cmd, cwd, timeout=None):
    """The finished process (text output captured), or None if it ran past timeout seconds."""
    try:
        return subprocess.run([str(c) for c in cmd], cwd=cwd, capture_output=True, text=True, timeout=timeout,
                              env={**os.environ, "MPLBACKEND": "Agg"})
    except subprocess.TimeoutExpired:
        return None


def pytest(work, tests, timeout=None, errors=False):
    """pytest on the given files in work: the process (None: timed out) and the names of the failed
    tests (errors: and of those that stopped with an error)."""
    done = run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", *tests], work, timeout)
    kinds = "(?:FAILED|ERROR)" if errors else "FAILED"
    failed = [] if done is None else sorted({f.split("::")[-1] for f in re.findall(rf"^{kinds} (\S+)", done.stdout, re.M)})
    return done, failed


def test_files(work, pattern):
    return sorted(str(p.relative_to(work)) for p in (work / "tests" / "python").glob(pattern))


def run_mutants(mutants, selected, directory, check) -> int:
    """Seeds each selected mutant (id, file under directory, text, its mutant, note) alone and calls
    check(), which returns (status, what caught it); prints one tab-separated line per mutant. A mutant
    whose text no longer occurs exactly once (the code moved on) is reported stale. Returns 1 if any
    SURVIVED, else 0."""
    survived = 0
    for mid, name, old, new, note in mutants:
        if selected and mid not in selected:
            continue
        path = directory / name
        src = path.read_text()
        if src.count(old) != 1:
            print(f"{mid}\t{name}\tstale\t{note}\t(text found {src.count(old)} times)", flush=True)
            continue
        line = src[:src.index(old)].count("\n") + 1
        path.write_text(src.replace(old, new))
        try:
            status, caught = check()
        finally:
            path.write_text(src)
        survived += status == "SURVIVED"
        print(f"{mid}\t{name}:{line}\t{status}\t{note}\t{' '.join(caught)}", flush=True)
    return 1 if survived else 0

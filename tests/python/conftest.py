"""Shared fixtures: where the engines were built, and a scratch directory per test."""
from pathlib import Path
import subprocess

import pytest

ROOT = Path(__file__).resolve().parents[2]
BIN = ROOT / "build" / "bin"


@pytest.fixture(scope="session")
def bin_dir() -> Path:
    if not BIN.is_dir():
        pytest.fail(f"{BIN} missing: build first (scripts/bootstrap)")
    return BIN


def run(cmd, **kw):
    """Run a command, returning the CompletedProcess (text mode, captured)."""
    return subprocess.run([str(c) for c in cmd], capture_output=True, text=True, **kw)

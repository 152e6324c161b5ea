"""Provenance of workflow artifacts: the git commit, the configuration, package versions and checksums.

Debian's xarray reports its version as "999", so package versions come from dpkg-query.
"""
from __future__ import annotations

import hashlib
import json
import subprocess
from pathlib import Path

PACKAGES = ("snakemake", "python3-numpy", "python3-scipy", "python3-xarray", "python3-h5py", "python3-h5netcdf",
            "python3-matplotlib", "libhdf5-dev", "libeigen3-dev", "g++")


def git_commit(root: str | Path = ".") -> str:
    """HEAD of the repository, with "-dirty" when tracked files differ from it."""
    try:
        head = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True, text=True,
                              check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no", "--",
                                "engines", "analysis", "workflow", "CMakeLists.txt"],
                               capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"
    return head + ("-dirty" if dirty else "")


def sha256(path: str | Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def config_digest(config: dict) -> str:
    """A short checksum of a configuration (sorted JSON), quoted in every generated file's header."""
    return hashlib.sha256(json.dumps(config, sort_keys=True, default=str).encode()).hexdigest()[:12]


def package_versions(packages=PACKAGES) -> dict[str, str]:
    out = {}
    for p in packages:
        r = subprocess.run(["dpkg-query", "-W", "-f=${Version}", p], capture_output=True, text=True)
        out[p] = r.stdout.strip() if r.returncode == 0 else "not installed"
    return out


def manifest(artifacts, inputs, config: dict, profile: str, root: str | Path = ".") -> dict:
    """Everything a reader needs to trust an artifact: commit, configuration, packages, and the
    SHA-256 of every artifact and of every raw input it was derived from."""
    root = Path(root)

    def entry(p):
        p = Path(p)
        return {"path": str(p), "bytes": p.stat().st_size, "sha256": sha256(p)}

    return {
        "git_commit": git_commit(root),
        "profile": profile,
        "config_sha256": config_digest(config),
        "config": config,
        "packages": package_versions(),
        "artifacts": [entry(p) for p in sorted(map(str, artifacts))],
        "inputs": [entry(p) for p in sorted(map(str, inputs))],
    }

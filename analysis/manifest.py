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
                                "engines", "analysis", "workflow", "CMakeLists.txt", "cmake"],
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
    """A short checksum of a configuration (sorted JSON), quoted in every generated file's header; without
    its `results` key, which says where the products go, not what they are."""
    what = {k: v for k, v in config.items() if k != "results"}
    return hashlib.sha256(json.dumps(what, sort_keys=True, default=str).encode()).hexdigest()[:12]


# Root attributes of an engine run that describe that one run, not the case or the ensemble: a
# product derived from several runs must not carry the first run's (its manifest checksums them).
RUN_STATISTICS = ("source", "out", "counts_note", "progress", "timing", "wall_seconds", "setup_seconds",
                  "simulation_seconds", "simulation_cpu_seconds", "events_per_second", "collisions_per_second",
                  "collisions_per_cpu_second", "n_events", "n_collisions", "n_inelastic_collisions",
                  "n_cell_crossings", "n_piston_hits", "n_wall_hits", "n_stale_events", "regrids", "cell_size_initial",
                  "cell_size_final", "cells_x", "cells_y",
                  "max_overlap", "steps", "cell_updates", "cell_updates_per_second")
DATA_SUFFIXES = (".h5", ".nc", ".json", ".tsv")


def engines_of(paths) -> str:
    """The engines behind data files, "granular-md 0.1.0 (git <commit>)" once per distinct build: from an
    engine run's root attributes (engine, version, git_commit), and through derived products from
    their own record (the "engines" of their stamp)."""
    import h5py
    seen = []

    def add(entries):
        seen.extend(e for e in entries if e and e not in seen)

    for p in map(Path, paths):
        if not p.is_file():
            continue
        if p.suffix == ".json":
            record = json.loads(p.read_text())
            if isinstance(record, dict) and isinstance(record.get("provenance"), dict):
                add(record["provenance"].get("engines", "").split("; "))
            continue
        if p.suffix not in (".h5", ".nc"):
            continue
        with h5py.File(p, "r") as f:
            a = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f.attrs.items()}
        if "engines" in a:
            add(str(a["engines"]).split("; "))
        elif "engine" in a:
            add([f"{a['engine']} {a.get('version', '?')} (git {a.get('engine_git_commit', a.get('git_commit', '?'))})"])
    return "; ".join(seen)


def stamp(inputs, config: dict, produced_by: str, root: str | Path = ".") -> dict:
    """The provenance every derived product carries (netCDF root attributes, a JSON "provenance"
    entry): the commit of the code that made it, the profile and the checksum of its configuration
    (manifest.json holds the configuration itself), the script, its data inputs and their engines."""
    data = sorted(str(p) for p in inputs if str(p).endswith(DATA_SUFFIXES))
    return {"git_commit": git_commit(root), "profile": str(config.get("profile")),
            "config_sha256": config_digest(config), "produced_by": produced_by,
            "inputs": ",".join(data), "engines": engines_of(data)}


def markdown_footer(provenance: dict | None) -> str:
    """The closing lines of a Markdown product: what made it, from which commit and configuration."""
    if not provenance:
        return ""
    return (f"\n---\nProduced by `{provenance['produced_by']}` at git commit {provenance['git_commit']}, profile "
            f"{provenance['profile']} (config sha256 {provenance['config_sha256']}); engines: "
            f"{provenance['engines'] or 'none'}.\n")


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

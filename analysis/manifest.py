"""Provenance of workflow artifacts: the git commit, the configuration, package versions and checksums.

The same inputs give the same bytes: the engines run with ``--timing off`` (wall-clock times go to
Snakemake's benchmark files instead), derived netCDF files are written canonically (analysis.io) and
dates in PDFs are the commit's. A manifest therefore confirms a reproduction checksum by checksum,
except for the products that quote the run's own compute time (TIMED, marked ``"timed": true``).
``/usr/bin/python3 -m analysis.manifest A.json B.json`` compares two manifests that way.

Debian's xarray reports its version as "999", so package versions come from dpkg-query.
"""
from __future__ import annotations

import hashlib
import json
import subprocess
import sys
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
                  "max_overlap", "steps", "cell_updates", "cell_updates_per_second", "threads", "threads_used")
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


# Products that quote the compute time of the run's engine jobs (summary's core hours, and the
# manuscript's numbers from it): they differ between two runs of the same inputs.
TIMED = ("summary.json", "summary.md", "manuscript/numbers.tex", "manuscript/numbers_table.tex",
         "manuscript/reproduction.pdf",
         "resolution/study.nc", "resolution/convergence.json", "resolution/convergence.md")  # (the runs' wall times)


def timed(path: str | Path) -> bool:
    return any(str(path).endswith("/" + name) for name in TIMED)


def differences(a: dict, b: dict) -> list[str]:
    """What two manifests of the same profile disagree on: a file listed in one only, or with other bytes
    (the TIMED products excepted), one line each."""
    out = []
    for kind in ("artifacts", "inputs"):
        left = {e["path"]: e["sha256"] for e in a[kind]}
        right = {e["path"]: e["sha256"] for e in b[kind]}
        out += [f"{kind}: {p} only in the first" for p in sorted(set(left) - set(right))]
        out += [f"{kind}: {p} only in the second" for p in sorted(set(right) - set(left))]
        out += [f"{kind}: {p} differs" for p in sorted(set(left) & set(right))
                if left[p] != right[p] and not timed(p)]
    return out


def manifest(artifacts, inputs, config: dict, profile: str, root: str | Path = ".") -> dict:
    """Everything a reader needs to trust an artifact: commit, configuration, packages, and the
    SHA-256 of every artifact and of every raw input it was derived from."""
    root = Path(root)

    def entry(p):
        p = Path(p)
        return {"path": str(p), "bytes": p.stat().st_size, "sha256": sha256(p), **({"timed": True} if timed(p) else {})}

    return {
        "git_commit": git_commit(root),
        "profile": profile,
        "config_sha256": config_digest(config),
        "config": config,
        "packages": package_versions(),
        "artifacts": [entry(p) for p in sorted(map(str, artifacts))],
        "inputs": [entry(p) for p in sorted(map(str, inputs))],
    }


def main(argv) -> int:
    if len(argv) != 2:
        print("usage: /usr/bin/python3 -m analysis.manifest A/manifest.json B/manifest.json", file=sys.stderr)
        return 2
    a, b = (json.loads(Path(p).read_text()) for p in argv)
    found = differences(a, b)
    for line in found:
        print(f"manifest: {line}", file=sys.stderr)
    n = sum(len(a[k]) for k in ("artifacts", "inputs"))
    print(f"manifest: {n - len(found)} of {n} files the same" + (" (but the timed products)" if not found else ""),
          file=sys.stderr)
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

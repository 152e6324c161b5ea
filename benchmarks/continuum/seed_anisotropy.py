#!/usr/bin/python3
"""Shape of the 2D continuum's incoming seed along its path (SPEC section 9): for each run and snapshot,
in bands of x between the inflow (x = L) and the front, the RMS of ρ/ρ̄ − 1 (ρ̄ the mean over y at each x)
and its autocorrelation at the same lags along x (the stream) and along y.

The seed is piecewise constant on square 0.5 λ1 cells fixed in the gas (problems/perturbation.hpp), so
an undamaged seed has the same correlation along x and y: 1 − lag/0.5 for lags below 0.5 λ1, 0 beyond.
A correlation along x above that along y is the seed stretched along the stream on its way in.

Usage: seed_anisotropy.py RUN.h5 ...   (e.g. results/resolution/runs/res2d/up20_*_hybrid_s1.h5)
"""
import sys
from pathlib import Path

import numpy as np
import xarray as xr

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from analysis import io  # noqa: E402

LAGS = (0.25, 0.5)  # λ1
BAND = 2.5  # λ1: width of the bands of x along the path
MARGIN = 1.0  # λ1 kept clear of the front and of the inflow face


def correlation(fluctuation: xr.DataArray, dim: str, lag: float) -> float:
    """Autocorrelation of a zero-mean field at ``lag`` along ``dim`` (nearest whole number of cells)."""
    step = float(fluctuation[dim].diff(dim).mean())
    cells = max(1, int(round(lag / step)))
    shifted = fluctuation.shift({dim: -cells})
    return float((fluctuation * shifted).mean() / (fluctuation**2).mean())


def bands(snapshot: xr.Dataset, front: float):
    """(x_lo, x_hi) bands of width BAND from the inflow towards the front."""
    x_hi = float(snapshot.x.max()) - MARGIN
    while x_hi - BAND >= front + MARGIN:
        yield x_hi - BAND, x_hi
        x_hi -= BAND


def rows(path: str):
    profiles = io.open_group(path)
    for snapshot in io.open_snapshots(path):
        t = snapshot.attrs["time"]
        front = float(profiles.front.interp(time=t))
        for lo, hi in bands(snapshot, front):
            rho = snapshot.density.sel(x=slice(lo, hi))
            fluctuation = rho / rho.mean("y") - 1
            fluctuation = fluctuation - fluctuation.mean()
            yield dict(run=Path(path).stem, dx=float(snapshot.attrs["dx"]), time=t, x_lo=lo, x_hi=hi,
                       rms=float(fluctuation.std()),
                       **{f"C_{d}({lag:g})": correlation(fluctuation, d, lag) for lag in LAGS for d in ("x", "y")})


def main(paths):
    table = [r for p in paths for r in rows(p)]
    keys = list(table[0])
    print("| " + " | ".join(keys) + " |")
    print("|" + " --- |" * len(keys))
    for r in table:
        print("| " + " | ".join(f"{v:.3g}" if isinstance(v, float) else str(v) for v in r.values()) + " |")


if __name__ == "__main__":
    main(sys.argv[1:])

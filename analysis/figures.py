"""Figures of SPEC section 6, drawn from reduced fields and analysis products (never from constants).

Every figure is a function ``figN_...(inputs..., style)`` returning (matplotlib Figure, xarray Dataset of
the data drawn), so the workflow can write PNG + PDF and the data behind each figure, at screen size or
at the paper's layout (``style="manuscript"``: 0.5 of a 6.5 in line per panel, 8 pt fonts).
Piston frame throughout: x (distance from the piston face, λ1) horizontal, t vertical. Characteristics in
the paper's colours: particle paths P white, C+ black, C- blue.
"""
from __future__ import annotations

from contextlib import contextmanager
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

COLOURS = {"particle_path": "white", "c_plus": "black", "c_minus": "tab:blue"}
LINE_WIDTH_IN = 6.5  # the paper's text width; a panel is half of it
STYLES = {
    "screen": {"font.size": 10, "panel": (4.6, 3.6), "dpi": 150},
    "manuscript": {"font.size": 8, "panel": (0.5 * LINE_WIDTH_IN, 0.5 * LINE_WIDTH_IN * 0.8), "dpi": 300},
}
LABELS = {"T": r"$T/T_1$", "density": r"$\rho/\rho_1$", "p": r"$p/p_1$", "pxx": r"$p_{xx}/p_1$"}


@contextmanager
def style(name: str):
    s = STYLES[name]
    with plt.rc_context({"font.size": s["font.size"], "axes.titlesize": s["font.size"],
                         "axes.labelsize": s["font.size"], "legend.fontsize": s["font.size"] - 1,
                         "xtick.labelsize": s["font.size"] - 1, "ytick.labelsize": s["font.size"] - 1,
                         "savefig.dpi": s["dpi"], "figure.dpi": 100, "pdf.fonttype": 42}):
        yield s


def panels(nrows: int, ncols: int, style_name: str, **kw):
    w, h = STYLES[style_name]["panel"]
    return plt.subplots(nrows, ncols, figsize=(w * ncols, h * nrows), squeeze=False, constrained_layout=True, **kw)


def xt_map(ax, field: xr.DataArray, name: str, log: bool = False, vmin=None, vmax=None, cmap="inferno",
           x_max: float | None = None, colorbar: bool = True):
    """A field on (time, x) as an x-t map: x horizontal, t vertical, colour bar with units."""
    f = field.transpose("time", "x")
    if x_max is not None:
        f = f.sel(x=slice(None, x_max))
    values = f.values.astype(float)
    finite = values[np.isfinite(values) & (values > 0 if log else True)]
    if finite.size == 0:
        finite = np.array([1.0])
    vmin = vmin if vmin is not None else (np.nanpercentile(finite, 1) if log else np.nanmin(finite))
    vmax = vmax if vmax is not None else np.nanpercentile(finite, 99.5)
    norm = LogNorm(max(vmin, 1e-3), max(vmax, 1e-3 * 10)) if log else None
    mesh = ax.pcolormesh(f.x, f.time, np.ma.masked_invalid(values), shading="nearest", cmap=cmap, norm=norm,
                         vmin=None if log else vmin, vmax=None if log else vmax, rasterized=True)
    ax.set_xlabel(r"$x/\lambda_1$ (piston frame)")
    ax.set_ylabel(r"$t\,u_{rms,1}/\lambda_1$")
    ax.set_xlim(0, float(f.x.max()) if x_max is None else x_max)
    ax.set_ylim(float(f.time.min()), float(f.time.max()))
    if colorbar:
        ax.figure.colorbar(mesh, ax=ax, label=LABELS.get(name, name), pad=0.01)
    return mesh


def overlay(ax, curves: xr.DataArray | None, kind: str, lw: float = 0.8, **kw):
    """Curves x(curve, time) (particle paths, C+ or C-) drawn over an x-t map in the paper's colours."""
    if curves is None or curves.size == 0:
        return
    dim = [d for d in curves.dims if d != "time"][0]
    for i in range(curves.sizes[dim]):
        c = curves.isel({dim: i})
        ax.plot(c.values, c.time.values, color=COLOURS[kind], lw=lw, **kw)


def save(fig, stem: str | Path, data: xr.Dataset, formats=("png", "pdf")) -> list[Path]:
    """Write the figure in each format and the data behind it as <stem>.nc (h5netcdf)."""
    stem = Path(stem)
    stem.parent.mkdir(parents=True, exist_ok=True)
    out = []
    for ext in formats:
        p = stem.with_suffix(f".{ext}")
        tmp = p.with_name(p.stem + ".tmp." + ext)
        fig.savefig(tmp, metadata={"Creator": "granular-shocks workflow"} if ext == "pdf" else None)
        tmp.replace(p)
        out.append(p)
    if data is not None:
        p = stem.with_suffix(".nc")
        tmp = p.with_name(p.name + ".tmp")
        data.to_netcdf(tmp, engine="h5netcdf", invalid_netcdf=True)
        tmp.replace(p)
        out.append(p)
    plt.close(fig)
    return out

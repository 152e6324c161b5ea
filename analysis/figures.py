"""Figures of SPEC section 6, drawn from reduced fields and analysis products (never from constants).

Every figure is a function ``figN_...(inputs..., style)`` returning (matplotlib Figure, xarray Dataset of
the data drawn), so the workflow can write PNG + PDF and the data behind each figure, at screen size or
at the paper's layout (``style="manuscript"``: 0.5 of a 6.5 in line per panel, 8 pt fonts).
Each figure is declared (name, inputs, draw call, caption) in analysis/figure_registry.py.
Piston frame throughout: x (distance from the piston face, λ1) horizontal, t vertical. Characteristics in
the paper's colours: particle paths P white, C+ black, C- blue. Every curve has a legend entry, and keys sit
below the panels (``figure_key``, ``legend_below``) wherever a legend inside could hide data; times carry
their unit λ1/u_rms1 (``time_title``).
"""
from __future__ import annotations

from contextlib import contextmanager
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402
from matplotlib.colors import ListedColormap, LogNorm  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter  # noqa: E402
from matplotlib.transforms import ScaledTranslation  # noqa: E402

from . import closures, diagnostics, records  # noqa: E402
from .instability import PLANAR_WINDOW  # noqa: E402
from .io import replacing, write_netcdf  # noqa: E402

PLANAR_START = PLANAR_WINDOW[0]

COLOURS = {"particle_path": "white", "c_plus": "black", "c_minus": "cyan"}  # C-: a light blue that shows on dark maps
FRONT = dict(color="lime", ls="--", lw=1.2)  # the shock front x_s on x-t maps
OVERLAY_NAMES = {"particle_path": "P", "c_plus": "C+", "c_minus": "C-"}
OVERLAY_LABELS = {"particle_path": r"P: particle paths, $dx/dt = u$", "c_plus": r"C+: $dx/dt = u + c$",
                  "c_minus": r"C-: $dx/dt = u - c$"}
KEY_FACE = "0.6"  # a mid grey behind keys of white, black and blue lines, so that all three show
LINE_WIDTH_IN = 6.5  # the paper's text width; a panel is half of it
STYLES = {
    "screen": {"font.size": 10, "panel": (4.6, 3.6), "dpi": 200},
    "manuscript": {"font.size": 8, "panel": (0.5 * LINE_WIDTH_IN, 0.5 * LINE_WIDTH_IN * 0.8), "dpi": 300},
}
LABELS = {"T": r"$T/T_1$", "density": r"$\rho/\rho_1$", "p": r"$p/p_1$", "pxx": r"$p_{xx}/p_1$",
          "p_over_ram": r"$p/(\rho_1 u_p^2)$"}
TIME_UNIT = r"\lambda_1/u_{rms,1}"  # SPEC section 1
SPEED_UNIT = r"u_{rms,1}"


@contextmanager
def style(name: str):
    s = STYLES[name]
    with plt.rc_context({"font.size": s["font.size"], "axes.titlesize": s["font.size"],
                         "axes.labelsize": s["font.size"], "legend.fontsize": s["font.size"] - 1,
                         "xtick.labelsize": s["font.size"] - 1, "ytick.labelsize": s["font.size"] - 1,
                         "savefig.dpi": s["dpi"], "figure.dpi": 100, "pdf.fonttype": 42}):
        yield s


PAPER_WINDOW = 6.0  # the paper's figures end at t = 6; longer runs (SPEC section 8) are cut there


def paper_window(obj, t_max: float = PAPER_WINDOW):
    """``obj`` (a Dataset, DataArray, or a diagnostics record or dict of them) cut to time ≤ t_max."""
    if isinstance(obj, records.Record):
        return records.updated(obj, **{k: paper_window(v, t_max) for k, v in obj.items()
                                        if isinstance(v, (xr.Dataset, xr.DataArray, records.Record))})
    if isinstance(obj, dict):
        return {k: paper_window(v, t_max) for k, v in obj.items()}
    if isinstance(obj, (xr.Dataset, xr.DataArray)) and "time" in obj.dims:
        return obj.sel(time=slice(None, t_max + 1e-9))
    return obj


def panels(nrows: int, ncols: int, style_name: str, **kw):
    """A grid of panels; at the manuscript's layout a row never exceeds the line width."""
    w, h = STYLES[style_name]["panel"]
    scale = min(1.0, LINE_WIDTH_IN / (w * ncols)) if style_name == "manuscript" else 1.0
    return plt.subplots(nrows, ncols, figsize=(w * ncols * scale, h * nrows * scale), squeeze=False,
                        constrained_layout=True, **kw)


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


def front_line(ax, d: dict):
    """The shock front x_s(t) of a case's diagnostics on an x-t map."""
    ax.plot(d["shock_front"], d["shock_front"].time, **FRONT)


def front_handle():
    return Line2D([], [], **FRONT, label=r"shock front $x_s$")


def overlay_handles(kinds=("particle_path", "c_plus", "c_minus"), **kw) -> list:
    """Legend entries for the overlay() curves of each kind (put them on a KEY_FACE background: P is white)."""
    kw.setdefault("lw", 1.5)
    return [Line2D([], [], color=COLOURS[k], label=OVERLAY_LABELS[k], **kw) for k in kinds]


def time_title(t: float, prefix: str = "") -> str:
    """A time in the units of SPEC section 1, for panel titles: 't = 2 λ1/u_rms,1'."""
    return prefix + rf"$t = {t:g}\,{TIME_UNIT}$"


def _fitting_legend(make, width_in: float, ncol: int):
    """The legend make(ncol) with the most columns (at most ncol) that is no wider than width_in."""
    renderer = None
    for n in range(max(ncol, 1), 0, -1):
        leg = make(n)
        renderer = renderer or leg.figure.canvas.get_renderer()
        if n == 1 or leg.get_window_extent(renderer).width / leg.figure.dpi <= width_in:
            return leg, renderer
        leg.remove()


def figure_key(fig, handles, ncol: int = 3, **kw):
    """A key for the whole figure in a strip below the panels: the figure grows by the key's height and the
    (constrained) layout keeps the panels above it, so the key hides no data."""
    def make(n):
        leg = fig.legend(handles=handles, loc="lower center", bbox_to_anchor=(0.5, 0.0), ncol=n, framealpha=1, **kw)
        leg.set_in_layout(False)
        return leg
    leg, renderer = _fitting_legend(make, fig.get_figwidth(), ncol)
    key = leg.get_window_extent(renderer).height / fig.dpi + 0.05
    height = fig.get_figheight()
    fig.set_figheight(height + key)
    fig.get_layout_engine().set(rect=(0, key / (height + key), 1, 1 - key / (height + key)))
    return leg


def legend_below(ax, ncol: int = 1, handles=None, **kw):
    """The axes' legend under its x label, inside the (constrained) layout, so that it hides no data."""
    fig = ax.figure
    renderer = fig.canvas.get_renderer()
    below = (ax.get_window_extent(renderer).y0 - ax.get_tightbbox(renderer).y0) / fig.dpi  # ticks and x label
    where = ax.transAxes + ScaledTranslation(0, -below - 0.05, fig.dpi_scale_trans)
    handles, labels = (handles, [h.get_label() for h in handles]) if handles else ax.get_legend_handles_labels()

    def make(n):
        return ax.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.0), bbox_transform=where,
                         ncol=n, **kw)
    return _fitting_legend(make, fig.get_figwidth() / ax.get_subplotspec().get_gridspec().ncols, ncol)[0]


def save(fig, stem: str | Path, data: xr.Dataset, formats=("png", "pdf")) -> list[Path]:
    """Write the figure in each format and the data behind it as <stem>.nc (h5netcdf). The PNG and PDF
    carry the data's provenance (commit, profile, configuration digest) in their own metadata."""
    stem = Path(stem)
    stem.parent.mkdir(parents=True, exist_ok=True)
    attrs = data.attrs if data is not None else {}
    origin = "; ".join(f"{k} {attrs[k]}" for k in ("git_commit", "profile", "config_sha256") if k in attrs)
    metadata = {"png": {"Software": "granular-shocks workflow", "Description": origin},
                "pdf": {"Creator": "granular-shocks workflow", "Subject": origin}}
    out = []
    for ext in formats:
        p = stem.with_name(f"{stem.name}.{ext}")
        with replacing(p) as tmp:
            fig.savefig(tmp, format=ext, metadata=metadata.get(ext))
        out.append(p)
    if data is not None:
        out.append(write_netcdf(data, stem.with_name(stem.name + ".nc"), invalid_netcdf=True))
    plt.close(fig)
    return out


# --------------------------------------------------------------------------------------------------
# Helpers shared by the figures


def x_extent(*diags, factor: float = 2.5, minimum: float = 12.0) -> float:
    """Width of an x-t map: a few times the furthest the front gets from the piston."""
    reach = [d["x_s_max"] for d in diags if d is not None and np.isfinite(d.get("x_s_max", np.nan))]
    return float(max([minimum] + [factor * r for r in reach]))


def case_label(d: dict, model: bool = False) -> str:
    text = rf"$u_p/u^*={d['up_over_ustar']:g}$, $\varepsilon={d['eps']:g}$"
    return (f"{d['model']}: " + text) if model else text


def _xt_panel(ax, reduced, name, families, x_max, title, log=False, kinds=("particle_path", "c_plus", "c_minus")):
    xt_map(ax, reduced[name], name, log=log, x_max=x_max)
    if families is not None:
        for kind in kinds:
            overlay(ax, families[kind], kind)
    ax.set_xlim(0, x_max)
    ax.set_title(title)


def _subset(ds: xr.Dataset, x_max: float) -> xr.Dataset:
    return ds.sel(x=slice(None, x_max))


def _prefixed(ds: xr.Dataset, prefix: str) -> xr.Dataset:
    """Every variable, coordinate and dimension renamed <prefix>_<name>, so several cases merge into one file."""
    return ds.rename({name: f"{prefix}_{name}" for name in ds.variables})


# --------------------------------------------------------------------------------------------------
# The figures of SPEC section 6


def fig1_developed_structures(inelastic, viscoelastic, d_inel, d_visc, style_name="screen"):
    """Developed structure of the purely inelastic (u* = 0) and the viscoelastic gas, continuum 1D."""
    with style(style_name):
        fig, ax = panels(2, 2, style_name)
        x_max = x_extent(d_inel, d_visc)
        ustar = [rf"$u^*={d['ustar']:g}" + (rf"\,{SPEED_UNIT}$" if d["ustar"] else "$") for d in (d_inel, d_visc)]
        for j, (ds, d, title) in enumerate(((inelastic, d_inel, "continuum 1D, purely inelastic, " + ustar[0]),
                                            (viscoelastic, d_visc, "continuum 1D, viscoelastic, " + ustar[1]))):
            _xt_panel(ax[0, j], ds, "T", None, x_max, f"{title}: $T/T_1$", log=True)
            front_line(ax[0, j], d)
            ax[0, j].legend(handles=[front_handle()], loc="lower right", facecolor=KEY_FACE, framealpha=1)
        t_end = float(viscoelastic.time[-1])
        for ds, label, ls in ((inelastic, ustar[0], "-"), (viscoelastic, ustar[1], "--")):
            final = ds.sel(time=t_end, method="nearest").sel(x=slice(None, x_max))
            ax[1, 0].plot(final.x, final["density"], ls=ls, color="k", label=label)
            ax[1, 1].plot(final.x, final["T"], ls=ls, color="k", label=label)
        for a, name in ((ax[1, 0], "density"), (ax[1, 1], "T")):
            a.set_xlabel(r"$x/\lambda_1$ (piston frame)")
            a.set_ylabel(LABELS[name])
            a.set_xlim(0, x_max)
            a.set_title(time_title(t_end, "profiles at "))
            a.legend()
        ax[1, 1].set_yscale("log")
    data = xr.Dataset({"inelastic_T": inelastic["T"], "inelastic_density": inelastic["density"],
                       "viscoelastic_T": viscoelastic["T"], "viscoelastic_density": viscoelastic["density"]})
    return fig, _subset(data, x_max)


def fig2_xt_temperature(md, cont, d_md, d_cont, fam_md, fam_cont, style_name="screen"):
    """Temperature on x-t, MD (left) and continuum (right), with P (white), C+ (black), C- (blue)."""
    x_max = x_extent(d_md, d_cont)
    with style(style_name):
        fig, ax = panels(1, 2, style_name)
        vmax = float(max(md["T"].sel(x=slice(None, x_max)).max(), cont["T"].sel(x=slice(None, x_max)).max()))
        for a, ds, d, fam, title in ((ax[0, 0], md, d_md, fam_md, "MD"),
                                     (ax[0, 1], cont, d_cont, fam_cont, "continuum 1D")):
            xt_map(a, ds["T"], "T", log=True, vmin=1.0, vmax=vmax, x_max=x_max)
            for kind in ("particle_path", "c_plus", "c_minus"):
                overlay(a, fam[kind], kind)
            front_line(a, d)
            a.set_xlim(0, x_max)
            a.set_title(f"{title}: {case_label(d)}")
        figure_key(fig, overlay_handles() + [front_handle()], ncol=4, facecolor=KEY_FACE)
    data = xr.merge([_prefixed(md[["T", "T_se"]], "md"), _prefixed(cont[["T"]], "cont"),
                     _prefixed(fam_md, "md_char"), _prefixed(fam_cont, "cont_char")])
    return fig, data


def fig3_xt_density_pressure(md, d_md, fam_md, style_name="screen"):
    """MD density and pressure on x-t with the characteristics."""
    x_max = x_extent(d_md)
    with style(style_name):
        fig, ax = panels(1, 2, style_name)
        for a, name, cmap in ((ax[0, 0], "density", "inferno"), (ax[0, 1], "p", "magma")):
            xt_map(a, md[name], name, log=True, x_max=x_max, cmap=cmap)
            for kind in ("particle_path", "c_plus", "c_minus"):
                overlay(a, fam_md[kind], kind)
            front_line(a, d_md)
            a.set_xlim(0, x_max)
            a.set_title(f"MD {LABELS[name]}: {case_label(d_md)}")
        figure_key(fig, overlay_handles() + [front_handle()], ncol=4, facecolor=KEY_FACE)
    data = xr.merge([_subset(md[["density", "density_se", "p", "p_se"]], x_max), _prefixed(fam_md, "char")])
    return fig, data


LOCAL_BIN = 0.25  # λ1: the side of the bins in which an MD snapshot's local density is counted (about 6 disks at η1)


def local_density(x, y, ly: float, n1: float, x_max: float, side: float = LOCAL_BIN) -> xr.DataArray:
    """ρ/ρ1 of a particle snapshot in side × side bins over [0, x_max) × [0, L_y): counts over n1 × area."""
    ex = np.arange(0.0, x_max + 1e-9, side)
    ey = np.linspace(0.0, ly, max(int(round(ly / side)), 1) + 1)
    counts, _, _ = np.histogram2d(x, y, bins=(ex, ey))
    rho = counts / (n1 * side * (ey[1] - ey[0]))
    return xr.DataArray(rho, dims=("x", "y"), coords={"x": 0.5 * (ex[1:] + ex[:-1]), "y": 0.5 * (ey[1:] + ey[:-1])})


def fig4_morphology(md_snapshots, cont_snapshots, ly, n1=None, x_max=10.0, style_name="screen"):
    """Morphology near the piston at the snapshot times: the local density ρ/ρ1 of one MD member's disks
    in 0.25 λ1 bins (top; a linear scale, on which the clusters of the dense layer show), and continuum 2D
    ρ/⟨ρ⟩_y, its transverse structure relative to the y-mean (bottom)."""
    n = max(len(md_snapshots), len(cont_snapshots), 1)
    cont_ly = float(cont_snapshots[0]["y"].max() + cont_snapshots[0]["y"].min()) if cont_snapshots else ly
    n1 = n1 if n1 is not None else 1.0
    with style(style_name):
        w, _ = STYLES[style_name]["panel"]
        width = min(2 * w + 0.8, LINE_WIDTH_IN) if style_name == "manuscript" else 2 * w + 0.8
        col = (width - 1.2) / n
        fig, ax = plt.subplots(2, n, figsize=(width, col * (ly + cont_ly) / x_max + 1.6), squeeze=False,
                               constrained_layout=True, gridspec_kw={"height_ratios": [ly, cont_ly]})
        data, image = {}, None
        rho = [local_density(sn["x"].values, sn["y"].values, ly, n1, x_max) for sn in md_snapshots]
        top = max([float(np.percentile(r, 99.5)) for r in rho] or [10.0])
        for j, (sn, r) in enumerate(zip(rho and md_snapshots, rho)):
            f = r.transpose("y", "x")
            image = ax[0, j].pcolormesh(f.x, f.y, f.values, shading="nearest", cmap="inferno", vmin=0.0,
                                        vmax=max(top, 1.0), rasterized=True)
            ax[0, j].set_title(time_title(float(sn.attrs["time"])))
            ax[0, j].set_ylim(0, ly)
            data[f"md_local_density_{j}"] = r.rename(x=f"x_md_{j}", y=f"y_md_{j}")
        mesh = None
        rel = [(c["density"] / c["density"].mean("y")).sel(x=slice(None, x_max)).transpose("y", "x")
               for c in cont_snapshots]
        span = max([float(np.nanpercentile(np.abs(f.values - 1), 99.5)) for f in rel] or [0.1]) or 0.1
        for j, (sn, f) in enumerate(zip(cont_snapshots, rel)):
            mesh = ax[1, j].pcolormesh(f.x, f.y, f.values, shading="nearest", cmap="RdBu_r", vmin=1 - span,
                                       vmax=1 + span, rasterized=True)
            ax[1, j].set_title(time_title(float(sn.attrs["time"])))
            ax[1, j].set_ylim(0, cont_ly)
            data[f"cont_relative_density_{j}"] = f.rename(x=f"x_{j}", y=f"y_{j}")
        for a in ax.flat:
            a.set_xlim(0, x_max)
            a.set_aspect("equal")
            a.set_xlabel(r"$x/\lambda_1$")
        ax[0, 0].set_ylabel("MD\n" + r"$y/\lambda_1$")
        ax[1, 0].set_ylabel("continuum 2D\n" + r"$y/\lambda_1$")
        if image is not None:
            fig.colorbar(image, ax=ax[0, :].tolist(), label=r"MD $\rho/\rho_1$", shrink=0.9)
        if mesh is not None:
            fig.colorbar(mesh, ax=ax[1, :].tolist(), label=r"$\rho/\langle\rho\rangle_y$", shrink=0.9)
    return fig, xr.Dataset(data)


def fig5_xt_up_ratio(cases, style_name="screen"):
    """MD temperature (top) and pressure (bottom) on x-t for u_p/u* = 1, 1.5, 2 (ε = 0.95), with P and C+.

    ``cases``: list of (reduced, diagnostics, families) ordered by u_p/u*."""
    x_max = x_extent(*[c[1] for c in cases])
    with style(style_name):
        fig, ax = panels(2, len(cases), style_name)
        data = {}
        # T on a log scale, one range for the three panels; p linear (a 10-25 % re-pressurisation must
        # show) over the piston's ram pressure ρ1 u_p², which scales out u_p: one range for all, from 0 to
        # the largest 99th percentile of the three
        ram = {j: 2.0 * d["up"] ** 2 / float(closures.z_henderson(float(ds.attrs.get("eta", 0.012))))
               for j, (ds, d, _) in enumerate(cases)}  # ρ1 u_p² in p1 (p1 = n1 T1 Z_H, T1 = ½ m u_rms1²)
        t_lo = min(float(np.nanpercentile(ds["T"].sel(x=slice(None, x_max)), 1)) for ds, _, _ in cases)
        t_hi = max(float(np.nanpercentile(ds["T"].sel(x=slice(None, x_max)), 99)) for ds, _, _ in cases)
        p_hi = max(float(np.nanpercentile(ds["p"].sel(x=slice(None, x_max)) / ram[j], 99))
                   for j, (ds, _, _) in enumerate(cases))
        for j, (ds, d, fam) in enumerate(cases):
            for i, (name, cmap) in enumerate((("T", "inferno"), ("p", "magma"))):
                field = ds[name] if name == "T" else (ds["p"] / ram[j]).rename("p_over_ram")
                xt_map(ax[i, j], field, name if name == "T" else "p_over_ram", log=name == "T", x_max=x_max,
                       cmap=cmap, vmin=max(t_lo, 1e-3) if name == "T" else 0.0, vmax=t_hi if name == "T" else p_hi)
                for kind in ("particle_path", "c_plus"):
                    overlay(ax[i, j], fam[kind], kind)
                ax[i, j].set_xlim(0, x_max)
                ax[i, j].set_title(f"MD {LABELS[name if name == 'T' else 'p_over_ram']}: " + case_label(d))
                data[f"{name}_up{d['up']:g}"] = ds[name].sel(x=slice(None, x_max)).rename(x=f"x_up{d['up']:g}")
        figure_key(fig, overlay_handles(("particle_path", "c_plus")), ncol=2, facecolor=KEY_FACE)
    return fig, xr.Dataset(data)


LEFT_OUT = dict(marker="x", ls="none", ms=4, mew=0.8)  # a path not fitted well enough to use (ill posed)
AT_BOUND = dict(marker="s", ls="none", ms=5, mfc="none", mew=0.8)  # a fit whose asymptote B sits at its bound


def _tau_points(ax, relax, label, marker, colour, line=False):
    """τ_R(ξ) of the well-posed paths (points with errors, or a line), the paths left out (crosses at
    their fitted value, where it is finite and positive) and the fits at their bound B = 0 (squares)."""
    bad = relax.ill_posed.astype(bool)
    good = relax.where(~bad, drop=True)
    if line:
        ax.plot(good.xi, good.tau_R, color=colour, label=label)
    else:
        ax.errorbar(good.xi, good.tau_R, yerr=good.tau_R_se, fmt=marker, color=colour, ms=3, capsize=1.5,
                    lw=0.8, label=label)
    left = relax.where(bad & (relax.tau_R > 0), drop=True)
    if left.sizes["xi"]:  # (a wild fit of a left-out path is drawn at twice the largest good value)
        top = 2 * float(good.tau_R.max()) if good.sizes["xi"] else float(left.tau_R.max())
        ax.plot(left.xi, left.tau_R.clip(max=top), color=colour, **LEFT_OUT)
    if "B_at_floor" in good:
        bound = good.where(good.B_at_floor.astype(bool), drop=True)
        if bound.sizes["xi"]:
            ax.plot(bound.xi, bound.tau_R, color=colour, **AT_BOUND)


def _tau_key():
    return [Line2D([], [], color="grey", **LEFT_OUT, label="left out (ill posed, short window)"),
            Line2D([], [], color="grey", **AT_BOUND, label="fit at its bound $B = 0$")]


def _md_first(ax) -> list:
    """The axes' legend entries, MD ones before continuum ones (so that a two-column legend has one per model)."""
    return sorted(ax.get_legend_handles_labels()[0], key=lambda h: not h.get_label().startswith("MD"))


def fig6_relaxation_up_ratio(md_diags, cont_diags, style_name="screen"):
    """τ_R(ξ) for u_p/u* = 1, 1.5, 2 at ε = 0.95: MD with standard errors (points), continuum (lines)."""
    colours = plt.cm.viridis(np.linspace(0.0, 0.85, max(len(md_diags), 1)))
    with style(style_name):
        fig, ax = panels(1, 1, style_name)
        a = ax[0, 0]
        data = {}
        eps = {d["eps"] for d in list(md_diags) + list(cont_diags) if d is not None}
        if len(eps) == 1:  # said once in the title, not in every entry (the legend then fits two columns)
            a.set_title(rf"relaxation time, $\varepsilon={eps.pop():g}$")
            label = lambda d: rf"$u_p/u^*={d['up_over_ustar']:g}$"  # noqa: E731
        else:
            label = case_label
        for colour, d_md, d_c in zip(colours, md_diags, cont_diags):
            key = f"up{d_md['up']:g}"
            _tau_points(a, d_md["relaxation"], "MD " + label(d_md), "o", colour)
            if d_c is not None:
                _tau_points(a, d_c["relaxation"], "continuum " + label(d_c), None, colour, line=True)
                data[f"cont_{key}"] = d_c["relaxation"][["tau_R", "tau_R_se", "ill_posed"]].rename(xi=f"xi_cont_{key}")
            data[f"md_{key}"] = d_md["relaxation"][["tau_R", "tau_R_se", "ill_posed"]].rename(xi=f"xi_md_{key}")
        a.set_xlabel(r"$\xi = x(t=0)$ [$\lambda_1$]")
        a.set_ylabel(r"$\tau_R$ [$\lambda_1/u_{rms,1}$]")
        a.set_ylim(bottom=0)
        legend_below(a, ncol=2, handles=_md_first(a) + _tau_key(), fontsize="small")
    return fig, xr.merge([v.rename({n: f"{n}_{k}" for n in v.data_vars}) for k, v in data.items()])


def fig7_front_relaxation_eps(md_diags, cont_diags, style_name="screen"):
    """(a) x_s(t) for ε = 0.95, 0.90, 0.80 at u_p = 20, MD (solid) and continuum (dashed); (b) τ_R(ξ)."""
    colours = plt.cm.plasma(np.linspace(0.0, 0.8, max(len(md_diags), 1)))
    with style(style_name):
        fig, ax = panels(1, 2, style_name)
        data = {}
        for colour, d_md, d_c in zip(colours, md_diags, cont_diags):
            key = f"eps{d_md['eps']:.2f}"
            ax[0, 0].plot(d_md["shock_front"], d_md["shock_front"].time, color=colour,
                          label=rf"MD $\varepsilon={d_md['eps']:g}$")
            data[f"md_front_{key}"] = d_md["shock_front"]
            _tau_points(ax[0, 1], d_md["relaxation"], rf"MD $\varepsilon={d_md['eps']:g}$", "o", colour)
            data[f"md_tau_{key}"] = d_md["relaxation"]["tau_R"].rename(xi=f"xi_md_{key}")
            if d_c is not None:
                ax[0, 0].plot(d_c["shock_front"], d_c["shock_front"].time, color=colour, ls="--",
                              label=rf"continuum $\varepsilon={d_c['eps']:g}$")
                data[f"cont_front_{key}"] = d_c["shock_front"].rename(time="time_cont")
                _tau_points(ax[0, 1], d_c["relaxation"], rf"continuum $\varepsilon={d_c['eps']:g}$", None, colour,
                            line=True)
                data[f"cont_tau_{key}"] = d_c["relaxation"]["tau_R"].rename(xi=f"xi_cont_{key}")
        ax[0, 0].set_xlabel(r"$x_s/\lambda_1$ (piston frame)")
        ax[0, 0].set_ylabel(r"$t\,u_{rms,1}/\lambda_1$")
        ups = {d["up"] for d in md_diags}
        ax[0, 0].set_title(r"(a) shock front" + (rf", $u_p = {ups.pop():g}\,{SPEED_UNIT}$" if len(ups) == 1 else ""))
        ax[0, 0].set_xlim(left=0)
        ax[0, 1].set_xlabel(r"$\xi = x(t=0)$ [$\lambda_1$]")
        ax[0, 1].set_ylabel(r"$\tau_R$ [$\lambda_1/u_{rms,1}$]")
        ax[0, 1].set_title(r"(b) relaxation time")
        ax[0, 1].set_ylim(bottom=0)
        legend_below(ax[0, 0], ncol=2, handles=_md_first(ax[0, 0]), fontsize="small")
        legend_below(ax[0, 1], ncol=2, handles=_md_first(ax[0, 1]) + _tau_key(), fontsize="small")
    return fig, xr.Dataset(data)


MODEL_LINES = {"MD": dict(ls="-"), "Euler": dict(ls="--"), "Navier-Stokes": dict(ls=":", lw=1.6)}


def fig9_navier_stokes(up_series, eps_series, style_name="screen"):
    """The Navier-Stokes continuum against Euler and MD (SPEC section 10): x_s(t) (left) and τ_R(ξ) (right)
    for the u_p series at ε = 0.95 (top) and the ε series at u_p = 20 (bottom). Each series is a list of
    (MD, Euler, Navier-Stokes) diagnostics per case; colour by case, line style by model (MD τ_R as points)."""
    with style(style_name):
        fig, ax = panels(2, 2, style_name)
        data = {}
        for row, (series, cmap, key_of, label_of, title) in enumerate((
                (up_series, plt.cm.viridis, lambda d: f"up{d['up']:g}", lambda d: rf"$u_p/u^*={d['up_over_ustar']:g}$",
                 r"$\varepsilon = 0.95$, by $u_p/u^*$"),
                (eps_series, plt.cm.plasma, lambda d: f"eps{d['eps']:.2f}", lambda d: rf"$\varepsilon={d['eps']:g}$",
                 rf"$u_p = 20\,{SPEED_UNIT}$, by $\varepsilon$"))):
            colours = cmap(np.linspace(0.0, 0.8, max(len(series), 1)))
            a_front, a_tau = ax[row, 0], ax[row, 1]
            case_handles = []
            for colour, models in zip(colours, series):
                d_md = models[0]
                case_handles.append(Line2D([], [], color=colour, label=label_of(d_md)))
                for name, d in zip(MODEL_LINES, models):
                    if d is None:
                        continue
                    tag = f"{name.lower().replace('-', '_')}_{key_of(d_md)}_{'up' if row == 0 else 'eps'}"
                    front = paper_window(d["shock_front"])
                    a_front.plot(front, front.time, color=colour, **MODEL_LINES[name])
                    data[f"front_{tag}"] = front.rename(time=f"time_{tag}")
                    if "relaxation" in d:
                        r = d["relaxation"]
                        if name == "MD":
                            _tau_points(a_tau, r, None, "o", colour)
                        else:
                            good = r.where(~r.ill_posed.astype(bool), drop=True)
                            a_tau.plot(good.xi, good.tau_R, color=colour, **MODEL_LINES[name])
                        data[f"tau_{tag}"] = r["tau_R"].rename(xi=f"xi_{tag}")
            a_front.set_xlabel(r"$x_s/\lambda_1$ (piston frame)")
            a_front.set_ylabel(r"$t\,u_{rms,1}/\lambda_1$")
            a_front.set_xlim(left=0)
            a_front.set_title(f"({'ac'[row]}) shock front, " + title)
            a_tau.set_xlabel(r"$\xi = x(t=0)$ [$\lambda_1$]")
            a_tau.set_ylabel(r"$\tau_R$ [$\lambda_1/u_{rms,1}$]")
            a_tau.set_ylim(bottom=0)
            a_tau.set_title(f"({'bd'[row]}) relaxation time")
            model_handles = [Line2D([], [], color="grey", **MODEL_LINES[m], label=m) for m in MODEL_LINES]
            legend_below(a_front, ncol=2, handles=case_handles + model_handles, fontsize="small")
            legend_below(a_tau, ncol=2, handles=[Line2D([], [], color="grey", marker="o", ls="none", ms=3,
                                                        label="MD (fit errors)")] + model_handles[1:] + _tau_key(),
                         fontsize="small")
    return fig, xr.Dataset(data)


def _identity_band(a, lim, band=0.3):
    """The identity line with the onset claims' ±``band`` tolerance, on square limits ``lim``."""
    a.plot(lim, lim, color="grey", lw=0.8)
    a.fill_between(lim, np.array(lim) - band, np.array(lim) + band, color="grey", alpha=0.15, lw=0)
    a.set_xlim(lim)
    a.set_ylim(lim)


def fig8_instability(md_diags, cont_diags, style_name="screen"):
    """Instability measure near the piston versus time for every case, per band: MD long/short-mode power
    ratio with its standard error (left), continuum 2D RMS growth (right); onsets marked. A case has the
    same colour in both columns; one key below the panels."""
    bands = None
    for d in list(md_diags) + list(cont_diags):
        if "instability" in d:
            bands = d["instability"]["bands"]
            break
    bands = bands or []
    cases = []  # ((u_p, ε), label) of every case drawn, MD order first
    for d in list(md_diags) + list(cont_diags):
        if "instability" in d and (d["up"], d["eps"]) not in [c for c, _ in cases]:
            cases.append(((d["up"], d["eps"]), case_label(d)))
    colour_of = dict(zip([c for c, _ in cases], plt.cm.viridis(np.linspace(0, 0.85, max(len(cases), 1)))))
    with style(style_name):
        fig, ax = panels(max(len(bands), 1) + 1, 2, style_name)
        data = {}
        drawn, levels = set(), {}
        for col, diags, title, ylabel in (
                (0, md_diags, "MD", r"long/short-mode power ratio $R$"),
                (1, cont_diags, "continuum 2D", r"RMS growth $G$")):
            for d in diags:
                if "instability" not in d:
                    continue
                colour = colour_of[(d["up"], d["eps"])]
                inst = d["instability"]
                series = inst["series"]
                # (the continuum measure is normalised over the planar window: before its start, the
                # first compression of the seed at the piston, it is no instability and is not drawn)
                start = float(np.asarray(series.attrs.get("planar_window", [PLANAR_START]))[0]) if col else -np.inf
                for row, b in enumerate(series.band.values):
                    a = ax[row, col]
                    s = series.sel(band=b).where(series.time > start, drop=True)
                    a.plot(s.time, s, color=colour, label=case_label(d))
                    se = inst["series_se"]  # (MD: the jackknife error of the pooled ratio)
                    if se is not None:
                        e = se.sel(band=b).sel(time=s.time)
                        a.fill_between(s.time, (s - e).clip(min=0.5 * s), s + e, color=colour, alpha=0.25, lw=0)
                        drawn.add("se")
                    onset = inst["onset"].get(int(b), np.nan)
                    if np.isfinite(onset):
                        a.axvline(onset, color=colour, ls=":", lw=1)
                        drawn.add("onset")
                    levels.setdefault((row, col), set()).add(float(inst["threshold"]))
                    lo, hi = bands[row]
                    a.set_title(rf"{title}, $x/\lambda_1 \in [{lo:g}, {hi:g})$")
                    a.set_xlabel(r"$t\,u_{rms,1}/\lambda_1$")
                    a.set_ylabel(ylabel)
                    a.set_yscale("log")
                    a.yaxis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0)))
                    a.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
                    a.yaxis.set_minor_formatter(NullFormatter())
                key = f"{d['model']}_up{d['up']:g}_eps{d['eps']:.2f}"
                data[key] = series.rename(time=f"time_{d['model']}")
                if inst["series_se"] is not None:
                    data[key + "_se"] = inst["series_se"].rename(time=f"time_{d['model']}")
        for (row, col), values in levels.items():  # one onset level per measure (per panel)
            for v in sorted(values):
                ax[row, col].axhline(v, color="grey", ls="--", lw=0.8)
            drawn.add("threshold")
        data.update(_onset_against_events(ax[-1, 0], md_diags, colour_of))
        ax[-1, 1].axis("off")
        handles = [Line2D([], [], color=colour_of[c], label=label) for c, label in cases]
        extras = {"se": Patch(color="grey", alpha=0.25, lw=0, label=r"MD $\pm$ 1 standard error"),
                  "threshold": Line2D([], [], color="grey", ls="--", lw=0.8, label="onset level"),
                  "onset": Line2D([], [], color="grey", ls=":", lw=1, label="onset time (case colour)")}
        handles += [h for k, h in extras.items() if k in drawn]
        if handles:
            figure_key(fig, handles, ncol=4, fontsize="small")
    return fig, xr.Dataset(data)


EVENT_MARKERS = {"t_c_minus": ("o", r"$t_{C-}$: the C- from the stopping front reaches the piston"),
                 "t_stop": ("^", r"$t_{stop}$: the front stops"),
                 "t_eq": ("s", r"$t_{eq}$: the equilibrium zone begins")}


def _onset_against_events(a, md_diags, colour_of) -> dict:
    """The MD onset (earliest band within 3 λ1 of the piston, with its jackknife error) against t_C-,
    t_stop and t_eq of every case whose front stops (the claim onset_follows_c_minus), identity line."""
    rows = []
    for d in md_diags:
        cm = d.get("c_minus_from_stop") or {}
        if cm.get("stopped_by", "none") == "none" or "instability" not in d:
            continue
        onset, se, _ = diagnostics.onset_near_piston(d)
        events = dict(t_c_minus=cm.get("t_c_minus", np.nan), t_stop=cm["t_stop"], t_eq=d["equilibrium"]["t_start"])
        for key, (marker, _) in EVENT_MARKERS.items():
            if np.isfinite(onset) and np.isfinite(events[key]):
                a.errorbar(events[key], onset, yerr=se if np.isfinite(se) else None, fmt=marker,
                           color=colour_of[(d["up"], d["eps"])], mfc="none" if key != "t_c_minus" else None, ms=5,
                           capsize=2, lw=0.8)
        rows.append([events["t_c_minus"], events["t_stop"], events["t_eq"], onset, se])
    lim = [0.0, max([max(filter(np.isfinite, r), default=1.0) for r in rows] or [1.0]) + 0.5]
    _identity_band(a, lim)
    a.set_xlabel(r"event time [$\lambda_1/u_{rms,1}$]")
    a.set_ylabel(r"MD onset [$\lambda_1/u_{rms,1}$]")
    a.set_title(r"MD onset against $t_{C-}$, $t_{stop}$, $t_{eq}$ (band: $\pm 0.3$)")
    a.legend(handles=[Line2D([], [], color="grey", marker=m, ls="none", mfc="none" if k != "t_c_minus" else None,
                             label=text) for k, (m, text) in EVENT_MARKERS.items()], fontsize="x-small", loc="upper left")
    names = ["t_c_minus", "t_stop", "t_eq", "onset", "onset_se"]
    return {f"stopping_{n}": xr.DataArray([r[i] for r in rows], dims="stopping_case") for i, n in enumerate(names)}


def figS1_sound_speed_characteristics(md, d_md, fam_eos, fam_paper, shift, style_name="screen"):
    """How far C+ and C- move between the two sound speeds of SPEC section 2: eos (solid) and the paper's
    printed formula (dashed), over the MD temperature map."""
    x_max = x_extent(d_md)
    with style(style_name):
        fig, ax = panels(1, 2, style_name)
        # light greys only: the black C+ lines must stay visible over the hottest gas
        light_greys = ListedColormap(plt.get_cmap("Greys")(np.linspace(0.0, 0.6, 256)))
        for a, kind in ((ax[0, 0], "c_plus"), (ax[0, 1], "c_minus")):
            xt_map(a, md["T"], "T", log=True, x_max=x_max, cmap=light_greys)
            overlay(a, fam_eos[kind], kind, lw=1.0)
            overlay(a, fam_paper[kind], kind, lw=1.0, ls="--")
            a.set_xlim(0, x_max)
            a.set_title(OVERLAY_LABELS[kind])
        text = ", ".join(rf"{OVERLAY_NAMES[k]} ${v:.2f}\,\lambda_1$" for k, v in shift.items())
        fig.suptitle(f"MD {case_label(d_md)}; largest shift in x between the two: {text}", fontsize="small")
        figure_key(fig, [Line2D([], [], color=COLOURS[kind], ls=ls, lw=1.0, label=f"{OVERLAY_NAMES[kind]}, {speed}")
                         for kind in ("c_plus", "c_minus")
                         for ls, speed in (("-", "eos sound speed"), ("--", "paper's printed sound speed"))], ncol=2)
    data = xr.merge([_prefixed(fam_eos, "eos"), _prefixed(fam_paper, "paper")])
    data.attrs.update({f"max_shift_{k}": v for k, v in shift.items()})
    return fig, data


def figS2_resolution(study: xr.Dataset, convergence: dict, morphology_snapshots, x_max=10.0, style_name="screen"):
    """The resolution and solver study of the 2D continuum (SPEC section 9; analysis.resolution).

    Top: the instability measure (band RMS growth) against time in the three bands nearest the piston,
    first case (u_p = 20), default solver, one line per grid and seed (the seeds of a grid in one
    colour). Middle: the onset (earliest among the bands within 3 λ1) against Δx per solver and case,
    mean ± seed standard error; the dominant transverse wavelength against time (default solver); the
    seed reaching the front over the seeded RMS. Bottom: ρ/⟨ρ⟩_y near the piston of the
    ``morphology_snapshots`` (a list of (label, [snapshots at the study's times])) at t = 2.7 and 3.9."""
    default = convergence.get("default_solver", str(study.solver.values[0]))
    cases = list(dict.fromkeys(study.case.values.tolist()))
    grids = sorted({float(v) for v in study.dx.values}, reverse=True)
    colour = {g: plt.cm.viridis(i / max(len(grids) - 1, 1)) for i, g in enumerate(grids)}
    marker = {"hybrid": "o", "hllc": "s", "hlle": "^"}
    # the morphology at t = 2.7 and 3.9 (the paper's), or at the study's last two snapshots if it has not those
    snap_times = [float(t) for t in study.snapshot_time.values]
    times = [t for t in (2.7, 3.9) if any(abs(t - u) < 1e-6 for u in snap_times)] or snap_times[-2:]
    n_morph = max(len(morphology_snapshots), 1)
    data = {}
    with style(style_name):
        w, h = STYLES[style_name]["panel"]
        ncol = max(3, n_morph)
        scale = min(1.0, LINE_WIDTH_IN / (w * 3)) if style_name == "manuscript" else 1.0
        fig = plt.figure(figsize=(w * 3 * scale, h * scale * 2 + 2 * (w * 3 * scale / ncol) * 1.0 + 0.8),
                         constrained_layout=True)
        top, bottom = fig.subfigures(2, 1, height_ratios=[2 * h * scale, 2 * (w * 3 * scale / ncol) + 0.8])
        ax = top.subplots(2, 3, squeeze=False)
        first = cases[0]
        bands = [b for b in range(study.sizes["band"]) if float(study.band_hi[b]) <= 5.0 and
                 not (float(study.band_lo[b]) == 0.0 and float(study.band_hi[b]) == 5.0)][:3]
        for k, b in enumerate(bands):
            a = ax[0, k]
            for r in range(study.sizes["run"]):
                if study.case.values[r] != first or study.solver.values[r] != default:
                    continue
                g = study.growth.isel(run=r, band=b)
                g = g.where(g.time > PLANAR_START, drop=True)
                a.plot(g.time, g, color=colour[float(study.dx[r])], lw=1.0,
                       label=rf"$\Delta x={float(study.dx[r]):g}$" if int(study.seed[r]) == int(study.seed.min()) else None)
            a.axhline(float(study.attrs.get("threshold", 2.0)), color="k", ls="--", lw=0.8, label="onset level")
            a.set_yscale("log")
            a.set_xlabel(rf"$t\ [{TIME_UNIT}]$")
            a.set_title(rf"{first}: $x\in[{float(study.band_lo[b]):g}, {float(study.band_hi[b]):g})\,\lambda_1$")
        ax[0, 0].set_ylabel("RMS growth")
        ax[0, 0].legend(fontsize="small")
        data["growth"] = study.growth
        # onset against Δx
        a = ax[1, 0]
        for case, ls in zip(cases, ("-", ":", "--")):
            for solver in dict.fromkeys(study.solver.values.tolist()):
                xs, ys, es = [], [], []
                for g in grids:
                    sel = study.onset_near.where((study.case == case) & (study.solver == solver) &
                                                 np.isclose(study.dx, g), drop=True).values
                    if sel.size == 0:
                        continue
                    xs.append(g)
                    ys.append(float(np.mean(sel)) if np.isfinite(sel).all() else np.nan)
                    es.append(float(np.std(sel, ddof=1) / np.sqrt(sel.size)) if sel.size > 1 and np.isfinite(sel).all() else 0.0)
                if any(np.isfinite(ys)):
                    a.errorbar(xs, ys, yerr=es, marker=marker.get(solver, "o"), ls=ls if solver == default else "none",
                               capsize=2, label=f"{case}, {solver}")
        a.set_xscale("log")
        a.set_xlabel(r"$\Delta x/\lambda_1$")
        a.set_ylabel(rf"onset $[{TIME_UNIT}]$")
        a.set_title({True: "onset converges", False: "onset does not converge", None: "convergence not decided"}[
            convergence.get("converged")])
        a.legend(fontsize="x-small")
        data["onset_near"] = study.onset_near
        # dominant wavelength against time
        a = ax[1, 1]
        for r in range(study.sizes["run"]):
            if study.case.values[r] != first or study.solver.values[r] != default:
                continue
            a.plot(study.snapshot_time, study.dominant_wavelength.isel(run=r), marker="o", ms=3,
                   color=colour[float(study.dx[r])], lw=0.8)
        a.set_xlabel(rf"$t\ [{TIME_UNIT}]$")
        a.set_ylabel(r"dominant transverse wavelength $/\lambda_1$")
        a.set_title(r"$x\in[0, 5)\,\lambda_1$, " + first)
        data["dominant_wavelength"] = study.dominant_wavelength
        # seed reaching the front
        a = ax[1, 2]
        for r in range(study.sizes["run"]):
            a.plot(float(study.dx[r]), float(study.seed_reached[r]), marker=marker.get(str(study.solver.values[r]), "o"),
                   color="C0" if study.case.values[r] == first else "C1", ls="none")
        a.axhline(0.5, color="k", ls="--", lw=0.8)
        a.set_xscale("log")
        a.set_ylim(0, 1.05)
        a.set_xlabel(r"$\Delta x/\lambda_1$")
        a.set_ylabel("incoming RMS / seeded RMS")
        a.set_title("seed reaching the front (C0: " + first + ")")
        data["seed_reached"] = study.seed_reached
        # morphology
        axm = bottom.subplots(2, n_morph, squeeze=False)
        mesh = None
        for j, (label, snaps) in enumerate(morphology_snapshots):
            for i, t in enumerate(times):
                a = axm[i, j]
                match = [s for s in snaps if abs(float(s.attrs["time"]) - t) < 1e-6]
                if not match:
                    a.set_axis_off()
                    continue
                f = (match[0]["density"] / match[0]["density"].mean("y")).sel(x=slice(None, x_max)).transpose("y", "x")
                mesh = a.pcolormesh(f.x, f.y, f.values, shading="nearest", cmap="RdBu_r", vmin=0.5, vmax=1.5,
                                    rasterized=True)
                a.set_aspect("equal")
                a.set_xlim(0, x_max)
                a.set_title(f"{label}, t = {t:g}", fontsize="small")
                a.tick_params(labelsize="x-small")
                data[f"morphology_{j}_{i}"] = f.rename(x=f"x_{j}_{i}", y=f"y_{j}_{i}")
        if mesh is not None:
            bottom.colorbar(mesh, ax=axm.ravel().tolist(), label=r"$\rho/\langle\rho\rangle_y$", shrink=0.8)
    return fig, xr.Dataset(data)


# --------------------------------------------------------------------------------------------------
# Figure 10 (beyond the paper): the instability map (SPEC section 11)

def _grid_panel(a, ds, name, label, fmt, cmap, none_text):
    """One quantity of the map on (u_p/u*, ε) as coloured cells with their values; NaN cells say `none_text`."""
    v = ds[name].transpose("eps", "ratio").values
    finite = np.isfinite(v)
    vmin, vmax = (np.nanmin(v), np.nanmax(v)) if finite.any() else (0.0, 1.0)
    im = a.imshow(np.where(finite, v, np.nan), origin="lower", aspect="auto", cmap=cmap, vmin=vmin,
                  vmax=vmax if vmax > vmin else vmin + 1.0)
    for j in range(v.shape[0]):
        for i in range(v.shape[1]):
            if finite[j, i]:
                a.text(i, j, fmt(v[j, i]), ha="center", va="center", fontsize="x-small",
                       color="white" if (v[j, i] - vmin) < 0.5 * (vmax - vmin) else "black")
            else:
                a.add_patch(plt.Rectangle((i - 0.5, j - 0.5), 1, 1, fill=False, hatch="//", ec="0.6", lw=0))
                a.text(i, j, none_text, ha="center", va="center", fontsize="x-small", color="0.3")
    a.set_xticks(range(ds.sizes["ratio"]), [f"{r:g}" for r in ds.ratio.values])
    a.set_yticks(range(ds.sizes["eps"]), [f"{e:g}" for e in ds.eps.values])
    a.set_xlabel(r"$u_p/u^*$")
    a.set_ylabel(r"$\varepsilon$")
    plt.colorbar(im, ax=a, label=label, shrink=0.9)


def fig10_instability_map(ds: xr.Dataset, style_name="screen"):
    """The map (SPEC section 11): onset time over (u_p/u*, ε) with no onset marked; the growth rate after
    onset; onset against t_C- for every case, with the identity line (wide strips open); the dominant
    transverse wavelength, narrow and wide strips."""
    with style(style_name):
        fig, ax = panels(2, 2, style_name)
        _grid_panel(ax[0, 0], ds, "onset", rf"onset [${TIME_UNIT}$]", lambda x: f"{x:.2f}", "viridis", "none")
        ax[0, 0].set_title(r"onset (hatched: none for $t \leq \min(6, t_{end})$)")
        _grid_panel(ax[0, 1], ds, "growth_rate", rf"growth rate of $\ln(R-1)$ [${SPEED_UNIT}/\lambda_1$]",
                    lambda x: f"{x:.2f}", "magma", "—")
        ax[0, 1].set_title("growth rate after onset")
        a = ax[1, 0]
        colours = dict(zip(ds.eps.values, plt.cm.plasma(np.linspace(0, 0.8, ds.sizes["eps"]))))
        markers = dict(zip(ds.ratio.values, "v^<>osDph*"))
        lim = [0.0, 1.0]
        for q in ds.ratio.values:
            for e in ds.eps.values:
                c = ds.sel(ratio=q, eps=e)
                if np.isfinite(c.onset) and np.isfinite(c.t_c_minus):
                    a.errorbar(float(c.t_c_minus), float(c.onset), yerr=float(c.onset_se) if np.isfinite(c.onset_se) else None,
                               fmt=markers[q], color=colours[e], ms=5, capsize=2, lw=0.8)
                    lim[1] = max(lim[1], float(c.t_c_minus), float(c.onset))
        for w in ds.wide.values:
            c = ds.isel(wide=w)
            if np.isfinite(c.wide_onset) and np.isfinite(c.wide_t_c_minus):
                a.errorbar(float(c.wide_t_c_minus), float(c.wide_onset),
                           yerr=float(c.wide_onset_se) if np.isfinite(c.wide_onset_se) else None,
                           fmt=markers[float(c.wide_ratio)], mfc="none", color=colours[float(c.wide_eps)], ms=8, capsize=2, lw=0.8)
                lim[1] = max(lim[1], float(c.wide_t_c_minus), float(c.wide_onset))
        lim[1] += 0.5
        _identity_band(a, lim)
        a.set_xlabel(rf"$t_{{C-}}$ [${TIME_UNIT}$]")
        a.set_ylabel(rf"onset [${TIME_UNIT}$]")
        a.set_title(r"onset against $t_{C-}$ (identity $\pm 0.3$)")
        handles = [Line2D([], [], color=colours[e], marker="o", ls="none", label=rf"$\varepsilon={e:g}$") for e in ds.eps.values]
        handles += [Line2D([], [], color="grey", marker=markers[q], ls="none", label=rf"$u_p/u^*={q:g}$") for q in ds.ratio.values]
        handles += [Line2D([], [], color="grey", marker="o", mfc="none", ms=8, ls="none",
                           label=rf"$L_y={ds.attrs['wide_ly']:g}\,\lambda_1$")]
        a.legend(handles=handles, fontsize="xx-small", loc="lower right", ncol=2)
        a = ax[1, 1]
        for e in ds.eps.values:
            c = ds.sel(eps=e)
            a.plot(ds.ratio, c.dominant_wavelength, "o-", color=colours[e], ms=4, label=rf"$\varepsilon={e:g}$")
            a.plot(ds.ratio, c.dominant_wavelength_late, "x:", color=colours[e], ms=4)
        for w in ds.wide.values:
            c = ds.isel(wide=w)
            for key, m in (("wide_dominant_wavelength", "o"), ("wide_dominant_wavelength_late", "x")):
                a.plot(float(c.wide_ratio), float(c[key]), m, mfc="none", color=colours[float(c.wide_eps)], ms=9, mew=1.5)
        for ly, ls in ((ds.attrs["ly"], "--"), (ds.attrs["wide_ly"], "-.")):
            if np.isfinite(ly):
                a.axhline(2 * ly, color="grey", ls=ls, lw=0.8)
        lo, hi = (float(v) for v in ds.attrs["long_band"])
        a.axhspan(lo, hi, color="grey", alpha=0.12, lw=0)
        a.set_yscale("log")
        a.set_xlabel(r"$u_p/u^*$")
        a.set_ylabel(r"dominant wavelength [$\lambda_1$]")
        a.set_title(r"dominant wavelength ($\circ$ after onset, $\times$ late)")
        a.legend(fontsize="xx-small", loc="lower right", title=r"grey lines: $2L_y$; band: long modes", title_fontsize="xx-small")
    data = ds[["onset", "onset_se", "growth_rate", "growth_rate_se", "t_c_minus", "dominant_wavelength",
               "dominant_wavelength_late", "wide_onset", "wide_t_c_minus", "wide_dominant_wavelength",
               "wide_dominant_wavelength_late"]].copy()
    data.attrs = {}
    return fig, data

#!/usr/bin/python3
"""Width of the elastic piston shock (u_p = 5, ε = 1, Mach ≈ 7.5): Navier-Stokes and Euler against MD (SPEC section 10).

The 10-90 % temperature width: the distance between the points where T rises through T1 + 0.1 (T2 - T1) and
T1 + 0.9 (T2 - T1) (linear interpolation, searched from the upstream side; T2 the mean over the 5 λ1 behind
the 90 % point, T1 the upstream value). MD: an ensemble of runs (N disks on an L_y strip, reflective walls,
strips of 0.25 λ1), the ensemble-mean profile at each output time in [t_from, t_end] (the shock steady
there), the width per time averaged, its error the jackknife over members. Continuum 1D (granular-continuum
--eps 1 --up 5), the same times, at Δx = d and d/2. No coefficient is tuned: μ, μ_b, κ are Enskog's.
Writes SHOCK_WIDTH.md beside this script. Usage: nice -n 10 benchmarks/continuum/shock_width.py [--members M]
"""
import argparse
import datetime
import subprocess
import sys
import tempfile
from pathlib import Path

import h5py
import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT))
from analysis import closures as cl  # noqa: E402

UP, T_FROM, T_END = 5.0, 4.0, 8.0
PROFILES = {}  # the profiles at T_END, drawn in shock_width.png


def width(x, T):
    """10-90 % width of the rise of T(x) toward the piston (x = 0), upstream at large x."""
    ok = np.isfinite(T)
    x, T = x[ok], T[ok]
    T1 = np.median(T[x > x.max() - 10.0])
    i90 = None
    T2 = T.max()
    for _ in range(3):  # T2: the plateau just behind the front
        lo, hi = T1 + 0.1 * (T2 - T1), T1 + 0.9 * (T2 - T1)
        above_hi = np.where(T >= hi)[0]
        i90 = above_hi.max()
        behind = (x <= x[i90]) & (x >= x[i90] - 5.0)
        T2 = T[behind].mean()
    lo, hi = T1 + 0.1 * (T2 - T1), T1 + 0.9 * (T2 - T1)

    def crossing(level):
        j = np.where(T >= level)[0].max()  # last point above the level; the next one is below
        return x[j] + (T[j] - level) / (T[j] - T[j + 1]) * (x[j + 1] - x[j])
    return crossing(lo) - crossing(hi), T2


def md_runs(binary, members, n, ly, work):
    files = []
    for m in range(members):
        out = Path(work) / f"md{m}.h5"
        subprocess.run([str(binary), "--n", str(n), "--eta", "0.012", "--ly", repr(ly), "--eps", "1", "--ustar", "10",
                        "--up", repr(UP), "--t-therm", "20", "--t-end", repr(T_END), "--dt-out", "0.5", "--dx", "0.25",
                        "--snapshots", "100", "--seed", str(100 + m), "--progress", "off", "--timing", "off",
                        "--out", str(out)], check=True, capture_output=True)
        files.append(out)
    return files


def md_widths(files):
    """Width per member subset: the ensemble-mean T profile (strip moments summed) per time."""
    data = []
    for f in files:
        with h5py.File(f) as h:
            t = h["profiles/time"][:]
            sel = (t >= T_FROM - 1e-9) & (t <= T_END + 1e-9)
            mom = {k: h[f"profiles/{k}"][sel] for k in ("count", "sum_vx", "sum_vy", "sum_vxx", "sum_vyy")}
            data.append(mom)
            x = h["profiles/x"][:]
    def of(subset):
        s = {k: sum(d[k] for d in subset) for k in data[0]}
        with np.errstate(invalid="ignore", divide="ignore"):
            n = s["count"]
            T = 0.5 * ((s["sum_vxx"] - s["sum_vx"] ** 2 / n) + (s["sum_vyy"] - s["sum_vy"] ** 2 / n)) / n
        return np.mean([width(x, T[i] / cl.T1)[0] for i in range(T.shape[0])]), T[-1] / cl.T1
    w, last = of(data)
    PROFILES["MD"] = (x, last)
    jack = np.array([of(data[:i] + data[i + 1:])[0] for i in range(len(data))])
    m = len(data)
    return w, float(np.sqrt((m - 1) / m * np.sum((jack - jack.mean()) ** 2)))


def continuum_width(binary, model, dx, work):
    out = Path(work) / f"{model}_{dx}.h5"
    subprocess.run([str(binary), "--dim", "1", "--eps", "1", "--ustar", "10", "--up", repr(UP), "--eta", "0.012",
                    "--length", "40", "--dx", repr(dx), "--t-end", repr(T_END), "--dt-out", "0.5", "--model", model,
                    "--timing", "off", "--out", str(out)], check=True, capture_output=True)
    with h5py.File(out) as h:
        t, x, T = h["profiles/time"][:], h["profiles/x"][:], h["profiles/T"][:]
    sel = (t >= T_FROM - 1e-9) & (t <= T_END + 1e-9)
    PROFILES[f"{model}, dx = {dx:.4f}"] = (x, T[-1])
    return float(np.mean([width(x, Tk)[0] for Tk in T[sel]]))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--members", type=int, default=8)
    ap.add_argument("--n", type=int, default=4000)
    ap.add_argument("--ly", type=float, default=4.0)
    args = ap.parse_args()
    d = cl.diameter(0.012)
    with tempfile.TemporaryDirectory() as work:
        w_md, se_md = md_widths(md_runs(ROOT / "build/bin/granular-md", args.members, args.n, args.ly, work))
        cont = {(m, dx): continuum_width(ROOT / "build/bin/granular-continuum", m, dx, work)
                for m in ("navier-stokes", "euler") for dx in (d, d / 2)}
    commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip()
    lines = ["# Elastic piston shock width: Navier-Stokes, Euler and MD", "",
             f"Written by `nice -n 10 benchmarks/continuum/shock_width.py --members {args.members} --n {args.n} "
             f"--ly {args.ly:g}` on {datetime.date.today()} at commit {commit}. u_p = {UP:g}, ε = 1, η1 = 0.012; "
             f"10-90 % temperature width averaged over the output times in [{T_FROM:g}, {T_END:g}].", "",
             "| model | grid | 10-90 % width (λ1) | width / MD's |", "| --- | --- | --- | --- |",
             f"| MD, {args.members} members of N = {args.n} (L_y = {args.ly:g} λ1) | strips 0.25 λ1 | "
             f"{w_md:.3f} ± {se_md:.3f} | 1 |"]
    for (m, dx), w in cont.items():
        lines.append(f"| {m} | Δx = {dx:.4f} λ1 | {w:.3f} | **{w / w_md:.3f} ± {w * se_md / w_md ** 2:.3f}** |")
    lines += ["", "`shock_width.png`: the temperature profiles at t = 8 (MD: the ensemble's), each shifted to put its "
              "half-way point at 0."]
    (HERE / "SHOCK_WIDTH.md").write_text("\n".join(lines) + "\n")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 3.5))
    for name, (x, T) in PROFILES.items():
        ok = np.isfinite(T)
        T1, T2 = np.median(T[ok][x[ok] > x[ok].max() - 10]), np.max(T[ok])
        half = x[ok][np.where(T[ok] >= 0.5 * (T1 + T2))[0].max()]
        ax.plot(x - half, T, "o" if name == "MD" else "-", ms=3, label=name)
    ax.set_xlim(-8, 8)
    ax.set_xlabel(r"$x - x_{1/2}$ [$\lambda_1$]")
    ax.set_ylabel(r"$T/T_1$")
    ax.set_title(r"elastic piston shock, $u_p = 5$, $t = 8$")
    ax.legend(fontsize="small")
    fig.tight_layout()
    fig.savefig(HERE / "shock_width.png", dpi=120)
    print("\n".join(lines))


if __name__ == "__main__":
    main()

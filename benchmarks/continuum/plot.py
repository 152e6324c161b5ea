"""Figures of the granular-continuum benchmark runs (benchmarks/continuum/run.sh): the 1D paper case on
the x–t plane (temperature and density, with the shock front of SPEC section 5: the largest x where
T >= (T1 + T_peak)/2), and the 2D density snapshots. Prints the front position x_s(t)."""
import sys

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def front(T):
    return np.array([0.0 if Ti.max() <= 1.5 else x[np.nonzero(Ti >= (1 + Ti.max()) / 2)[0].max()] for Ti in T])


run1d, run2d, outdir = sys.argv[1:4]
with h5py.File(run1d) as f:
    g = f["profiles"]
    t, x, T, rho = g["time"][:], g["x"][:], g["T"][:], g["density"][:]
xs = front(T)
fig, ax = plt.subplots(1, 2, figsize=(11, 5), sharey=True)
for a, field, name, cmap in ((ax[0], T, "T/T1", "inferno"), (ax[1], rho, "rho/rho1", "viridis")):
    m = a.pcolormesh(x, t, field, shading="auto", cmap=cmap)
    fig.colorbar(m, ax=a, label=name)
    a.plot(xs, t, "c-", lw=1, label="front (T midpoint)")
    a.set_xlim(0, 20)
    a.set_xlabel("x / lambda1 (piston frame)")
    a.set_title(f"1D continuum, u_p = 20, u* = 10, eps = 0.95: {name}")
ax[0].set_ylabel("t / (lambda1/u_rms1)")
ax[0].legend(loc="upper right")
fig.tight_layout()
fig.savefig(f"{outdir}/xt_1d.png", dpi=90)
print("front x_s(t), 1D paper case:")
for k in range(0, len(t), 6):
    v = (xs[min(k + 3, len(t) - 1)] - xs[max(k - 3, 0)]) / (t[min(k + 3, len(t) - 1)] - t[max(k - 3, 0)])
    print(f"  t = {t[k]:.2f}  x_s = {xs[k]:.3f}  dx_s/dt = {v:+.2f}")

with h5py.File(run2d) as f:
    n = len(f["snapshots"])
    fig, ax = plt.subplots(1, n, figsize=(3.6 * n, 4.2), sharey=True)
    for i in range(n):
        s = f[f"snapshots/{i}"]
        m = ax[i].pcolormesh(s["x"][:], s["y"][:], s["density"][:].T, shading="auto", cmap="viridis")
        ax[i].set_xlim(0, 15)
        ax[i].set_aspect("equal")
        ax[i].set_title(f"rho/rho1, t = {s.attrs['time']:.2f}")
        ax[i].set_xlabel("x / lambda1")
        fig.colorbar(m, ax=ax[i], orientation="horizontal", pad=0.15)
    ax[0].set_ylabel("y / lambda1")
    fig.tight_layout()
    fig.savefig(f"{outdir}/snapshots_2d.png", dpi=80)
    g = f["profiles"]
    t, x, r = g["time"][:], g["x"][:], g["density_rms"][:]
print("2D transverse density RMS (mean over the band), paper grid:")
for k in range(0, len(t), 10):
    bands = [r[k][(x >= a) & (x < b)].mean() for a, b in ((0, 1.5), (1.5, 3), (3, 5))]
    print(f"  t = {t[k]:.2f}  [0,1.5): {bands[0]:.4f}  [1.5,3): {bands[1]:.4f}  [3,5): {bands[2]:.4f}")

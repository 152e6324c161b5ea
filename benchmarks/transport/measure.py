#!/usr/bin/python3
"""Shear viscosity and thermal conductivity of the MD gas against Enskog's (SPEC section 10).

For each packing fraction η1 the MD engine (build/bin/granular-md) runs an elastic gas at rest with y
periodic, thermalised, then given at t = 0 a transverse shear mode v_y += A cos(kx) or a temperature
mode T(1 + a cos kx) (--mode, setup/modes.hpp), k = π/L_x the fundamental between the resting piston
and the far wall. The box: L_x = max(π/0.2 λ1, π/0.1 d) (kλ1 <= 0.2 and kd <= 0.1), the height giving
N disks. Per member, the mode's amplitude is the cosine projection of the strip profiles:
* shear: Â(t) = 2 Σ v_y cos(kx) / N, which decays at Γ = μ k²/ρ;
* thermal: the entropy part of the mode, Ŝ = δT̂ - T Z δρ̂/ρ (T ds = c_v dT - (T/ρ²)(∂p/∂T)_ρ dρ, c_v = 1,
  (∂p/∂T)_ρ = ρZ: sound is isentropic and leaves it), which decays at Γ = κ k²/(ρ c_p),
  c_p = 1 + Z²/(Z + ηZ') (Z = Z_H, elastic).
Γ is fitted (A0 e^{-Γt}, least squares) to the members' mean over t in [0, t_fit], with t_fit = 1.2/Γ_Enskog,
its error by the jackknife over members. Ŝ keeps a damped sound oscillation (the mode is not exactly
adiabatic at kλ = 0.2): the thermal fit is A e^{-Γt} + B e^{-γt} cos(ωt + φ) over t_fit = 2.5/Γ_Enskog. The Enskog rate uses μ, κ (analysis.closures.enskog_transport)
at the mean temperature over the fit window (the viscous heating raises it by a few per cent).
Writes RESULTS.md beside this script. Usage: nice -n 10 benchmarks/transport/measure.py [--members M] [--n N]
"""
import argparse
import datetime
import subprocess
import sys
import tempfile
from pathlib import Path

import h5py
import numpy as np
from scipy.optimize import curve_fit

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT))
from analysis import closures as cl  # noqa: E402

ETAS = (0.012, 0.1, 0.3, 0.4)
AMPLITUDE = {"shear": 0.25, "thermal": 0.2}
N_STRIPS = 64


K_LAMBDA = 0.2  # the largest kλ1 (--k-lambda)


def box(eta, n):
    d, n1 = cl.diameter(eta), cl.number_density(eta)
    lx = max(np.pi / K_LAMBDA, np.pi / 0.1 * d)
    return lx, n / (n1 * lx), d


def enskog_rate(mode, eta, T, k):
    mu, _, kappa = cl.enskog_transport(T, eta, eta)
    if mode == "shear":
        return mu * k * k
    z, dz = cl.z_granular(eta, 1.0), cl.dz_granular_deta(eta, 1.0)
    cp = 1.0 + z * z / (z + eta * dz)
    return kappa * k * k / cp


def run(binary, mode, eta, n, seed, t_end, work):
    lx, ly, _ = box(eta, n)
    out = Path(work) / f"{mode}_{eta}_{seed}.h5"
    dt_out = max(0.05, round(t_end / 200, 2))
    t_end = dt_out * np.ceil(t_end / dt_out)
    cmd = [str(binary), "--n", str(n), "--eta", str(eta), "--ly", repr(ly), "--eps", "1", "--up", "0",
           "--walls", "periodic", "--t-therm", "20", "--t-end", repr(t_end), "--dt-out", repr(dt_out),
           "--dx", repr(lx / N_STRIPS * (1 + 1e-12)), "--snapshots", repr(2 * t_end), "--mode", mode,
           "--mode-amplitude", repr(AMPLITUDE[mode]), "--seed", str(seed), "--progress", "off", "--timing", "off",
           "--out", str(out)]
    subprocess.run(cmd, check=True, capture_output=True)
    with h5py.File(out) as h:
        k, lx = float(h.attrs["mode_wavenumber"]), float(h.attrs["lx"])
        x, t = h["profiles/x"][:], h["profiles/time"][:]
        inside = x + 0.5 * (x[1] - x[0]) <= lx * (1 + 1e-9)
        x = x[inside]
        c = h["profiles/count"][:, inside]
        cos = np.cos(k * x)
        T_over_T1 = h["profiles/T"][:, inside]
        # (a strip's T is about its own mean velocity: biased low by 1/count, corrected here)
        mean_T = np.nansum(T_over_T1 * c * c / np.maximum(c - 1, 1), 1) / c.sum(1) * cl.T1
        if mode == "shear":
            amp = 2 * (h["profiles/sum_vy"][:, inside] * cos).sum(1) / c.sum(1)
        else:
            rho = h["profiles/density"][:, inside]
            dT = 2 * np.nanmean((T_over_T1 - np.nanmean(T_over_T1, 1, keepdims=True)) * cos, 1)
            drho = 2 * np.mean((rho - rho.mean(1, keepdims=True)) * cos, 1)
            amp = dT - (mean_T / cl.T1) * cl.z_henderson(eta) * drho / rho.mean(1)
    out.unlink()
    return t, amp, mean_T, k


def fit_rate(t, amp, t_fit, omega=None):
    """Γ of A e^{-Γt} fitted over [0, t_fit]; with omega (the thermal mode), of A e^{-Γt} + B e^{-γt} cos(ωt + φ),
    the sound left in Ŝ by a mode that is not exactly adiabatic at this kλ (ω starting at c k)."""
    m = (t >= 0) & (t <= t_fit)
    if omega is None:
        (a0, g), _ = curve_fit(lambda s, a, g: a * np.exp(-g * s), t[m], amp[m], p0=(amp[m][0], 1.0 / t_fit))
        return g
    f = lambda s, a, g, b, gs, w, ph: a * np.exp(-g * s) + b * np.exp(-gs * s) * np.cos(w * s + ph)  # noqa: E731
    p, _ = curve_fit(f, t[m], amp[m], p0=(amp[m][0], 2.5 / t_fit, 0.1 * amp[m][0], 2.5 / t_fit, omega, 0.0),
                     maxfev=20000)
    return p[1]


def measure(binary, mode, eta, n, members, work):
    lx, ly, d = box(eta, n)
    k = np.pi / lx
    guess = enskog_rate(mode, eta, cl.T1, k)
    # (the thermal fit also resolves the sound left in Ŝ: a few of its periods)
    t_fit = (1.2 if mode == "shear" else 2.5) / guess
    omega = None if mode == "shear" else float(cl.sound_speed_eos(cl.T1, eta, 1.0)) * k
    series = [run(binary, mode, eta, n, 1000 + s, t_fit, work) for s in range(members)]
    t = series[0][0]
    amps = np.array([s[1] for s in series])
    temps = np.array([s[2] for s in series])
    rate = fit_rate(t, amps.mean(0), t_fit, omega)
    jack = np.array([fit_rate(t, np.delete(amps, i, 0).mean(0), t_fit, omega) for i in range(members)])
    se = np.sqrt((members - 1) / members * np.sum((jack - jack.mean()) ** 2))
    window = (t >= 0) & (t <= t_fit)
    T_mean = float(temps[:, window].mean())
    expected = enskog_rate(mode, eta, T_mean, k)
    return dict(mode=mode, eta=eta, n=n, members=members, lx=lx, ly=ly, k_lambda=k, k_d=k * d, t_fit=t_fit,
                T_over_T1=T_mean / cl.T1, rate=rate, rate_se=se, enskog=expected, ratio=rate / expected,
                ratio_se=se / expected)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--members", type=int, default=6)
    ap.add_argument("--n", type=int, default=10000)
    ap.add_argument("--binary", default=str(ROOT / "build/bin/granular-md"))
    ap.add_argument("--k-lambda", type=float, default=K_LAMBDA, help="the largest k lambda1 (the box length)")
    ap.add_argument("--etas", type=float, nargs="+", default=ETAS)
    ap.add_argument("--modes", nargs="+", default=["shear", "thermal"])
    ap.add_argument("--out", default=str(HERE / "RESULTS.md"))
    args = ap.parse_args()
    globals()["K_LAMBDA"] = args.k_lambda
    rows = []
    with tempfile.TemporaryDirectory() as work:
        for eta in args.etas:
            for mode in args.modes:
                r = measure(args.binary, mode, eta, args.n, args.members, work)
                print(r, flush=True)
                rows.append(r)
    commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip()
    lines = ["# MD-measured transport coefficients against Enskog", "",
             f"Written by `nice -n 10 benchmarks/transport/measure.py {' '.join(sys.argv[1:])}` on "
             f"{datetime.date.today()} at commit {commit}. Elastic gas at rest, y periodic, thermalised for 20 "
             "collision times; at t = 0 a shear mode (A = 0.25 u_rms1) or a temperature mode (a = 0.2); the decay "
             "rate Γ fitted to the members' mean amplitude over t in [0, 1.2/Γ_Enskog] (shear: A e^{-Γt}) or "
             "[0, 2.5/Γ_Enskog] (thermal, the entropy part Ŝ: A e^{-Γt} + B e^{-γt} cos(ωt + φ)), jackknife errors "
             "over members; Enskog at the mean measured temperature of that window (T/T1 column).", "",
             "| η | mode | N | members | L_x (λ1) | kλ1 | kd | T/T1 | Γ measured | Γ Enskog | measured/Enskog |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        lines.append(f"| {r['eta']:g} | {'μ (shear)' if r['mode'] == 'shear' else 'κ (thermal)'} | {r['n']} | "
                     f"{r['members']} | {r['lx']:.1f} | {r['k_lambda']:.3f} | {r['k_d']:.3f} | {r['T_over_T1']:.3f} | "
                     f"{r['rate']:.4g} ± {r['rate_se']:.2g} | {r['enskog']:.4g} | "
                     f"**{r['ratio']:.3f} ± {r['ratio_se']:.3f}** |")
    Path(args.out).write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()

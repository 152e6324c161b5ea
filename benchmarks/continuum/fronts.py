"""Shock-front summary of 1D granular-continuum runs (benchmarks/continuum/run.sh): for each file, the
front x_s(t) (largest x with T >= (T1 + T_peak)/2, SPEC section 5), its first maximum, the minimum
after it (pullback), x_s(6), the smoothed minimum front speed and the speed over the last unit of time.
Usage: fronts.py LABEL=FILE ..."""
import sys

import h5py
import numpy as np

print("| run | first max x_s (t) | min x_s after it (t) | min dx_s/dt (t) | x_s(t_end) | speed over last 1 |")
print("| --- | --- | --- | --- | --- | --- |")
for arg in sys.argv[1:]:
    label, path = arg.rsplit("=", 1)
    try:
        f = h5py.File(path)
    except OSError:
        print(f"| {label} | (run stopped, see the log) | | | | |")
        continue
    g = f["profiles"]
    t, x, T = g["time"][:], g["x"][:], g["T"][:]
    xs = np.array([0.0 if Ti.max() <= 1.5 else x[np.nonzero(Ti >= (1 + Ti.max()) / 2)[0].max()] for Ti in T])
    v = np.convolve(np.gradient(xs, t), np.ones(7) / 7, "same")
    inner = slice(7, len(t) - 7)
    kv = 7 + int(np.argmin(v[inner]))
    # first local maximum of the smoothed front (end of the initial deceleration)
    xs_s = np.convolve(xs, np.ones(5) / 5, "same")
    kmax = next((k for k in range(5, len(t) - 5) if xs_s[k] >= xs_s[k - 3] and xs_s[k] > xs_s[k + 3]), len(t) - 1)
    kmin = kmax + int(np.argmin(xs[kmax:]))
    last = int(np.searchsorted(t, t[-1] - 1.0))
    print(f"| {label} | {xs[kmax]:.2f} ({t[kmax]:.2f}) | {xs[kmin]:.2f} ({t[kmin]:.2f}) | {v[kv]:+.2f} ({t[kv]:.2f}) "
          f"| {xs[-1]:.2f} | {(xs[-1] - xs[last]) / (t[-1] - t[last]):.2f} |")

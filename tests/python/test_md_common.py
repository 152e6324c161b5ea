"""Shared helpers of the MD-engine tests: running granular-md and the elastic Rankine-Hugoniot
solution with Henderson's equation of state (SPEC sections 1 and 2, code units m = u_rms1 = λ1 = 1,
T1 = 1/2)."""
from pathlib import Path
import subprocess

import numpy as np
from scipy.optimize import brentq

T1 = 0.5


def run_md(bin_dir: Path, out: Path, cwd=None, **flags) -> Path:
    """Runs granular-md with --flag value pairs (underscores become dashes); returns out."""
    cmd = [str(bin_dir / "granular-md"), "--progress", "off", "--out", str(out)]
    for k, v in flags.items():
        cmd += ["--" + k.replace("_", "-"), str(v)]
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=cwd)
    assert proc.returncode == 0, proc.stderr
    return out


def g2(eta):
    return (1 - 7 * eta / 16) / (1 - eta) ** 2


def z_henderson(eta):
    return (1 + eta**2 / 8) / (1 - eta) ** 2


def rankine_hugoniot(up, eta1, n1):
    """Elastic piston shock in a hard-disk gas at rest (n1, T1): compression r = n2/n1, shock speed
    in the piston frame u_p/(r - 1), and T2, from mass, momentum and the Hugoniot
    e2 - e1 = ½(p1 + p2)(1/n1 - 1/n2) with e = T (2D, m = 1) and p = n T Z_H(η)."""
    p1 = n1 * T1 * z_henderson(eta1)

    def state(r):
        D = r * up / (r - 1)  # lab-frame shock speed from mass conservation
        p2 = p1 + n1 * D * up  # momentum
        return p2, p2 / (r * n1 * z_henderson(eta1 * r))

    def residual(r):
        p2, T2 = state(r)
        return T2 - T1 - 0.5 * (p1 + p2) * (1 / n1 - 1 / (r * n1))

    r = brentq(residual, 1.0 + 1e-9, 0.9 / eta1)
    return r, up / (r - 1), state(r)[1]


def front_positions(x, T, threshold):
    """Largest x where the (3-strip smoothed) temperature is at least threshold, interpolated."""
    T = np.nan_to_num(T)
    Ts = T.copy()
    Ts[:, 1:-1] = (T[:, :-2] + T[:, 1:-1] + T[:, 2:]) / 3
    xs = np.full(T.shape[0], np.nan)
    for k, row in enumerate(Ts):
        idx = np.nonzero(row >= threshold)[0]
        if len(idx) == 0 or idx[-1] + 1 >= len(x):
            continue
        j = idx[-1]
        xs[k] = x[j] + (row[j] - threshold) / (row[j] - row[j + 1]) * (x[j + 1] - x[j])
    return xs

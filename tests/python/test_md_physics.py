"""MD engine against kinetic theory: equilibrium hard-disk gas (Maxwellian velocities by a
Kolmogorov-Smirnov test, virial pressure against n T Z_H(η) within 1.5 %, collision rate against
Enskog's ν = 2 n d g2 √(πT/m) within 2 %, elastic energy conservation) and the elastic piston shock
against Rankine-Hugoniot with Henderson's EOS (front speed within 3 %)."""
import math

import h5py
import numpy as np
import pytest
from scipy import stats

from test_md_common import T1, front_positions, g2, rankine_hugoniot, run_md, z_henderson

DT_OUT = 0.5
# (η, L_y, N, strip width): periodic in y, so only the piston and far wall are walls.
EQUILIBRIA = {0.012: (17.2, 3000, 2.0), 0.1: (20.0, 2000, 2.0), 0.3: (60.0, 2000, 5.0)}


@pytest.fixture(scope="module")
def equilibrium(bin_dir, tmp_path_factory):
    runs = {}
    for eta, (ly, n, dx) in EQUILIBRIA.items():
        out = tmp_path_factory.mktemp("eq") / f"eq{eta}.h5"
        runs[eta] = run_md(bin_dir, out, n=n, eta=eta, ly=ly, eps=1, up=0, t_therm=10, t_end=40, dt_out=DT_OUT,
                           dx=dx, walls="periodic", snapshots="0,20,40", seed=4)
    return runs


def interior(f):
    """Pooled raw moments of the strips away from the piston and far wall (6 d plus a strip)."""
    a, p = f.attrs, f["profiles"]
    x, d, lx = p["x"][:], a["d"], a["lx"]
    dx = x[1] - x[0]
    sel = (x - dx / 2 > 6 * d) & (x + dx / 2 < lx - 6 * d)
    k = slice(1, None)  # intervals of full length Δt_out
    s = {name: p[name][k, sel].sum() for name in
         ("count", "sum_vx", "sum_vy", "sum_vxx", "sum_vyy", "sum_virial_xx", "sum_virial_yy", "collisions")}
    samples = p["count"][k, sel].shape[0]
    area = sel.sum() * dx * a["ly"]
    n = s["count"] / (samples * area)
    c2 = s["sum_vxx"] + s["sum_vyy"] - (s["sum_vx"] ** 2 + s["sum_vy"] ** 2) / s["count"]
    T = 0.5 * c2 / s["count"]  # T = (m/2)<|c|²>
    p_kin = n * T
    p_coll = 0.5 * (s["sum_virial_xx"] + s["sum_virial_yy"]) / (samples * area * DT_OUT)
    rate = 2 * s["collisions"] / (s["count"] * DT_OUT)  # collisions per disk per unit time
    return n, T, p_kin + p_coll, rate


@pytest.mark.parametrize("eta", list(EQUILIBRIA))
def test_virial_pressure_matches_henderson(equilibrium, eta):
    with h5py.File(equilibrium[eta]) as f:
        n, T, p, _ = interior(f)
        eta_local = n * math.pi * f.attrs["d"] ** 2 / 4
    assert eta_local == pytest.approx(eta, rel=0.02)
    assert p / (n * T * z_henderson(eta_local)) == pytest.approx(1.0, abs=0.015)


@pytest.mark.parametrize("eta", list(EQUILIBRIA))
def test_sampled_pressure_fields_are_those_of_the_raw_moments(equilibrium, eta):
    # The engine's p and p_xx fields (in p1 = n1 T1 Z_H(η1)) rebuilt from its raw strip sums:
    # kinetic Σ(c_x² - ū_x²)/A plus collisional Σ J_x r_x / (A Δt_out), to round-off. Checks the
    # collisional term's factors and its division by the output interval (at η = 0.1, 0.3 it is 24 %
    # and 78 % of p; the test above compares the raw sums with theory). (The per-strip fields are
    # below n T Z_H by about 1/N_k: the kinetic temperature about each strip's own mean velocity.)
    with h5py.File(equilibrium[eta]) as f:
        a, prof = f.attrs, f["profiles"]
        x = prof["x"][:]
        dx = x[1] - x[0]
        inside = x + dx / 2 <= a["lx"]  # whole strips (the last one is partial)
        raw = {k: prof[k][1:, inside] for k in ("count", "sum_vx", "sum_vy", "sum_vxx", "sum_vyy",
                                                  "sum_virial_xx", "sum_virial_yy")}
        area = dx * a["ly"]
        pxx = (raw["sum_vxx"] - raw["sum_vx"] ** 2 / raw["count"]) / area + raw["sum_virial_xx"] / (area * DT_OUT)
        pyy = (raw["sum_vyy"] - raw["sum_vy"] ** 2 / raw["count"]) / area + raw["sum_virial_yy"] / (area * DT_OUT)
        np.testing.assert_allclose(prof["pxx"][1:, inside], pxx / a["p1"], rtol=1e-9)
        np.testing.assert_allclose(prof["p"][1:, inside], 0.5 * (pxx + pyy) / a["p1"], rtol=1e-9)
        assert raw["sum_virial_xx"].sum() > 0


@pytest.mark.parametrize("eta", list(EQUILIBRIA))
def test_collision_rate_matches_enskog(equilibrium, eta):
    with h5py.File(equilibrium[eta]) as f:
        n, T, _, rate = interior(f)
        d = f.attrs["d"]
    eta_local = n * math.pi * d**2 / 4
    enskog = 2 * n * d * g2(eta_local) * math.sqrt(math.pi * T)
    assert rate / enskog == pytest.approx(1.0, abs=0.02)
    if eta == 0.012:  # units of SPEC section 1: one collision per disk per unit time at η1
        assert rate == pytest.approx(1.0, abs=0.02)


@pytest.mark.parametrize("eta", list(EQUILIBRIA))
def test_velocities_are_maxwellian(equilibrium, eta):
    with h5py.File(equilibrium[eta]) as f:
        for i in ("0", "1", "2"):
            g = f["snapshots"][i]
            vx, vy = g["vx"][:], g["vy"][:]
            # 2D Maxwellian at T1: components normal with variance T1/m, speeds Rayleigh
            assert stats.kstest(vx / math.sqrt(T1), "norm").pvalue > 0.01
            assert stats.kstest(vy / math.sqrt(T1), "norm").pvalue > 0.01
            assert stats.kstest(np.hypot(vx, vy), stats.rayleigh(scale=math.sqrt(T1)).cdf).pvalue > 0.01


def test_ks_rejects_the_unthermalised_state(bin_dir, tmp_path):
    out = run_md(bin_dir, tmp_path / "raw.h5", n=2000, eps=1, up=0, t_therm=0, t_end=0.05, snapshots="0")
    with h5py.File(out) as f:
        g = f["snapshots/0"]
        speed = np.hypot(g["vx"][:], g["vy"][:])
    assert np.allclose(speed, 1.0)  # equal speeds u_rms1 before thermalisation
    assert stats.kstest(speed, stats.rayleigh(scale=math.sqrt(T1)).cdf).pvalue < 1e-6


@pytest.mark.parametrize("eta", list(EQUILIBRIA))
def test_elastic_run_conserves_energy(equilibrium, eta):
    with h5py.File(equilibrium[eta]) as f:
        ke = f["diagnostics/kinetic_energy"][:]
        n = f.attrs["n"]
        assert f.attrs["max_overlap"] < 1e-10 * f.attrs["d"]
    assert ke[0] == pytest.approx(0.5 * n, rel=1e-12)  # equal initial speeds u_rms1 = 1
    assert np.max(np.abs(ke - ke[0])) / ke[0] < 1e-10


def test_elastic_piston_shock_speed_matches_rankine_hugoniot(bin_dir, tmp_path):
    """u_p = 5 into the gas at rest: the front (smoothed T at half the jump) moves at
    u_p/(r - 1) in the piston frame. One run's front jitters by ~3 %, so four seeds are averaged;
    two are elastic (ε = 1), two have ε = 0.9 with a threshold no collision reaches."""
    up, t_end = 5.0, 12.0
    ratios = []
    for seed, eps, ustar in ((1, 1, 10), (2, 1, 10), (3, 0.9, 1e6), (4, 0.9, 1e6)):
        out = run_md(bin_dir, tmp_path / f"shock{seed}.h5", n=10000, ly=10, eps=eps, ustar=ustar, up=up,
                     t_therm=5, t_end=t_end, dt_out=0.05, snapshots="100", seed=seed)
        with h5py.File(out) as f:
            a, p = f.attrs, f["profiles"]
            r, speed, T2 = rankine_hugoniot(up, a["eta"], a["n1"])
            assert a["n_inelastic_collisions"] == 0
            t, x, T = p["time"][:], p["x"][:], p["T"][:]
            xs = front_positions(x, T, 0.5 * (1 + T2 / T1))
            late = (t >= 2) & np.isfinite(xs)
            ratios.append(np.polyfit(t[late], xs[late], 1)[0] / speed)
            # the shocked plateau (behind the front, away from the piston) has the RH state
            k = np.nonzero(t >= t_end / 2)[0]
            plateau = (x[None, :] > 2) & (x[None, :] < 0.6 * speed * t[k, None])
            assert np.nanmean(np.where(plateau, p["density"][k], np.nan)) == pytest.approx(r, rel=0.03)
            assert np.nanmean(np.where(plateau, T[k], np.nan)) == pytest.approx(T2 / T1, rel=0.03)
    assert np.mean(ratios) == pytest.approx(1.0, abs=0.03), ratios


def test_huge_threshold_is_exactly_elastic(bin_dir, tmp_path):
    a = run_md(bin_dir, tmp_path / "a.h5", n=2000, ly=5, eps=1, up=5, t_therm=2, t_end=1, snapshots="100",
               timing="off")
    b = run_md(bin_dir, tmp_path / "b.h5", n=2000, ly=5, eps=0.9, ustar=1e6, up=5, t_therm=2, t_end=1,
               snapshots="100", timing="off")
    with h5py.File(a) as fa, h5py.File(b) as fb:
        for name in ("count", "sum_vx", "sum_vxx", "sum_virial_xx"):
            assert np.array_equal(fa["profiles"][name][:], fb["profiles"][name][:])


@pytest.mark.parametrize("ustar", [0.0, 1.0, 2.0])
def test_homogeneous_cooling_follows_threshold_corrected_rate(bin_dir, tmp_path, ustar):
    """Piston at rest, periodic y, ε = 0.8: T(t) from the kinetic energy against the integrated
    dT/dt = ζ*/ρ of SPEC section 2 (Brilliantov & Pöschel cooling times the threshold fraction
    F = e^{-s}(1 + s), s = u*²/(4T)). Measured within 2 % after the gas has cooled by up to 45 %
    (the residue is the known non-Maxwellian/correlation correction); 4 % allowed."""
    from scipy.integrate import solve_ivp

    out = run_md(bin_dir, tmp_path / "cool.h5", n=6000, ly=24, eps=0.8, ustar=ustar, up=0, t_therm=5, t_end=4,
                 dt_out=0.25, walls="periodic", snapshots="100", seed=3)
    with h5py.File(out) as f:
        a, d = f.attrs, f["diagnostics"]
        t, T = d["time"][:], d["kinetic_energy"][:] / a["n"]  # 2D: KE = N T
        eta, diam, eps = a["eta"], a["d"], a["eps"]

    def rate(_, y):
        s = ustar**2 / (4 * y[0])
        fraction = math.exp(-s) * (1 + s)
        return [-(4 / (diam * math.sqrt(math.pi))) * (1 - eps**2) * eta * g2(eta) * y[0] ** 1.5 * fraction]

    theory = solve_ivp(rate, (0, t[-1]), [T[0]], t_eval=t, rtol=1e-10).y[0]
    assert T[-1] < 0.85 * T[0]  # it does cool
    np.testing.assert_allclose(T, theory, rtol=0.04)

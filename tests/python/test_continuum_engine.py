"""granular-continuum at the HDF5 level (SPEC sections 4 and 7): layout and provenance, flag errors,
the non-physical-state stop, and homogeneous cooling with the threshold against scipy's solve_ivp."""
import math
import signal
import subprocess
import time

import h5py
import numpy as np
import pytest
from scipy.integrate import solve_ivp

from analysis import open_group, provenance
from analysis.closures import z_granular
from conftest import run


def euler(bin_dir):
    return bin_dir / "granular-continuum"


def test_riemann_output_layout_and_provenance(bin_dir, tmp_path):
    out = tmp_path / "sod.h5"
    r = run([euler(bin_dir), "--problem", "riemann", "--eos", "ideal", "--gamma", "1.4", "--left", "1,0,1",
             "--right", "0.125,0,0.1", "--x0", "0.5", "--length", "1", "--cells", "400", "--t-end", "0.25",
             "--dt-out", "0.05", "--out", out])
    assert r.returncode == 0, r.stderr
    ds = open_group(out, "profiles")
    for v in ("density", "ux", "uy", "T", "Txx", "Tyy", "p", "pxx"):
        assert ds[v].dims == ("time", "x"), v
    np.testing.assert_allclose(ds["time"], [0, 0.05, 0.1, 0.15, 0.2, 0.25], atol=1e-12)
    assert ds.sizes["x"] == 400
    np.testing.assert_allclose(ds["pxx"], ds["p"])
    # in the units of the given states, not SPEC's (which the piston's outputs carry)
    assert {ds[v].attrs["units"] for v in ("density", "T", "p", "ux", "time", "x")} == {"code (of --left, --right)"}
    # Sod at t = 0.25: star-region plateau p* = 0.30313, u* = 0.92745 (Toro table 4.2).
    final = ds.sel(time=0.25)
    plateau = final.where((final.x > 0.55) & (final.x < 0.65), drop=True)
    np.testing.assert_allclose(plateau["p"], 0.30313, rtol=2e-3)
    np.testing.assert_allclose(plateau["ux"], 0.92745, rtol=2e-3)
    a = provenance(out)
    assert a["engine"] == "granular-continuum" and a["problem"] == "riemann" and a["eos"] == "ideal"
    assert a["cells"] == 400 and a["cell_updates_per_second"] > 0 and a["wall_seconds"] >= 0
    assert set(a) >= {"version", "git_commit", "d", "riemann", "limiter", "cfl"}


def test_piston_2d_profiles_and_snapshots(bin_dir, tmp_path):
    out = tmp_path / "p2.h5"
    r = run([euler(bin_dir), "--dim", "2", "--length", "12", "--height", "4", "--dx", "0.25", "--t-end", "0.6",
             "--dt-out", "0.1", "--snapshots", "0.5,0.3,2", "--perturb", "0.1", "--seed", "3", "--perturb-mode", "density",
             "--out", out])
    assert r.returncode == 0, r.stderr
    ds = open_group(out, "profiles")
    assert ds["density_rms"].dims == ("time", "x")
    # Initial state (density mode): ρ/ρ1 = 1 ± the perturbations (below), T = T1, u = -u_p (p = ρ T Z: not isobaric).
    first = ds.isel(time=0)
    np.testing.assert_allclose(first["T"], 1.0, rtol=1e-12)
    np.testing.assert_allclose(first["ux"], -20.0, rtol=1e-12)
    a = provenance(out)
    assert a["ny"] == 16 and a["nx"] == 48 and abs(a["d"] - 0.039028) < 1e-5 and a["perturb_mode"] == "density"
    # given out of order, one after t_end: the groups in time order, and the list of those written
    np.testing.assert_allclose(a["snapshots_written"], [0.3, 0.5])
    for i, t in enumerate((0.3, 0.5)):
        snap = open_group(out, f"snapshots/{i}")
        assert snap["density"].dims == ("x", "y") and snap["T"].shape == (48, 16)
        assert snap.attrs["time"] == pytest.approx(t)
    # The shocked gas near the piston is hot and at rest; the upstream gas still at T1.
    last = ds.isel(time=-1)
    assert float(last["T"].isel(x=2)) > 50 and abs(float(last["ux"].isel(x=2))) < 2
    assert float(last["T"].isel(x=-1)) == pytest.approx(1.0, rel=1e-3)  # perturbations are not isobaric
    # Same seed, same field; another seed, another field.
    out2 = tmp_path / "p2b.h5"
    run([euler(bin_dir), "--dim", "2", "--length", "12", "--height", "4", "--dx", "0.25", "--t-end", "0",
         "--seed", "4", "--out", out2])
    d2 = open_group(out2, "profiles").isel(time=0)["density_rms"]
    assert not np.allclose(d2, first["density_rms"])


def test_initial_perturbations_are_the_specified_random_cells(bin_dir, tmp_path):
    # SPEC section 4: density perturbations of standard deviation σ = 0.1 on 0.5 λ1 x 0.5 λ1 cells,
    # clipped at 3σ. On 0.25 λ1 grid cells each perturbation cell is a 2 x 2 block of equal values;
    # the 24 x 8 = 192 independent cells give the mean 1 and the standard deviation σ within 4
    # standard errors (σ/√192 = 0.0072 and σ/√384 = 0.0051).
    out = tmp_path / "p0.h5"
    r = run([euler(bin_dir), "--dim", "2", "--length", "12", "--height", "4", "--dx", "0.25", "--t-end", "0",
             "--snapshots", "0", "--perturb", "0.1", "--seed", "3", "--out", out])
    assert r.returncode == 0, r.stderr
    rho = open_group(out, "snapshots/0")["density"].values
    assert rho.shape == (48, 16)
    blocks = rho.reshape(24, 2, 8, 2)
    np.testing.assert_array_equal(np.ptp(blocks, axis=(1, 3)), 0.0)
    cells = blocks[:, 0, :, 0]
    assert abs(cells.mean() - 1.0) < 4 * 0.1 / math.sqrt(cells.size)
    assert abs(cells.std(ddof=1) - 0.1) < 4 * 0.1 / math.sqrt(2 * cells.size)
    assert cells.min() >= 0.7 and cells.max() <= 1.3


@pytest.mark.parametrize("riemann, planar", [("hybrid", True), ("hlle", True), ("hllc", False)])
def test_planar_piston_shock_stays_planar_in_2d(bin_dir, tmp_path, riemann, planar):
    # An elastic piston shock (ε = 1: no cooling, no physical instability) seeded with density
    # perturbations of 1e-6: the density's relative variation across y must stay at the seed's level
    # behind the shock too. Plain HLLC has no dissipation along the front and breaks it up into an
    # odd-even zigzag (Quirk 1994): 2e-2 by t = 1.5 here. The hybrid takes HLLE across strong shocks.
    out = tmp_path / f"planar_{riemann}.h5"
    r = run([euler(bin_dir), "--dim", "2", "--eps", "1", "--up", "20", "--length", "20", "--height", "8.6",
             "--dx", "0.343", "--t-end", "1.5", "--dt-out", "0.1", "--perturb", "1e-6", "--snapshots", "1.5",
             "--riemann", riemann, "--out", out])
    assert r.returncode == 0, r.stderr
    rho = open_group(out, "snapshots/0")["density"]
    variation = float((rho.std("y") / rho.mean("y")).max())
    assert float(rho.max()) > 2.5  # the shocked gas (compressed about 2.9-fold) is in the domain
    assert (variation < 1e-5) == planar, variation


@pytest.mark.parametrize("args, pattern", [
    (["--eps", "1.5"], "--eps"),
    (["--eta", "0.95"], "--eta"),
    (["--dim", "3"], "--dim"),
    (["--dx", "-1"], "--dx"),
    (["--limiter", "fancy"], "--limiter"),
    (["--dim", "2", "--snapshots", "0.3,1,0.3"], "--snapshots"),  # a repeated time
    (["--left=1,0,"], "--left"),  # an empty item (CLI11 alone drops it)
    (["--bogus", "3"], "unexpected arguments: --bogus 3"),  # in the order given
    (["--t-end", "6", "--dt-out", "1e-9"], "--dt-out"),  # profiles beyond memory
    (["--problem", "riemann", "--left", "1,0"], "--left"),
    (["--problem", "riemann", "--right", "1,0,-1"], "--right"),
    (["--out", "/nonexistent/x.h5"], "--out"),
    (["--dim", "2", "--perturb", "0.4"], "--perturb"),  # 1 - 3σ < 0
    (["--dim", "2", "--perturb-mode", "acoustic"], "--perturb-mode"),
    (["--threads", "-1"], "--threads"),
    (["--cells", "4294967396"], "--cells"),  # beyond 32-bit cell indices
    # (the next ones had hung, failed after the set-up with exit 1, or run doing nothing)
    (["--dim", "2", "--length", "5", "--dx", "0.1", "--height", "1e-9"], "--height"),  # no row of cells
    (["--problem", "riemann", "--eos", "ideal", "--gamma", "1e300"], "--gamma"),
    (["--dim", "2", "--perturb-cell", "1e-300"], "--perturb-cell"),
    (["--up", "1e9"], "--up"),
    (["--problem", "riemann", "--eos", "ideal", "--left", "1,1e200,1"], "--left"),
    (["--dim", "2", "--length", "4", "--cells", "4", "--height", "5e8"], "--cells"),  # ghosts included
    (["--dim", "2", "--dx", "0.002"], "--dx/--height"),  # 39 GiB of fields
    (["--length", "5", "--dx", "0.1", "--t-end", "1e12", "--dt-out", "1e11"], "--t-end"),  # 5e14 steps
    (["--length", "5", "--dx", "0.1", "--t-end", "6", "--dt-out", "1e10"], "--dt-out"),  # no interval
    (["--eta", "1e-310"], "--eta: value 1e-310 is out of range"),  # (a subnormal: was "not a number")
    (["--dim", "2", "--snapshots", "1e400"], "--snapshots: value 1e400 is out of range"),
    (["--model", "stokes"], "--model"),
    (["--problem", "riemann", "--eos", "ideal", "--model", "navier-stokes"], "--model: navier-stokes needs --eos granular"),
])
def test_bad_flags_stop_with_one_line(bin_dir, tmp_path, args, pattern):
    r = run([euler(bin_dir), *args], cwd=tmp_path)
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("granular-continuum: error:") and pattern in lines[0], r.stderr
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize("args, pattern", [
    (["--t-end", "1", "--dt-out", "0.3"], "--dt-out"),  # it would stop at t = 0.9 (it once did, silently)
    (["--dx", "20", "--length", "10"], "--dx"),  # a one-cell grid
])
def test_runs_that_could_not_reach_t_end_are_refused(bin_dir, tmp_path, args, pattern):
    r = run([euler(bin_dir), *args], cwd=tmp_path)
    assert r.returncode == 2 and pattern in r.stderr and len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize("up", ["20", "1"])  # strong, and weak (the shocked gas below 2 T1)
def test_a_shock_reaching_the_inflow_boundary_stops_the_run(bin_dir, tmp_path, up):
    # A 2 λ1 domain: the front gets there by t ≈ 0.2 (u_p = 20) or 1.9 (u_p = 1).
    out = tmp_path / "short.h5"
    r = run([euler(bin_dir), "--length", "2", "--dx", "0.05", "--t-end", "3", "--up", up, "--out", out])
    assert r.returncode == 1 and "inflow boundary" in r.stderr and "--length" in r.stderr, r.stderr
    assert not list(tmp_path.iterdir())
    # the domain of the paper's 1D runs is long enough
    ok = run([euler(bin_dir), "--length", "20", "--dx", "0.1", "--t-end", "1", "--up", "20", "--out", out])
    assert ok.returncode == 0, ok.stderr


def _default_signals():
    # (a test suite started in the background inherits SIGINT ignored, which the engine keeps)
    for sig in (signal.SIGINT, signal.SIGHUP):
        signal.signal(sig, signal.SIG_DFL)


def _long_run(tmp_path, bin_dir, preexec_fn=_default_signals):
    """A long 2D run, returned once its temporary output file exists (not the flag check's probe)."""
    proc = subprocess.Popen([str(euler(bin_dir)), "--dim", "2", "--dx", "0.1", "--out", str(tmp_path / "y.h5")],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, preexec_fn=preexec_fn)
    deadline = time.time() + 20
    while not list(tmp_path.glob("y.h5.tmp-*")) and time.time() < deadline:
        time.sleep(0.05)
    return proc


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_an_interrupted_run_leaves_no_file(bin_dir, tmp_path, sig):
    # granular-continuum writes as it goes: the temporary file must go too when the run is stopped.
    proc = _long_run(tmp_path, bin_dir)
    try:
        assert list(tmp_path.iterdir()), "the run never opened its temporary file"
        proc.send_signal(sig)
        proc.wait(timeout=20)
        assert proc.returncode == -sig
        assert not list(tmp_path.iterdir())
    finally:
        proc.kill()


def test_a_signal_ignored_at_start_stays_ignored(bin_dir, tmp_path):
    # nohup (SIGHUP ignored) and background jobs (SIGINT ignored) must keep protecting the run.
    def ignore():
        signal.signal(signal.SIGHUP, signal.SIG_IGN)
        signal.signal(signal.SIGINT, signal.SIG_IGN)

    proc = _long_run(tmp_path, bin_dir, preexec_fn=ignore)
    try:
        proc.send_signal(signal.SIGHUP)
        proc.send_signal(signal.SIGINT)
        time.sleep(0.5)
        assert proc.poll() is None, "an ignored signal ended the run"
        proc.send_signal(signal.SIGTERM)
        proc.wait(timeout=20)
        assert not list(tmp_path.iterdir())
    finally:
        proc.kill()


def test_a_snapshot_at_t_end_is_written(bin_dir, tmp_path):
    # 0.9 / 0.03 is 30 intervals, but 30 * 0.03 = 0.8999999999999999 < 0.9: the last output time is
    # t_end itself, so the snapshot at t_end (once dropped) is written.
    out = tmp_path / "end.h5"
    run([euler(bin_dir), "--dim", "2", "--length", "12", "--height", "4", "--dx", "0.25", "--t-end", "0.9",
         "--dt-out", "0.03", "--snapshots", "0.3,0.9", "--out", out])
    with h5py.File(out) as f:
        assert sorted(float(f["snapshots"][k].attrs["time"]) for k in f["snapshots"]) == [0.3, 0.9]
        assert f["profiles/time"][-1] == 0.9


def test_the_shock_sensor_never_fires_in_unshocked_gas(bin_dir, tmp_path):
    # Piston at rest, strong perturbations (σ = 0.3: density ratios up to 19 between neighbours): the
    # hybrid must be plain HLLC, bit for bit (the sensor wants a compression faster than sound too).
    outs = []
    for riemann in ("hybrid", "hllc"):
        outs.append(tmp_path / f"{riemann}.h5")
        run([euler(bin_dir), "--dim", "2", "--up", "0", "--length", "10", "--height", "4", "--dx", "0.25",
             "--perturb", "0.3", "--t-end", "1", "--dt-out", "0.5", "--riemann", riemann, "--out", outs[-1]])
    a, b = (open_group(p, "profiles") for p in outs)
    assert float(a["density_rms"].isel(time=-1).mean()) > 0.05  # the gas is perturbed and moving
    for name in ("density", "ux", "T", "density_rms"):
        np.testing.assert_array_equal(a[name], b[name], err_msg=name)


def test_non_physical_state_stops_without_output(bin_dir, tmp_path):
    # Purely inelastic, strongly dissipative: the gas at the piston compacts beyond close packing.
    out = tmp_path / "inelastic.h5"
    r = run([euler(bin_dir), "--ustar", "0", "--eps", "0.5", "--dx", "0.1", "--t-end", "3", "--out", out])
    assert r.returncode == 1
    assert "t = " in r.stderr and "cell i = " in r.stderr and "packing fraction" in r.stderr
    assert not list(tmp_path.iterdir())


def test_homogeneous_cooling_with_threshold_against_solve_ivp(bin_dir, tmp_path):
    # Piston at rest: a uniform gas at rest that cools homogeneously, up to the far end, whose gas
    # has cooled alike (a fixed T1 there had heated the gas from x = 60 on). dT/dt =
    # -(4/(d√π))(1-ε²) η g2 T^{3/2} e^{-s}(1+s), s = u*²/(4T).
    out = tmp_path / "hcs.h5"
    eps, ustar, eta = 0.8, 1.0, 0.012
    r = run([euler(bin_dir), "--up", "0", "--eps", str(eps), "--ustar", str(ustar), "--eta", str(eta),
             "--dx", "0.5", "--t-end", "20", "--dt-out", "1", "--out", out])
    assert r.returncode == 0, r.stderr
    ds = open_group(out, "profiles")
    d = ds.attrs["d"]
    g2 = (1 - 7 * eta / 16) / (1 - eta) ** 2
    k = 4 / (d * math.sqrt(math.pi)) * (1 - eps ** 2) * eta * g2

    def rhs(t, y):
        T = y[0]
        s = ustar ** 2 / (4 * T)
        return [-k * T ** 1.5 * math.exp(-s) * (1 + s)]

    sol = solve_ivp(rhs, (0, 20), [0.5], t_eval=ds["time"].values, rtol=1e-11, atol=1e-14, method="RK45")
    T_engine = ds["T"] * 0.5  # T/T1 -> code units
    for x in (0.0, 30.0, float(ds.x.max())):  # the piston, the middle, the far end
        np.testing.assert_allclose(T_engine.sel(x=x, method="nearest").values, sol.y[0], rtol=1e-5)
    assert float(T_engine.isel(time=-1).max()) < 0.5 * float(T_engine.isel(time=0).max())
    np.testing.assert_allclose(ds["ux"].values, 0.0, atol=1e-6)  # (the far end's RK4 in one go, the interior's by steps)


def test_upstream_gas_cools_by_haffs_law_up_to_the_inflow_end(bin_dir, tmp_path):
    # u* = 0: every collision is inelastic, so the gas ahead of the shock cools homogeneously,
    # T = T1 / (1 + t/t0)² (Haff), the gas entering at x = L as well as the gas already inside.
    out = tmp_path / "haff.h5"
    eps, eta, t_end = 0.95, 0.012, 2.0
    r = run([euler(bin_dir), "--up", "20", "--eps", str(eps), "--ustar", "0", "--eta", str(eta),
             "--eta-elastic", "0.5", "--length", "80", "--dx", "0.1", "--t-end", str(t_end), "--dt-out", "0.5",
             "--out", out])
    assert r.returncode == 0, r.stderr
    ds = open_group(out, "profiles")
    d = ds.attrs["d"]
    g2 = (1 - 7 * eta / 16) / (1 - eta) ** 2
    k = 4 / (d * math.sqrt(math.pi)) * (1 - eps ** 2) * eta * g2
    for t in ds.time.values[1:]:
        haff = 1.0 / (1 + 0.5 * k * math.sqrt(0.5) * t) ** 2  # T/T1
        upstream = ds["T"].sel(time=t).where(ds["ux"].sel(time=t) < -20 * (1 - 1e-9), drop=True)  # (not the cell at the shock)
        assert upstream.sizes["x"] > 100
        np.testing.assert_allclose(upstream.values, haff, rtol=1e-9)
    assert haff < 0.96  # (the cooling is resolved: a fixed T1 at the inflow had been off by 4 %)


@pytest.mark.parametrize("mode", ["entropy", "density"])
def test_inflowing_perturbations_are_those_of_the_gas_advected_at_u_p(bin_dir, tmp_path, mode):
    # SPEC section 4: the perturbation cells are fixed in the gas, which enters at x = L and moves at
    # -u_p (piston frame), so ahead of the shock ρ(x, y, t) = ρ(x + u_p t, y, 0) of an (unbounded)
    # initial field: read off a longer domain at t = 0. Numerical diffusion blurs the advected
    # field, so the test asks for a clear correlation with the right shift and none with the wrong ones.
    args = ["--dim", "2", "--height", "4", "--dx", "0.25", "--perturb", "0.1", "--seed", "7", "--eps", "1",
            "--perturb-mode", mode]
    field0 = tmp_path / "t0.h5"
    run([euler(bin_dir), *args, "--length", "40", "--t-end", "0", "--snapshots", "0", "--out", field0])
    moved = tmp_path / "t05.h5"
    run([euler(bin_dir), *args, "--length", "20", "--up", "20", "--t-end", "0.5", "--dt-out", "0.5",
         "--snapshots", "0.5", "--out", moved])
    rho0 = open_group(field0, "snapshots/0")["density"]
    rho = open_group(moved, "snapshots/0")["density"].sel(x=slice(10, 18))  # ahead of the shock (x_s ≈ 5)
    assert float(rho.std()) > 0.02  # still perturbed

    def correlation(shift):
        expected = rho0.interp(x=rho.x + shift)
        return float(np.corrcoef(rho.values.ravel(), expected.values.ravel())[0, 1])

    assert correlation(20 * 0.5) > 0.5
    for wrong in (0.0, -10.0, 5.0):
        assert abs(correlation(wrong)) < 0.25, wrong


def test_2d_profiles_are_strip_moments_of_the_cells(bin_dir, tmp_path):
    # The y-averaged profiles, rebuilt from a snapshot's cells (taken at an output time) as the MD
    # engine builds its strips from disks: ρ̄ the mean, ū the mass-weighted mean, and T, T_xx, T_yy
    # moments about ū, so that velocity differences across y count as temperature.
    out = tmp_path / "strips.h5"
    run([euler(bin_dir), "--dim", "2", "--length", "12", "--height", "4", "--dx", "0.25", "--t-end", "0.6",
         "--dt-out", "0.1", "--snapshots", "0.6", "--perturb", "0.3", "--seed", "2", "--out", out])
    snap = open_group(out, "snapshots/0")
    prof = open_group(out, "profiles").isel(time=-1)
    rho, T, u, v = snap["density"], snap["T"] * 0.5, snap["ux"], snap["uy"]  # T in code units (T1 = 1/2)
    m = rho.sum("y")
    u_mean, v_mean = (rho * u).sum("y") / m, (rho * v).sum("y") / m
    sxx, syy = (rho * (u - u_mean) ** 2).sum("y"), (rho * (v - v_mean) ** 2).sum("y")
    np.testing.assert_allclose(prof["density"], rho.mean("y"), rtol=1e-12)
    np.testing.assert_allclose(prof["ux"], u_mean, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(prof["Txx"], ((rho * T).sum("y") + sxx) / m / 0.5, rtol=1e-12)
    np.testing.assert_allclose(prof["Tyy"], ((rho * T).sum("y") + syy) / m / 0.5, rtol=1e-12)
    np.testing.assert_allclose(prof["T"], 0.5 * (prof["Txx"] + prof["Tyy"]), rtol=1e-12)
    # behind the shock the perturbed gas moves across y: the variance is there and counts
    assert float((syy / m).isel(x=slice(0, 8)).max()) > 1e-4 * float((T * rho).sum("y").isel(x=0) / m.isel(x=0))


def test_navier_stokes_run_records_its_model_and_widens_the_front(bin_dir, tmp_path):
    # The same elastic piston shock (u_p = 5) by both models: the root says which model and which
    # coefficients; Euler's front is a few cells, Navier-Stokes' tens of cells (its 10-90 % temperature
    # width, about 2.3 lambda1 = 60 cells at dx = d: benchmarks/continuum/SHOCK_WIDTH.md).
    width = {}
    for model in ("euler", "navier-stokes"):
        out = tmp_path / f"{model}.h5"
        r = run([euler(bin_dir), "--eps", "1", "--up", "5", "--length", "20", "--dx", "0.039", "--t-end", "3",
                 "--dt-out", "0.5", "--model", model, "--out", out])
        assert r.returncode == 0, r.stderr
        with h5py.File(out) as h:
            assert provenance_word(h.attrs["model"]) == model
            assert ("Enskog" in provenance_word(h.attrs["transport"])) == (model == "navier-stokes")
            assert (h.attrs["diffusion_stages"] >= 3 * h.attrs["steps"]) == (model == "navier-stokes")
            x, T = h["profiles/x"][:], h["profiles/T"][-1]
        T1 = T[-1]
        T2 = np.median(T[T > 0.5 * (T1 + T.max())])  # the plateau behind the front (not the wall's start-up peak)
        lo, hi = T1 + 0.1 * (T2 - T1), T1 + 0.9 * (T2 - T1)
        width[model] = x[np.where(T >= lo)[0].max()] - x[np.where(T >= hi)[0].max()]
    assert width["euler"] < 5 * 0.039
    assert 1.5 < width["navier-stokes"] < 3.5


def provenance_word(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def _pressure(snap, eta1=0.012, eps=1.0):
    """p/p1 of a piston run's snapshot from its ρ/ρ1 and T/T1 (SPEC section 2: p = ρ T Z(η))."""
    rho, T = snap["density"], snap["T"]
    return rho * T * z_granular(eta1 * rho, eps) / z_granular(eta1, eps)


@pytest.mark.parametrize("mode", ["entropy", "density"])
def test_entropy_perturbations_are_isobaric_and_advected_without_sound(bin_dir, tmp_path, mode):
    # SPEC section 9: the entropy mode sets T = T1 Z(η1)/((1 + δ) Z(η1 (1 + δ))), so p = ρ T Z is
    # p1 in every cell (round-off), and the field is a pure entropy wave: in a uniform Mach-14 stream
    # (ε = 1, no cooling) the pressure ahead of the shock stays uniform to 1e-5 after 0.5 time units
    # (the scheme's mixing of cells of another Z leaves 3.5e-7). The density mode (T = T1) starts
    # with pressure differences of the seed's order (σ = 0.1: 60 % peak to peak) that travel as sound.
    args = ["--dim", "2", "--height", "4", "--dx", "0.25", "--perturb", "0.1", "--seed", "7", "--eps", "1",
            "--perturb-mode", mode, "--length", "20", "--up", "20", "--dt-out", "0.5", "--snapshots", "0,0.5"]
    out = tmp_path / "mode.h5"
    r = run([euler(bin_dir), *args, "--t-end", "0.5", "--out", out])
    assert r.returncode == 0, r.stderr
    assert provenance(out)["perturb_mode"] == mode
    p0 = _pressure(open_group(out, "snapshots/0")).values
    ahead = open_group(out, "snapshots/1").sel(x=slice(10, 18))  # ahead of the shock (x_s ≈ 5)
    p = _pressure(ahead).values
    uy = ahead["uy"].values
    if mode == "entropy":
        assert np.ptp(p0) < 1e-12
        assert p.std() / p.mean() < 1e-5 and np.abs(uy).max() < 1e-4
    else:
        assert np.ptp(p0) > 0.3
        assert p.std() / p.mean() > 1e-2 and np.abs(uy).max() > 0.05


@pytest.mark.parametrize("sigma", [0.05, 0.15])
def test_seeded_rms_is_the_imposed_standard_deviation(bin_dir, tmp_path, sigma):
    # The seeded RMS (root attribute, SPEC section 9): the grid RMS over y of ρ/ρ̄ - 1 of the t = 0
    # field. With 0.5 λ1 cells on a 0.25 λ1 grid each column holds n = 34 independent δ of the clipped
    # Gaussian (standard deviation 0.9866 σ at ±3σ), so its expected RMS is 0.9866 σ √(1 - 1/n) = 0.972 σ;
    # 80 x 34 independent cells: 1.4 % standard error, tolerance 5 %.
    out = tmp_path / "seed.h5"
    r = run([euler(bin_dir), "--dim", "2", "--length", "40", "--height", "17", "--dx", "0.25", "--t-end", "0",
             "--perturb", sigma, "--seed", "5", "--out", out])
    assert r.returncode == 0, r.stderr
    assert provenance(out)["seeded_rms"] == pytest.approx(0.972 * sigma, rel=0.05)


def test_incoming_rms_is_the_seed_reaching_the_front(bin_dir, tmp_path):
    # The incoming-RMS series: the x-mean of density_rms² over 1 <= x - x_s < 3 λ1 ahead of the front
    # x_s, square-rooted (rebuilt here from the run's own profiles, to round-off). Its gas was at
    # x + u_p t at t = 0, so it must recover the RMS the imposed field has there (read off a longer
    # domain at t = 0) as far as the scheme keeps it: perturbation cells of 4 λ1 = 16 grid cells
    # (entropy mode, ε = 1) keep 0.83-1.00 of it over 0.6 time units (tolerance 25 %).
    args = ["--dim", "2", "--height", "64", "--dx", "0.25", "--perturb", "0.1", "--perturb-cell", "4", "--seed", "11",
            "--eps", "1"]
    field0, moved = tmp_path / "t0.h5", tmp_path / "moved.h5"
    run([euler(bin_dir), *args, "--length", "40", "--t-end", "0", "--out", field0])
    r = run([euler(bin_dir), *args, "--length", "20", "--up", "20", "--t-end", "0.6", "--dt-out", "0.1", "--out", moved])
    assert r.returncode == 0, r.stderr
    rms0 = open_group(field0, "profiles")["density_rms"].isel(time=0)
    prof = open_group(moved, "profiles")
    for t in prof.time.values[1:]:
        at = prof.sel(time=t)
        xs = float(at["front"])
        assert 0.5 < xs < 8  # the shock, off the piston
        d = at.x - xs
        rebuilt = float(np.sqrt((at["density_rms"].where((d >= 1) & (d < 3)) ** 2).mean()))
        assert float(at["incoming_rms"]) == pytest.approx(rebuilt, rel=1e-12)
        d0 = rms0.x - 20 * t - xs
        imposed = float(np.sqrt((rms0.where((d0 >= 1) & (d0 < 3)) ** 2).mean()))
        assert float(at["incoming_rms"]) == pytest.approx(imposed, rel=0.25), t


@pytest.mark.parametrize("dim_args", [["--dim", "1", "--length", "800", "--dx", "0.039", "--t-end", "0.3"],
                                      ["--dim", "2", "--length", "25", "--height", "17.2", "--dx", "0.12",
                                       "--perturb", "0.1", "--snapshots", "1", "--t-end", "1.2"]])
def test_results_do_not_depend_on_the_thread_count(bin_dir, tmp_path, dim_args):
    # SPEC section 9: tiles of the grid on the threads, reductions in tile order: every dataset of
    # the file is bit for bit the same with 1 and 2 threads (the attributes differ only in threads).
    # The grids (20,500 and 29,700 cells) are above the size below which a loop stays on one thread.
    outs = []
    for n in (1, 2):
        outs.append(tmp_path / f"threads{n}.h5")
        r = run([euler(bin_dir), *dim_args, "--eps", "0.8", "--dt-out", "0.1", "--threads", n,
                 "--timing", "off", "--out", outs[-1]])
        assert r.returncode == 0, r.stderr
    with h5py.File(outs[0]) as a, h5py.File(outs[1]) as b:
        names = []
        a.visititems(lambda name, obj: names.append(name) if isinstance(obj, h5py.Dataset) else None)
        assert len(names) >= 10
        for name in names:
            np.testing.assert_array_equal(a[name][()], b[name][()], err_msg=name)
        assert a.attrs["threads_used"] == 1 and b.attrs["threads_used"] == 2

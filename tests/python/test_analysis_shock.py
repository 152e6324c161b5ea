"""Shock tracking on an analytic moving front; pullback and stall detection on synthetic trajectories."""
import numpy as np
import pytest
import xarray as xr

from analysis import shock, structure


def _moving_step(speed, x0=2.0, noise=0.5, T_peak=50.0, seed=0, width=0.7):
    rng = np.random.default_rng(seed)
    t = np.arange(0.0, 4.0001, 0.05)
    x = 0.25 + 0.5 * np.arange(200)
    front = x0 + speed * t
    T = 1.0 + (T_peak - 1.0) * 0.5 * (1 - np.tanh((x[None, :] - front[:, None]) / width))
    T = T + rng.normal(0.0, noise, T.shape)
    dens = 1.0 + 2.0 * 0.5 * (1 - np.tanh((x[None, :] - front[:, None]) / width))  # 1 -> 3: a strong shock
    return xr.Dataset({"T": (("time", "x"), T), "density": (("time", "x"), dens)},
                      coords={"time": t, "x": x}), front


@pytest.mark.parametrize("criterion", ["temperature", "density"])
def test_moving_step_speed_recovered_to_one_percent(criterion):
    ds, front = _moving_step(7.3)
    x_s = shock.shock_front(ds, criterion=criterion)
    # The half-way level of a symmetric tanh step is its centre.
    np.testing.assert_allclose(x_s, front, atol=0.25)
    fit = structure.developed_front_speed(x_s, t_from=0.0)
    assert fit["speed"] == pytest.approx(7.3, rel=0.01)
    v = shock.front_velocity(x_s)
    assert float(v.sel(time=slice(0.5, 3.5)).mean()) == pytest.approx(7.3, rel=0.01)


def test_density_front_is_the_jump_not_the_half_level_of_the_cooled_gas():
    # A strong-shock jump 1 -> 3 at x = 9 and cooled gas compressed to 30 at the piston: the density
    # criterion finds the jump (the half level of the peak, 15.5, would put it at the piston).
    x = 0.25 + 0.5 * np.arange(60)
    dens = 1.0 + 2.0 * 0.5 * (1 - np.tanh((x - 9.0) / 0.5)) + 27.0 * np.exp(-x / 0.8)
    ds = xr.Dataset({"density": (("time", "x"), dens[None, :])}, coords={"time": [1.0], "x": x})
    assert float(shock.shock_front(ds, criterion="density")[0]) == pytest.approx(9.0, abs=0.1)


def test_no_shock_gives_nan():
    ds, _ = _moving_step(5.0, T_peak=1.0, noise=0.05)
    assert shock.shock_front(ds).isnull().all()


def _trajectory(kind, seed=0):
    t = np.arange(0.0, 6.0001, 0.05)
    if kind == "pullback":  # out to 6 at t = 1.5, back to 4 at t = 2.5, then constant speed 1.5
        x = np.interp(t, [0, 1.5, 2.5, 6.0], [0, 6.0, 4.0, 4.0 + 1.5 * 3.5])
        x = np.where(t < 1.5, 6.0 * (1 - (1 - t / 1.5) ** 2), x)
    else:  # monotone decay of the front speed
        x = 8.0 * np.sqrt(t)
    rng = np.random.default_rng(seed)
    return xr.DataArray(x + rng.normal(0, 0.05, t.size), coords={"time": t}, dims="time")


def test_pullback_detected_with_its_times_and_depth():
    pb = structure.pullback(_trajectory("pullback"))
    assert pb["occurred"] is True
    assert pb["t_start"] == pytest.approx(1.5, abs=0.15)
    assert pb["t_end"] == pytest.approx(2.5, abs=0.15)
    assert pb["drop"] == pytest.approx(2.0, abs=0.3)  # the 5-sample median rounds the cusp at the peak
    assert structure.stall(_trajectory("pullback"))["stalled"] is True
    late = structure.developed_front_speed(_trajectory("pullback"), t_from=3.0)
    assert late["speed"] == pytest.approx(1.5, abs=3 * late["speed_se"] + 0.02)


def test_monotone_front_has_no_pullback_and_no_stall():
    pb = structure.pullback(_trajectory("decay"))
    assert pb["occurred"] is False and pb["drop"] < 0.2
    assert structure.stall(_trajectory("decay"))["stalled"] is False


def test_repressurisation_after_the_first_decay_even_above_the_first_peak():
    t = np.arange(0.0, 4.0001, 0.05)
    decay = 900.0 * np.exp(-t / 0.5) + 600.0
    rises_above = np.where(t < 1.5, decay, decay + 400.0 * (1 - np.exp(-(t - 1.5) / 0.4)))
    monotone = 600.0 + 300.0 * (1 - np.exp(-t))
    p = xr.DataArray([decay, rises_above, monotone], dims=("xi", "time"), coords={"xi": [1.0, 2.0, 3.0], "time": t})
    r = structure.repressurisation(p)
    assert r.repressurised.values.tolist() == [False, True, False]
    assert float(r.t_trough.sel(xi=2.0)) == pytest.approx(1.5, abs=0.1)
    assert float(r.rebound_fraction.sel(xi=2.0)) == pytest.approx(
        (float(rises_above[t > 1.5].max()) - float(rises_above[t <= 1.5].min())) / 1500.0, rel=0.05)


def test_pullback_threshold_follows_the_front_noise():
    # A shallow (0.3 λ1) pullback of a noiseless front is seen; noise of 0.3 λ1 on a monotone front is not one.
    t = np.arange(0.0, 6.0001, 0.05)
    shallow = xr.DataArray(np.interp(t, [0, 1.5, 2.5, 6.0], [0, 6.0, 5.7, 10.0]), coords={"time": t}, dims="time")
    assert structure.pullback(shallow)["occurred"] is True
    noisy = _trajectory("decay") + xr.DataArray(np.random.default_rng(12).normal(0, 0.3, t.size), coords={"time": t},
                                                dims="time")
    pb = structure.pullback(noisy)
    assert pb["occurred"] is False and pb["min_drop"] > 3 * 0.3 * 0.5


def _members_with_spread_speeds(speeds, width=2.0, T_hot=40.0, per_strip=200):
    """Raw strip moments of members whose smooth hot region ends at x0 + v_k t (no mean flow)."""
    from analysis import closures
    t = np.arange(0.05, 6.0001, 0.05)
    x = 0.25 + 0.5 * np.arange(120)
    members = []
    for v in speeds:
        T = 1.0 + (T_hot - 1.0) * 0.5 * (1 - np.tanh((x[None, :] - (2.0 + v * t)[:, None]) / width))
        c = np.full(T.shape, float(per_strip))
        second = c * T * closures.T1  # Σv_x² = Σv_y² = c T T1 gives T/T1 = T
        members.append(xr.Dataset({"count": (("time", "x"), c), "sum_vx": (("time", "x"), 0 * c),
                                   "sum_vy": (("time", "x"), 0 * c), "sum_vxx": (("time", "x"), second),
                                   "sum_vyy": (("time", "x"), second), "sum_vxy": (("time", "x"), 0 * c)},
                                  coords={"time": t, "x": x},
                                  attrs={"eta": 0.012, "dx": 0.5, "ly": 17.2, "up": 0.0}))
    return members


def test_developed_speed_error_is_the_member_scatter():
    """The jackknife error of the front speed matches sd(v_k)/√M of the members' own speeds, which
    the least-squares error of a fit to the ensemble front (smooth in time) misses by far."""
    from analysis import ensemble
    rng = np.random.default_rng(3)
    speeds = rng.normal(1.0, 0.15, 24)
    red = ensemble.reduce_members(_members_with_spread_speeds(speeds))
    assert red["shock_front_jackknife"].dims == ("member", "time")
    fit = structure.developed_front_speed(shock.shock_front(red), t_from=4.0, replicates=red["shock_front_jackknife"])
    expected = speeds.std(ddof=1) / np.sqrt(speeds.size)
    assert fit["speed_se_kind"] == "jackknife over 24 members"
    assert fit["speed_se"] == pytest.approx(expected, rel=0.3)
    assert fit["speed"] == pytest.approx(speeds.mean(), abs=3 * expected)
    assert fit["speed_se_fit"] < 0.2 * fit["speed_se"]


def test_a_steadily_running_front_is_not_stalled():
    # From 9 u_rms1 down to a developed 0.6, never stopping: a level of 10 % of the early maximum
    # (0.9) sat above the developed speed and called this front stalled.
    t = np.arange(0.05, 6.0001, 0.05)
    x_s = xr.DataArray(0.6 * t + 7.0 * (1 - np.exp(-t / 0.8)), coords={"time": t}, dims="time")
    st = structure.stall(x_s)
    assert st["stalled"] is False and st["v_min"] > 0.5


def test_developed_speed_defaults_to_the_last_third_of_the_times():
    # From t = 1 to 7: 4 λ1 per unit time over the first two thirds, 1.5 over the last third only.
    # The documented default window is the last third of the record, t ≥ 7 - (7 - 1)/3 = 5.
    t = np.arange(1.0, 7.0001, 0.02)
    x = np.where(t <= 5.0, 4.0 * (t - 1.0), 16.0 + 1.5 * (t - 5.0))
    x_s = xr.DataArray(x + np.random.default_rng(21).normal(0, 0.01, t.size), coords={"time": t}, dims="time")
    fit = structure.developed_front_speed(x_s)
    assert fit["t_from"] == pytest.approx(5.0, abs=1e-9) and fit["t_to"] == pytest.approx(7.0, abs=1e-9)
    assert fit["speed"] == pytest.approx(1.5, abs=0.03)


def test_stall_reports_the_longest_slow_run():
    # Front at 2 λ1 per unit time, then two stops (0.1 long at t = 1, 0.5 long at t = 2) with speed 1
    # in between and after. With a 5-sample velocity window (dt = 0.01) each slow run is its stop less
    # 2 samples at either end: 0.06 and 0.46. The reported stall is the longest one, and it is one
    # (≥ 0.2); the 0.1 stop alone would not be.
    t = np.arange(0.0, 4.0001, 0.01)
    x = np.interp(t, [0.0, 1.0, 1.1, 2.0, 2.5, 4.0], [0.0, 2.0, 2.0, 2.9, 2.9, 4.4])
    x_s = xr.DataArray(x, coords={"time": t}, dims="time")
    st = structure.stall(x_s, window=0.05)
    assert st["stalled"] is True
    assert st["t_start"] == pytest.approx(2.0, abs=0.03) and st["t_end"] == pytest.approx(2.5, abs=0.03)
    assert st["v_max"] == pytest.approx(2.0, rel=1e-6)


def test_equilibrium_zone_start_from_the_late_temperature():
    # T = 8 + 42 exp(-t/τ) in the piston band [0, 1) (T1 = 1 beyond it). T_eq is the mean over the last
    # 20 % of the times; the zone starts at the first sample after the peak at or below
    # T_eq + 0.1 (T_peak - T_eq), i.e. within one sample after t* = -τ ln((level - 8)/42).
    tau, dt = 0.85, 0.05
    t = np.arange(0.0, 6.0001, dt)
    x = 0.25 + 0.5 * np.arange(8)
    T_piston = 8.0 + 42.0 * np.exp(-t / tau)
    T = np.where(x[None, :] < 1.0, T_piston[:, None], 1.0) * np.ones((t.size, x.size))
    ds = xr.Dataset({"T": (("time", "x"), T)}, coords={"time": t, "x": x})
    eq = structure.equilibrium_zone_start(ds)
    T_eq = float(np.mean(T_piston[t >= 0.8 * 6.0 - 1e-9]))
    assert eq["T_eq"] == pytest.approx(T_eq, rel=1e-9) and eq["T_peak"] == pytest.approx(50.0, rel=1e-12)
    level = T_eq + 0.1 * (50.0 - T_eq)
    t_star = -tau * np.log((level - 8.0) / 42.0)
    assert t_star - 1e-9 <= eq["t_start"] < t_star + dt


def test_repressurisation_error_is_the_jackknife_of_the_replicates_rebounds():
    # With replicates the rebound fraction's error is the jackknife spread of the rebounds each
    # replicate gives alone (computed here one by one); without them it is NaN.
    t = np.arange(0.0, 4.0001, 0.05)
    rng = np.random.default_rng(4)

    def path(rise):
        return np.where(t < 1.5, 900.0 * np.exp(-t / 0.5) + 600.0,
                        900.0 * np.exp(-t / 0.5) + 600.0 + rise * (1 - np.exp(-(t - 1.5) / 0.4)))

    rises = 150.0 + rng.normal(0.0, 20.0, 6)
    reps = xr.DataArray([[path(r), path(0.0)] for r in rises], dims=("member", "xi", "time"),
                        coords={"xi": [1.0, 2.0], "time": t})
    p = reps.mean("member")
    r = structure.repressurisation(p, replicates=reps)
    alone = xr.DataArray([[float(structure.repressurisation(reps.isel(member=k)).rebound_fraction.sel(xi=xi))
                           for xi in (1.0, 2.0)] for k in range(6)], dims=("member", "xi"))
    from analysis.statistics import jackknife_error
    np.testing.assert_allclose(r.rebound_fraction_se, jackknife_error(alone), rtol=1e-12)
    assert float(r.rebound_fraction_se.sel(xi=1.0)) > 0.005 and float(r.rebound_fraction_se.sel(xi=2.0)) == 0.0
    assert np.isnan(structure.repressurisation(p).rebound_fraction_se).all()
    # a replicate without a rebound (too short a record) leaves the error unknown, not smaller
    short = reps.copy()
    short[0, 0] = np.where(t < t[-1], np.nan, float(short[0, 0, -1]))  # one sample left
    r = structure.repressurisation(p, replicates=short)
    assert np.isnan(float(r.rebound_fraction_se.sel(xi=1.0))) and float(r.rebound_fraction_se.sel(xi=2.0)) == 0.0

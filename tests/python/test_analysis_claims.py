"""Claims evaluator end to end on synthetic reduced cases: verdicts follow the data, None when a case is missing."""
import json

import numpy as np
import pytest
import xarray as xr

from analysis import claims, diagnostics, ensemble, relaxation

T = np.arange(0.0, 6.0001, 0.05)
X = 0.25 + 0.5 * np.arange(120)


def _front(kind):
    if kind == "pullback":  # stops at t = 1.5, back to 4 by 2.3, then 1.5 λ1 per unit time
        return np.where(T < 1.5, 6.0 * (1 - (1 - T / 1.5) ** 2),
                        np.interp(T, [1.5, 2.3, 6.0], [6.0, 4.0, 4.0 + 1.5 * 3.7]))
    return 10.0 * np.sqrt(T + 0.01) - 1.0


def _case(kind, up, repress, tau=0.85, model="md", eps=0.95, unstable_at=None, seed=0):
    rng = np.random.default_rng(seed)
    x_s = _front(kind)
    behind = X[None, :] < x_s[:, None]
    t_arrive = np.array([T[np.argmax(X[i] < x_s)] if (X[i] < x_s).any() else np.inf for i in range(X.size)])
    age = np.clip(T[:, None] - t_arrive[None, :], 0, None)
    temp = np.where(behind, 8.0 + 42.0 * np.exp(-age / tau), 1.0) + rng.normal(0, 0.2, (T.size, X.size))
    dens = np.where(behind, 4.0, 1.0)
    ux = np.where(behind, 0.0, -up)
    p = dens * temp / 2
    if repress:  # pressure rising again near the piston around t = 2
        p = p + np.where(X[None, :] < 8, 60.0 * np.exp(-((T[:, None] - 2.0) / 0.3) ** 2), 0.0)
    ds = xr.Dataset({"T": (("time", "x"), temp), "density": (("time", "x"), dens), "ux": (("time", "x"), ux),
                     "p": (("time", "x"), p)}, coords={"time": T, "x": X},
                    attrs={"model": model, "up": up, "eps": eps, "ustar": 10.0, "eta": 0.012})
    if model == "md":  # leave-one-out pressures and fronts of 5 members, each with its own noise (their errors)
        ds["p_jackknife"] = (("member", "time", "x"), p[None] + rng.normal(0, 1.0, (5, *p.shape)))
        ds["shock_front_jackknife"] = (("member", "time"), x_s[None] + rng.normal(0, 0.02, (5, T.size)))
    if unstable_at is not None:
        ratio = 1.0 + np.where(T[:, None] > unstable_at, 3.0 * (T[:, None] - unstable_at), 0.0) * np.ones(3)
        ds["instability_ratio"] = xr.DataArray(ratio, dims=("time", "band"),
                                               coords={"time": T, "band": [0, 1, 2], "band_lo": ("band", [0, 1.5, 3]),
                                                       "band_hi": ("band", [1.5, 3, 5])})
    return ds


def _by_id(records):
    return {r["id"]: r for r in records}


def test_diagnostics_of_a_synthetic_pullback_case():
    d = diagnostics.case_diagnostics(_case("pullback", 20.0, True))
    assert d["pullback"]["occurred"] and d["pullback"]["t_start"] == pytest.approx(1.5, abs=0.15)
    assert d["equilibrium"]["t_start"] == pytest.approx(0.85 * np.log(10), abs=0.3)
    good = d["relaxation"].where(~d["relaxation"].ill_posed, drop=True)
    assert good.sizes["xi"] >= 5
    np.testing.assert_allclose(good.tau_R.median(), 0.85, rtol=0.15)
    assert bool(d["repressurisation"].repressurised.any())


def test_claims_follow_the_data(tmp_path):
    cases = [_case("pullback", 20.0, True, unstable_at=2.0),
             _case("monotone", 10.0, False, tau=1.5, unstable_at=None),
             _case("pullback", 15.0, True, tau=1.2)]
    cases[1]["instability_ratio"] = xr.ones_like(_case("pullback", 20.0, True, unstable_at=2.0)["instability_ratio"])
    out = _by_id(claims.evaluate_claims(cases))
    assert out["strong_pullback"]["holds"] is True, out["strong_pullback"]["evidence"]
    assert out["weak_no_pullback"]["holds"] is True, out["weak_no_pullback"]["evidence"]
    assert out["intermediate_stall"]["holds"] is True
    assert out["tau_decreases_with_up"]["holds"] is True
    assert out["instability_window"]["holds"] is True and out["weak_stable"]["holds"] is True
    assert out["continuum_front_closer"]["holds"] is None  # no continuum case given
    claims.write_claims(list(out.values()), tmp_path / "claims.json", tmp_path / "claims.md")
    back = claims.read_claims(tmp_path / "claims.json")
    assert {r["id"] for r in back} == set(out) and "strong_pullback" in (tmp_path / "claims.md").read_text()


def test_a_claim_fails_when_the_data_contradict_it():
    # The strong case without pullback and with no re-pressurisation: the claim must not hold.
    out = _by_id(claims.evaluate_claims([_case("monotone", 20.0, False)]))
    assert out["strong_pullback"]["holds"] is False
    assert out["weak_no_pullback"]["holds"] is None


def test_a_comparison_within_its_error_does_not_decide():
    # continuum_tau_lower_early: a clearly lower continuum τ_R holds, a clearly higher one does not,
    # and the same τ_R in both (other noise) leaves the claim undecided instead of a coin flip.
    def verdict(tau_cont, seed):
        out = _by_id(claims.evaluate_claims([_case("pullback", 20.0, True, tau=0.85),
                                             _case("pullback", 20.0, True, tau=tau_cont, model="cont1d", seed=seed)]))
        return out["continuum_tau_lower_early"]
    assert verdict(0.5, 1)["holds"] is True
    assert verdict(1.3, 1)["holds"] is False
    for seed in (1, 2, 3):
        same = verdict(0.85, seed)
        row = same["evidence"]["cases"][0]
        assert abs(row["difference"]) <= claims.RESOLUTION * row["error"], row
        assert same["holds"] is None


def test_reduced_case_file_name():
    assert ensemble.case_name({"model": "cont1d", "up": 20.0, "eps": 0.9}) == "cont1d_up20_eps0.90"


def test_an_undefined_pullback_leaves_the_claim_undecided():
    # A front too short to judge (pullback and stall None, e.g. fewer than 3 valid samples): the
    # claim must say "not decided", not "does not hold" (all() read None as False).
    nan = float("nan")
    diag = dict(pullback=dict(occurred=None, t_start=nan, t_end=nan, drop=nan),
                stall=dict(stalled=None, t_start=nan, t_end=nan),
                developed_speed=dict(speed=0.6, speed_se=0.02, r_squared=0.99),
                equilibrium=dict(t_start=2.0), x_s_max=nan, t_x_s_max=nan)

    class OneCase:
        def ratio(self, model, r, eps):
            return diag
    assert claims.evaluate_one("strong_pullback", OneCase())["holds"] is None


def test_a_case_without_a_front_is_diagnosed_and_decides_nothing():
    # No shock at all (T = 1 everywhere, e.g. a piston at rest): the diagnostics run, the front is
    # NaN, pullback and stall are undefined, and the pullback claim is not decided.
    flat = _case("pullback", 20.0, False)
    flat["T"][:] = 1.0
    d = diagnostics.case_diagnostics(flat)
    assert np.isnan(d["x_s_max"]) and d["pullback"]["occurred"] is None and d["stall"]["stalled"] is None
    assert _by_id(claims.evaluate_claims([flat]))["strong_pullback"]["holds"] is None


# --- Claims decided from diagnostics given directly (the dicts analysis.products.load_diagnostics gives) ---

EPS = (0.95, 0.90, 0.80)
XI = np.arange(1.0, 17.0)


def _diag(model="md", eps=0.95, up=20.0, **parts):
    return dict(model=model, up=up, eps=eps, ustar=10.0, **parts)


def _relax(tau, se=0.02, ill_posed=None, reason=None):
    tau = np.broadcast_to(np.asarray(tau, float), XI.shape)
    ill = np.zeros(XI.size, bool) if ill_posed is None else ill_posed
    return xr.Dataset({"tau_R": ("xi", tau), "tau_R_se": ("xi", np.full(XI.size, se)), "ill_posed": ("xi", ill),
                       "reason": ("xi", np.array(reason if reason is not None else [""] * XI.size))},
                      coords={"xi": XI})


def _verdict(claim_id, diags, **options):
    return claims.evaluate_one(claim_id, claims.Cases(diags), **options)["holds"]


def test_continuum_front_closer_compares_the_maximum_positions():
    # x_s max 6 (MD) vs 4.5 (continuum) holds, the continuum ahead (7.5) does not.
    pair = lambda cont: [_diag("md", x_s_max=6.0), _diag("cont1d", x_s_max=cont)]
    assert _verdict("continuum_front_closer", pair(4.5)) is True
    assert _verdict("continuum_front_closer", pair(7.5)) is False


def test_tau_decreases_with_decreasing_eps():
    # τ_R 0.85 / 0.7 / 0.55 for ε = 0.95 / 0.90 / 0.80 (steps of 7.5 se) holds; the reverse order does not.
    cases = lambda taus: [_diag(eps=e, relaxation=_relax(t)) for e, t in zip(EPS, taus)]
    assert _verdict("tau_decreases_with_lower_eps", cases([0.85, 0.70, 0.55])) is True
    assert _verdict("tau_decreases_with_lower_eps", cases([0.55, 0.70, 0.85])) is False


def test_tau_plateau_earlier_criterion_flat_late_holds_and_a_growing_tau_does_not():
    # The criterion before SPEC section 8 (a robustness entry): τ_R levelling off at 0.85 (late change
    # 0.005) holds; τ_R ∝ ξ (late change 0.56 > 0.25) does not.
    flat = _relax(0.85 * (1 - 0.5 * np.exp(-XI / 2)))
    assert _verdict("tau_plateau", [_diag(relaxation=flat)], earlier=True) is True
    assert _verdict("tau_plateau", [_diag(relaxation=flat), _diag(eps=0.9, relaxation=_relax(0.1 * XI))],
                    earlier=True) is False


def _developed(tau, t_cross, t_dev=3.0, se=0.02):
    r = _relax(tau, se=se).assign(t_cross=("xi", np.asarray(t_cross, float)), B_at_floor=("xi", np.zeros(XI.size, bool)))
    return _diag(relaxation=r, relaxation_floored=r, developed_stage=dict(t_start=t_dev))


def test_tau_plateau_reads_only_the_paths_of_the_developed_stage():
    # Paths crossing the front from t = 0.5 to 5.75; the developed stage from t = 3: τ_R rising early and
    # flat (0.65) for the paths crossing after 3 holds; rising over those paths too (by 0.6 of its
    # mean) does not; only two such paths cannot decide (null), whatever their values.
    t_cross = np.linspace(0.5, 5.75, XI.size)
    late = t_cross >= 3.0
    flat_late = np.where(late, 0.65, 0.3 + 0.05 * XI)
    assert _verdict("tau_plateau", [_developed(flat_late, t_cross)]) is True
    rising = np.where(late, 0.4 + 0.04 * (XI - XI[late][0]), 0.3)
    assert _verdict("tau_plateau", [_developed(rising, t_cross)]) is False
    two = np.where(t_cross >= 5.2, 0.65, 0.3 + 0.05 * XI)
    assert int((t_cross >= 5.2).sum()) == 2
    assert _verdict("tau_plateau", [_developed(two, t_cross, t_dev=5.2)]) is None
    # a flat plateau within errors as large as the tolerance is not "constant": not decided
    assert _verdict("tau_plateau", [_developed(flat_late, t_cross, se=0.5)]) is None


def test_density_front_verdicts_are_a_robustness_entry(monkeypatch):
    # The same claim evaluated on the density front's diagnostics: here a growing τ_R, so that entry
    # differs from the verdict, the claim is not robust, and the markdown says what it hangs on.
    plateau = next(c for c in claims.CLAIMS if c.id == "tau_plateau")
    monkeypatch.setattr(claims, "CLAIMS", (plateau,))
    t_cross = np.linspace(0.5, 5.75, XI.size)
    flat = [_developed(np.where(t_cross >= 3.0, 0.65, 0.3), t_cross)]
    growing = [_developed(0.1 * XI, t_cross)]
    record = claims.evaluate_claims(flat, density_front=growing)[0]
    entry = record["robustness"][-1]
    assert record["holds"] is True and "density front" in entry["criterion"] and entry["holds"] is False
    assert record["robust"] is False and "hangs on" in claims.claims_markdown([record])
    assert all("density front" not in r["criterion"] for r in claims.evaluate_claims(flat)[0]["robustness"])


def test_lower_eps_pulls_back_earlier_and_closer():
    # Pullback at t = 1.5 / 1.3 / 1.1 from x = 6 / 5.5 / 5 for ε = 0.95 / 0.90 / 0.80 holds; a later
    # pullback at lower ε, or one farther from the piston, or a missing one at some ε does not.
    def cases(t, x, occurred=(True, True, True)):
        return [_diag(eps=e, pullback=dict(occurred=o, t_start=ti, x_peak=xi))
                for e, ti, xi, o in zip(EPS, t, x, occurred)]
    assert _verdict("lower_eps_earlier_pullback", cases([1.5, 1.3, 1.1], [6.0, 5.5, 5.0])) is True
    assert _verdict("lower_eps_earlier_pullback", cases([1.1, 1.3, 1.5], [6.0, 5.5, 5.0])) is False
    assert _verdict("lower_eps_earlier_pullback", cases([1.5, 1.3, 1.1], [5.0, 5.5, 6.0])) is False
    assert _verdict("lower_eps_earlier_pullback", cases([1.5, 1.3, 1.1], [6.0, 5.5, 5.0], (True, True, False))) is False
    # a front too short to tell at one ε (occurred None) leaves the claim undecided, not failed
    assert _verdict("lower_eps_earlier_pullback", cases([1.5, 1.3, 1.1], [6.0, 5.5, 5.0], (True, None, True))) is None


def test_same_developed_speed_is_an_equivalence_test():
    # Speeds 0.70 / 0.71 / 0.69 (se 0.01: spread 0.02 + 2 × 0.014 ≤ 10 % of 0.70) hold; 0.70 / 0.70 / 0.50
    # (spread 0.2 - 0.028 > 0.07) do not; a noisier copy of the agreeing set (se 0.05) is not decided,
    # never "holds"; under the earlier criterion (max(10 %, 3√2 max se)) the noise made it hold.
    def cases(speeds, se=0.01):
        return [_diag(eps=e, developed_speed=dict(speed=s, speed_se=se)) for e, s in zip(EPS, speeds)]
    assert _verdict("same_developed_speed", cases([0.70, 0.71, 0.69])) is True
    assert _verdict("same_developed_speed", cases([0.70, 0.70, 0.50])) is False
    assert _verdict("same_developed_speed", cases([0.70, 0.71, 0.69], se=0.05)) is None
    assert _verdict("same_developed_speed", cases([0.70, 0.70, 0.50], se=0.15)) is None
    assert _verdict("same_developed_speed", cases([0.70, 0.70, 0.50], se=0.15), earlier=True) is True
    # an undefined speed or error (a front too short to fit: NaN) leaves it undecided, not failed
    assert _verdict("same_developed_speed", cases([0.70, np.nan, 0.69])) is None
    assert _verdict("same_developed_speed", cases([0.70, 0.71, 0.69], se=np.nan)) is None


def test_instability_that_decays_after_its_onset_does_not_hold():
    # A measure that crosses the threshold at t ≈ 2 and then decays back to 1 is no growth: the window
    # claim fails; the same onset with a measure still rising at the end holds.
    from analysis import instability

    def case(ratio):  # the bands near the piston and [0, 5) carry the measure; [3, 5) stays planar
        series = xr.DataArray(np.stack([ratio, ratio, np.ones_like(ratio), ratio], axis=1), dims=("time", "band"),
                              coords={"time": T, "band": [0, 1, 2, 3]})
        ins = dict(measure="instability_ratio", threshold=instability.THRESHOLD, persist=instability.PERSIST,
                   onset={b: instability.onset_time(series.sel(band=b)) for b in range(4)}, series=series,
                   bands=[(0.0, 1.5), (1.5, 3.0), (3.0, 5.0), (0.0, 5.0)], onset_se={b: 0.05 for b in range(4)})
        return [_diag(instability=ins)]
    bump = 1.0 + 4.0 * np.exp(-((T - 2.5) / 0.4) ** 2)  # ≥ 2 from t ≈ 2.05 to 2.95, 1.0 at t = 6
    rising = 1.0 + np.clip(3.0 * (T - 1.7), 0, None)  # ≥ 2 from t ≈ 2.05, 13.9 at t = 6
    assert _verdict("instability_window", case(rising)) is True
    out = claims.evaluate_one("instability_window", claims.Cases(case(bump)))
    assert out["evidence"]["cases"]["md"]["onset"] == pytest.approx(2.05, abs=0.06)
    assert out["holds"] is False


def test_strong_pullback_needs_a_constant_late_speed():
    # The pullback front of _front, then over the last third (t ≥ 4) a deceleration from 1.5 to ~0
    # (time scale 0.3; late linear fit r² ≈ 0.6, far below 0.95): the late speed is not constant and the
    # claim fails; the same front running on at 1.5 holds. (diagnostics from analysis.structure)
    from analysis import structure
    base = _front("pullback")
    slowing = np.where(T < 4, base, np.interp(4.0, T, base) + 1.5 * 0.3 * (1 - np.exp(-(T - 4) / 0.3)))

    def case(x):
        x_s = xr.DataArray(x, dims="time", coords={"time": T})
        dev = structure.developed_front_speed(x_s)
        return [_diag(up=20.0, pullback=structure.pullback(x_s), stall=structure.stall(x_s), developed_speed=dev,
                      late_speed=structure.late_speed_halves(x_s, dev["t_from"], dev["t_to"]),
                      equilibrium=dict(t_start=2.0), x_s_max=float(x.max()), t_x_s_max=float(T[np.argmax(x)]))]
    assert _verdict("strong_pullback", case(base)) is True
    out = claims.evaluate_one("strong_pullback", claims.Cases(case(slowing)))
    checks = out["evidence"]["checks"]
    assert checks["constant_late_speed"] is False and checks["reaccelerates"] is True
    assert all(v for k, v in checks.items() if k != "constant_late_speed") and out["holds"] is False


def test_the_late_speed_is_constant_within_ten_per_cent_of_the_developed_speed():
    # Developed speed 0.6: halves 0.03 apart (5 %, error 0.005) are constant; 0.09 apart (15 %) are not.
    def strong(difference):
        return [_diag(up=20.0, pullback=dict(occurred=True, t_start=1.5, t_end=2.5, drop=1.0),
                      developed_speed=dict(speed=0.6, speed_se=0.02, r_squared=0.99), equilibrium=dict(t_start=2.0),
                      stall=dict(stalled=True), x_s_max=6.0, t_x_s_max=1.5,
                      late_speed=dict(difference=difference, difference_se=0.005))]
    assert _verdict("strong_pullback", strong(0.03)) is True
    assert _verdict("strong_pullback", strong(0.09)) is False


def test_undefined_diagnostics_leave_claims_undecided_unless_another_check_fails():
    # A three-valued "and": an undefined diagnostic (None, NaN) leaves a claim undecided, but a check
    # that fails refutes it whatever the others are.
    nan = float("nan")
    pullback = dict(occurred=True, t_start=1.5, t_end=2.5, drop=1.0)
    halves = dict(difference=0.01, difference_se=0.005)
    strong = lambda dev: [_diag(up=20.0, pullback=pullback, developed_speed=dev, equilibrium=dict(t_start=2.0),
                                stall=dict(stalled=True), x_s_max=6.0, t_x_s_max=1.5, late_speed=halves)]
    assert _verdict("strong_pullback", strong(dict(speed=0.6, speed_se=0.02, r_squared=0.99))) is True
    assert _verdict("strong_pullback", strong(dict(speed=nan, speed_se=nan))) is None
    pair = lambda md, cont: [_diag("md", x_s_max=md), _diag("cont1d", x_s_max=cont)]
    assert _verdict("continuum_front_closer", pair(6.0, nan)) is None
    cases = lambda occurred: [_diag(eps=e, pullback=dict(occurred=o, t_start=t, x_peak=x))
                              for e, o, t, x in zip(EPS, occurred, (1.5, 1.3, 1.1), (6.0, 5.5, 5.0))]
    assert _verdict("lower_eps_earlier_pullback", cases((True, None, False))) is False
    taus = lambda md: ([_diag(eps=e, relaxation=_relax(t)) for e, t in zip(EPS, md)] +
                       [_diag("cont1d", eps=e, relaxation=_relax(t)) for e, t in zip(EPS, (0.8, 0.6, 0.4))])
    assert _verdict("tau_decreases_with_lower_eps", taus((0.85, 0.7, 0.55))) is True
    assert _verdict("tau_decreases_with_lower_eps", taus((nan, nan, nan))) is None
    assert _verdict("tau_decreases_with_lower_eps", taus((0.55, 0.7, 0.85))) is False


def _repress(rebounds, se=None, rise=0.1):
    r = xr.Dataset({"rebound_fraction": ("xi", np.asarray(rebounds, float)),
                    "repressurised": ("xi", np.asarray(rebounds, float) >= rise)},
                   coords={"xi": np.arange(1.0, len(rebounds) + 1)}, attrs={"rise_fraction": rise})
    if se is not None:
        r["rebound_fraction_se"] = ("xi", np.broadcast_to(np.asarray(se, float), r.xi.shape))
    return r


def test_earlier_rebound_criterion_within_its_error_of_the_threshold_does_not_decide():
    # (The criterion before SPEC section 8, a robustness entry.) The weak case: no pullback, no stall, a decaying front. Its re-pressurisation check decides only
    # when every rebound is below the 0.1 threshold by 2 jackknife errors (holds), or one above by as
    # much (fails); a rebound of 0.092 ± 0.01 (the paper ensemble at u_p/u* = 1) leaves the claim undecided,
    # and without an error (the deterministic continuum) the threshold alone decides.
    v = xr.DataArray(np.linspace(4.0, 0.7, 100), dims="time", coords={"time": np.linspace(0.05, 6.0, 100)})
    weak = lambda r: [_diag(up=10.0, front_velocity=v, pullback=dict(occurred=False), stall=dict(stalled=False),
                            x_s_max=11.5, t_x_s_max=6.0, developed_speed=dict(speed=0.7, speed_se=0.02),
                            repressurisation=r)]
    assert _verdict("weak_no_pullback", weak(_repress([0.06, 0.06, 0.07], se=0.01)), earlier=True) is True
    assert _verdict("weak_no_pullback", weak(_repress([0.06, 0.06, 0.092], se=0.01)), earlier=True) is None
    assert _verdict("weak_no_pullback", weak(_repress([0.06, 0.06, 0.101], se=0.01)), earlier=True) is None
    assert _verdict("weak_no_pullback", weak(_repress([0.06, 0.06, 0.13], se=0.01)), earlier=True) is False
    # a deterministic case (error 0) is decided by the threshold; an unknown error or rebound decides nothing
    assert _verdict("weak_no_pullback", weak(_repress([0.06, 0.06, 0.092], se=0.0)), earlier=True) is True
    assert _verdict("weak_no_pullback", weak(_repress([0.06, 0.06, 0.092], se=np.nan)), earlier=True) is None
    assert _verdict("weak_no_pullback", weak(_repress([0.06, 0.06, 0.092])), earlier=True) is None
    assert _verdict("weak_no_pullback", weak(_repress([0.06, 0.06, np.nan], se=0.01)), earlier=True) is None
    assert _verdict("weak_no_pullback", weak(_repress([], se=0.01)), earlier=True) is None
    # the intermediate case: one clear rebound decides "re-pressurised" whatever the others are
    stall = lambda r: [_diag(up=15.0, stall=dict(stalled=True), pullback=dict(occurred=False), x_s_max=8.0,
                             t_x_s_max=6.0, developed_speed=dict(speed=0.8, speed_se=0.02), repressurisation=r)]
    assert _verdict("intermediate_stall", stall(_repress([0.3, 0.095, 0.0], se=0.01)), earlier=True) is True
    assert _verdict("intermediate_stall", stall(_repress([0.11, 0.095, 0.0], se=0.01)), earlier=True) is None
    assert _verdict("intermediate_stall", stall(_repress([0.05, 0.02, 0.0], se=0.01)), earlier=True) is False
    assert claims._event(weak(_repress([0.06, 0.06, 0.092], se=0.01))[0], earlier=True) == [False, False, None]


def test_undefined_flags_read_back_as_nan_stay_undecided():
    # Product files store an undefined flag (None) as JSON null, read back as NaN: it must count as
    # undefined, neither as a pass (NaN is truthy) nor as a failure of its negation.
    nan = float("nan")
    assert claims.all_of([True, nan]) is None and claims.all_of([False, nan]) is False
    assert claims._not(nan) is None and claims._not(np.float64(nan)) is None
    assert claims._not(True) is False and claims._not(np.bool_(False)) is True
    weak = dict(model="md", up=10.0, eps=0.95, ustar=10.0, pullback=dict(occurred=nan), stall=dict(stalled=nan),
                front_velocity=xr.DataArray([4.0, 0.7], dims="time", coords={"time": [0.5, 5.0]}),
                x_s_max=11.0, t_x_s_max=6.0, developed_speed=dict(speed=0.7, speed_se=0.02),
                repressurisation=_repress([0.05], se=0.01))
    assert _verdict("weak_no_pullback", [weak], earlier=True) is None
    assert _verdict("intermediate_stall", [{**weak, "up": 15.0, "repressurisation": _repress([0.3], se=0.01)}],
                    earlier=True) is None


def test_summary_keeps_an_undefined_flag_undefined():
    # The summary reads the diagnostics back from their product files too: NaN there is "undefined".
    from analysis import products, summary
    assert products.flag(float("nan")) is None and products.flag(np.float64("nan")) is None
    assert products.flag(np.bool_(True)) is True and products.flag(0.0) is False and products.flag(None) is None
    assert summary._flag is products.flag


def test_claims_markdown_says_which_claims_another_profile_decides(tmp_path):
    records = claims.evaluate_claims([_case("pullback", 20.0, True)])
    note = dict(profile="extended", claims=["tau_plateau"], reason="the developed stage needs longer runs")
    claims.write_claims(records, tmp_path / "c.json", tmp_path / "c.md", superseded=note)
    text = (tmp_path / "c.md").read_text()
    assert "The `extended` profile decides tau_plateau: the developed stage needs longer runs" in text
    read = claims.read_claims(tmp_path / "c.json")
    assert "post hoc" in text and all(r["post_hoc"] for r in read if r["id"] != "navier_stokes_closer")
    # (the Navier-Stokes claim's criterion was written before its first run: pre-registered)
    assert not next(r for r in read if r["id"] == "navier_stokes_closer")["post_hoc"]
    assert "## navier_stokes_closer: not decided (pre-registered criterion)" in text
    assert "decides" not in claims.claims_markdown(records)


def _front_of(x_of_t):
    t = np.round(np.arange(0.0, 6.0001, 0.05), 10)
    return xr.DataArray(np.where(t > 0, x_of_t(t), np.nan), coords={"time": t}, dims="time")


def _three_models(gap_euler, gap_ns, eps=0.95, up=20.0):
    """MD front x = 2 t^0.5 + 3 and its two 1D twins off by the given gaps (constants or functions of t)."""
    md = lambda t: 2 * np.sqrt(t) + 3  # noqa: E731
    as_f = lambda g: g if callable(g) else (lambda t: g + 0 * t)  # noqa: E731
    out = []
    for model, gap in (("md", None), ("cont1d", gap_euler), ("cont1d_ns", gap_ns)):
        front = _front_of(md if gap is None else (lambda t, g=as_f(gap): md(t) + g(t)))
        out.append(_diag(model, eps=eps, up=up, shock_front=front, x_s_max=float(front.max()),
                         pullback=dict(occurred=False)))
    return out


def test_navier_stokes_closer_compares_the_rms_front_gaps_in_every_case():
    # Euler 1.3 λ1 behind MD, NS 0.4 behind: holds, with the RMS values in the evidence; NS further off
    # in one of two cases: does not hold; no NS twin: not decided.
    holds = claims.evaluate_one("navier_stokes_closer", claims.Cases(_three_models(-1.3, -0.4)))
    assert holds["holds"] is True
    row = holds["evidence"]["cases"][0]
    assert row["euler"] == pytest.approx(1.3, abs=1e-4) and row["navier_stokes"] == pytest.approx(0.4, abs=1e-4)
    two = _three_models(-1.3, -0.4) + _three_models(-0.5, 0.9, eps=0.8)
    assert _verdict("navier_stokes_closer", two) is False
    assert _verdict("navier_stokes_closer", _three_models(-1.3, -0.4)[:2]) is None


def test_navier_stokes_closer_robustness_reads_other_windows_and_statistics():
    # NS far off only during the first time unit (a gap of 3 before t = 1, 0.1 after), Euler 0.5 off
    # throughout: the RMS over [0, 6] favours Euler, the window [1, 6] NS.
    ns_gap = lambda t: np.where(t < 1.0, 3.0, 0.1)  # noqa: E731
    cases = _three_models(0.5, ns_gap)
    assert _verdict("navier_stokes_closer", cases) is False
    assert _verdict("navier_stokes_closer", cases, t_from=1.0) is True
    assert _verdict("navier_stokes_closer", cases, stat="max") is False


@pytest.fixture(scope="module")
def md_unstable_cont2d_stable():
    """Diagnostics of an MD case whose onset lies in the window and a 2D continuum one whose never comes."""
    md = _case("pullback", 20.0, True, unstable_at=2.0)
    cont = _case("pullback", 20.0, True, model="cont2d")
    cont["instability_growth"] = xr.ones_like(md["instability_ratio"])
    return [diagnostics.case_diagnostics(md), diagnostics.case_diagnostics(cont)]


@pytest.mark.parametrize("gate, cont2d_enters", [(None, False), ({"converged": False, "reason": "moves"}, False),
                                                 ({"converged": None, "reason": "no seeds"}, False),
                                                 ({"converged": True, "reason": "within"}, True)])
def test_the_2d_continuum_enters_the_instability_claims_only_if_its_onset_converges(md_unstable_cont2d_stable, gate,
                                                                                    cont2d_enters):
    # SPEC section 9: without the resolution study's convergence the continuum's verdict is null with
    # the reason and the claim is MD's; with it, the continuum's failure decides the claim.
    out = claims.evaluate_one("instability_window", claims.Cases(md_unstable_cont2d_stable, gate))
    row = out["evidence"]["cases"]["cont2d"]
    assert out["evidence"]["verdicts"]["md"] is True and row["ungated_verdict"] is False
    assert row["gate"]["enters"] is cont2d_enters and row["gate"]["reason"]
    assert out["evidence"]["verdicts"]["cont2d"] is (False if cont2d_enters else None)
    assert out["holds"] is (False if cont2d_enters else True)
    if gate is None:
        assert "resolution study" in row["gate"]["reason"]
    md_text = claims.claims_markdown([out | dict(statement="", paper_text="", criterion="", robustness=[])])
    assert "The 2D continuum in the instability claims: " + ("enters" if cont2d_enters else "no verdict") in md_text


def test_map_claims_read_each_grid_case_once_beside_a_wide_strip_of_the_same_up_and_eps():
    # The map's wide strip shares model, u_p and ε with its grid case: the map's claims must read the grid
    # case once and the strip not at all (a lookup by (model, u_p, ε) would give the grid case twice).
    md = diagnostics.case_diagnostics(_case("pullback", 20.0, True, unstable_at=2.0))
    narrow = {**md, "map_set": "md_map", "up_over_ustar": 2.0, "instability_map": md["instability"]}
    late = {**md["instability"], "onset": {band: 5.0 for band in md["instability"]["onset"]}}
    wide = {**md, "map_set": "md_wide", "up_over_ustar": 2.0, "instability_map": late}
    cases = claims.Cases([narrow, wide])
    assert [d["map_set"] for d in cases.of_model("md")] == ["md_map", "md_wide"]
    for order in ([narrow, wide], [wide, narrow]):
        _, evidence = claims.eval_map_onset_follows_c_minus(claims.Cases(order))
        assert len(evidence["cases"]) == 1 and evidence["cases"][0]["onset"] < 5.0

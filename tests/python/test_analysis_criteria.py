"""SPEC section 8's stated tests on synthetic data with known answers: re-pressurisation events,
deterministic pullback, the constant late speed and the onset against t_C-."""
import numpy as np
import pytest
import xarray as xr

from analysis import claims, structure

T = np.round(np.arange(0.0, 6.0001, 0.05), 10)


def _paths(*series, members=0, noise=0.0, seed=0):
    """p along paths (xi, time); with ``members``, leave-one-out replicates carrying ``noise``."""
    p = xr.DataArray(np.array(series), dims=("xi", "time"), coords={"xi": np.arange(1.0, len(series) + 1), "time": T})
    if not members:
        return p, None
    rng = np.random.default_rng(seed)
    reps = p.expand_dims(member=members).copy(data=p.values[None] + rng.normal(0, noise, (members, *p.shape)))
    return p, reps


SHOCK = 100.0 * np.exp(-T / 0.3)  # the shock's own peak at t = 0, decaying


def test_a_re_pressurisation_above_the_late_pressure_is_an_event():
    # decay to 10, a rise to 40 at t = 2.5, then back to 20: an overshoot of 20 over the late pressure
    bump = 10 + SHOCK + 30 * np.exp(-((T - 2.5) / 0.4) ** 2) + 10 * (T > 3.0) * (1 - np.exp(-(T - 3.0) / 0.2))
    p, reps = _paths(bump, members=10, noise=0.5)
    ev = structure.repressurisation_event(p, replicates=reps)
    assert structure.event_verdicts(ev) == [True]
    assert float(ev.t_max) == pytest.approx(2.5, abs=0.1) and float(ev.overshoot) == pytest.approx(20.0, abs=1.5)


def test_a_creep_to_the_late_value_and_the_shocks_own_peak_are_no_event():
    creep = 10 + SHOCK + 8 * (1 - np.exp(-np.clip(T - 1.0, 0, None) / 1.0))  # rises to its late value, no overshoot
    decay = 10 + SHOCK  # the shock's peak alone
    p, reps = _paths(creep, decay, members=10, noise=0.5)
    ev = structure.repressurisation_event(p, replicates=reps)
    assert structure.event_verdicts(ev) == [False, False], ev
    # noise alone on a decay still under way is no event either, even where the late mean is lower
    slow = 10 + 60 * np.exp(-T / 3.0) + np.random.default_rng(3).normal(0, 0.5, T.size)
    p, reps = _paths(slow, members=10, noise=0.5, seed=4)
    assert structure.event_verdicts(structure.repressurisation_event(p, replicates=reps)) == [False]


def test_an_event_within_its_errors_is_not_an_event_at_more_errors():
    small = 10 + SHOCK + 3 * np.exp(-((T - 2.5) / 0.4) ** 2)  # an overshoot of 3 over the late 10
    p, reps = _paths(small, members=10, noise=2.0, seed=1)
    ev = structure.repressurisation_event(p, replicates=reps)
    se = float(ev.excess_se)
    assert 0 < float(ev.excess) and structure.event_verdicts(ev, errors=float(ev.excess) / se + 1) == [False]
    assert structure.event_verdicts(ev, errors=float(ev.excess) / se - 0.5) == [True]


def test_a_retreat_of_one_cell_is_no_deterministic_pullback():
    cell = 0.1
    def front(depth):
        x = np.where(T < 1.5, 4 * T, 6 - depth * np.clip((T - 1.5) / 0.3, 0, 1) + 0.6 * np.clip(T - 2.5, 0, None))
        return xr.DataArray(x, dims="time", coords={"time": T})
    assert structure.pullback_deterministic(front(1.0 * cell), cell)["occurred"] is False
    assert structure.pullback_deterministic(front(1.5 * cell), cell)["occurred"] is False  # (two cells count)
    pb = structure.pullback_deterministic(front(3.0 * cell), cell)
    assert pb["occurred"] is True and pb["t_start"] == pytest.approx(1.5) and pb["drop"] == pytest.approx(0.3, abs=1e-9)
    # two cells for only two samples is no sustained retreat
    x = np.where(T < 1.5, 4 * T, 6 + 0.6 * (T - 1.5))
    x[(T > 1.7) & (T < 1.8)] -= 2.5 * cell
    assert structure.pullback_deterministic(xr.DataArray(x, dims="time", coords={"time": T}), cell)["occurred"] is False


def test_constant_late_speed_needs_both_halves_within_ten_per_cent():
    def halves(second_speed):
        x = np.where(T < 4, 0.6 * T, 2.4 + np.where(T < 5, 0.6 * (T - 4), 0.6 + second_speed * (T - 5)))
        s = xr.DataArray(x, dims="time", coords={"time": T})
        return structure.late_speed_halves(s, 4.0, 6.0)
    steady, slowing = halves(0.6), halves(0.3)
    assert claims.equivalent(steady["difference"], steady["difference_se"] + 1e-3, 0.06) is True
    assert claims.equivalent(slowing["difference"], slowing["difference_se"] + 1e-3, 0.06) is False


def _stopping_case(name_eps, t_stop, t_c, onset, onset_se=0.05, t_eq=None):
    return dict(model="md", up=20.0, eps=name_eps, ustar=10.0, equilibrium=dict(t_start=t_eq if t_eq else t_stop + 0.1),
                c_minus_from_stop=dict(t_stop=t_stop, stopped_by="pullback", t_c_minus_eos=t_c, t_c_minus_paper=t_c),
                instability=dict(onset={0: onset}, onset_se={0: onset_se}, bands=[(0.0, 1.5)]))


def test_onset_follows_c_minus_is_an_equivalence_over_every_stopping_case():
    near = [_stopping_case(0.95, 1.5, 2.0, 2.1), _stopping_case(0.9, 0.75, 1.05, 1.0)]
    out = claims.evaluate_one("onset_follows_c_minus", near)
    assert out["holds"] is True and out["evidence"]["c_minus_best"] is True
    far = [_stopping_case(0.95, 1.5, 2.0, 2.1), _stopping_case(0.9, 0.75, 1.05, 1.8)]
    assert claims.evaluate_one("onset_follows_c_minus", far)["holds"] is False
    # an onset as near as that but with an error as large as the tolerance: not decided
    noisy = [_stopping_case(0.95, 1.5, 2.0, 2.1, onset_se=0.3), _stopping_case(0.9, 0.75, 1.05, 1.0)]
    assert claims.evaluate_one("onset_follows_c_minus", noisy)["holds"] is None
    # t_stop predicting the onsets better than t_C- refutes the mechanism even if each is within 0.3
    rival = [_stopping_case(0.95, 1.9, 2.1, 1.9, onset_se=0.01, t_eq=2.5),
             _stopping_case(0.9, 1.0, 1.2, 1.0, onset_se=0.01, t_eq=1.6)]
    out = claims.evaluate_one("onset_follows_c_minus", rival)
    assert out["evidence"]["c_minus_best"] is False and out["holds"] is False

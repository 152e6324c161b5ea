"""Case diagnostics: default particle paths, the τ_R summaries and the instability onset window."""
import numpy as np
import pytest
import xarray as xr

from analysis import diagnostics, instability


def test_default_xi_reaches_the_last_path_crossing_the_front_in_time():
    # In the piston frame the upstream gas moves at -u_p: the path from ξ meets the front x_s = 2 + t
    # when ξ = x_s(t) + u_p t. Paths must cross at least fit_time = 1 before the end (t = 6), so
    # ξ_max = max_{t ≤ 5} (2 + t + 20 t) = 107, and the n = 16 paths are ξ_max k/16.
    t = np.arange(0.0, 6.0001, 0.05)
    x_s = xr.DataArray(2.0 + t, coords={"time": t}, dims="time")
    xi = diagnostics.default_xi(x_s, up=20.0)
    np.testing.assert_allclose(xi, 107.0 * np.arange(1, 17) / 16, rtol=1e-9)


def _relaxation(tau, ill=()):
    n = len(tau)
    bad = np.isin(np.arange(n), ill)
    return xr.Dataset({"tau_R": ("xi", np.asarray(tau, float)), "tau_R_se": ("xi", 0.1 * np.asarray(tau, float)),
                       "ill_posed": ("xi", bad)}, coords={"xi": 1.0 + np.arange(n)})


def test_tau_summary_early_is_the_earliest_third_of_the_well_posed_paths():
    # τ_R rising with ξ; path 1 is ill posed (and would be the largest τ). Well posed: 9 paths, the
    # earliest third is the first ⌊9/3⌋ = 3 of them: ξ = 1, 3, 4 with τ = 0.5, 0.7, 0.8 (median 0.7).
    tau = [0.5, 50.0, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4]
    relax = _relaxation(tau, ill=[1])
    early = diagnostics.tau_summary(relax, "early")
    assert early["n"] == 3 and early["xi"] == [1.0, 4.0]
    assert early["tau_R"] == pytest.approx(0.7, rel=1e-12) and early["tau_R_se"] == pytest.approx(0.07, rel=1e-12)
    every = diagnostics.tau_summary(relax)
    assert every["n"] == 9 and every["tau_R"] == pytest.approx(1.0, rel=1e-12)


def test_continuum_onset_is_searched_after_the_planar_window_start():
    # A continuum 2D case whose growth is ≥ 2 during the first compression (t < 0.25), 1 on the planar
    # window and 3 from t = 2: the instability onset is 2 in every band, not the first compression.
    t = np.arange(0.0, 4.0001, 0.05)
    x = 0.25 + 0.5 * np.arange(40)
    front = 1.0 + 2.0 * t
    step = 0.5 * (1 - np.tanh((x[None, :] - front[:, None]) / 0.7))
    ds = xr.Dataset({"T": (("time", "x"), 1.0 + 40.0 * step), "density": (("time", "x"), 1.0 + 3.0 * step),
                     "ux": (("time", "x"), -10.0 * (1 - step))}, coords={"time": t, "x": x},
                    attrs={"model": "cont2d", "up": 10.0, "eps": 0.95, "ustar": 10.0, "eta": 0.012})
    level = np.where(t < 0.25, 0.2, np.where(t >= 2.0 - 1e-9, 0.06, 0.02))
    rms = xr.DataArray(level[:, None] * np.ones(x.size), dims=("time", "x"), coords={"time": t, "x": x})
    ds["instability_growth"] = instability.rms_growth(rms)
    assert float(ds["instability_growth"].isel(time=1, band=0)) >= 2.0  # the first compression
    d = diagnostics.case_diagnostics(ds, xi=[])
    assert d["instability"]["measure"] == "instability_growth"
    assert set(d["instability"]["onset"]) == {0, 1, 2}
    for onset in d["instability"]["onset"].values():
        assert onset == pytest.approx(2.0, abs=1e-9)


def test_rebound_error_is_zero_for_the_continuum_and_unknown_for_md_without_replicates():
    # The continuum is deterministic: its rebounds are decided by the threshold alone (error 0). An
    # MD case without leave-one-out pressures has no error to weigh (NaN), and one with them a jackknife.
    from test_analysis_claims import _case
    cont = diagnostics.case_diagnostics(_case("pullback", 20.0, True, model="cont1d"))["repressurisation"]
    assert (cont.rebound_fraction_se == 0).all()
    md_case = _case("pullback", 20.0, True)
    md = diagnostics.case_diagnostics(md_case)["repressurisation"]
    assert (md.rebound_fraction_se > 1e-3).all() and md.attrs["rebound_fraction_se_kind"] == "jackknife over 5 members"
    bare = diagnostics.case_diagnostics(md_case.drop_vars("p_jackknife"))["repressurisation"]
    assert bare.rebound_fraction_se.isnull().all()

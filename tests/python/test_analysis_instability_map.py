"""The instability map's per-case quantities (analysis.instability_map) on synthetic data with known answers:
the growth rate of a known exponential, the dominant wavelength of an imposed transverse mode (in a narrow
and a wide strip), t_C- of a uniform state, and the no-structure level against a Monte-Carlo of
structureless disks put through the same counts, cosine transform and pooling."""
import numpy as np
import pytest
import scipy.stats
import xarray as xr

from analysis import characteristics, closures, diagnostics, instability_map

BIN = 0.5  # the engine's field2d bins (λ1)


def counts(y_members, ly, times=(0.0,), x_centre=0.25):
    """field2d-like counts (member, time, x, y) of disk y positions (per member: an array (time, disks), or a
    list of arrays, one per time) in the engine's 0.5 λ1 bins, the last bin overhanging the wall as the
    engine's does."""
    nb = int(np.ceil(ly / BIN - 1e-9))
    rows = []
    for member in y_members:
        out = np.zeros((len(member), nb))
        for t, y in enumerate(member):
            out[t] = np.bincount(np.minimum((np.asarray(y) / BIN).astype(int), nb - 1), minlength=nb)
        rows.append(out)
    y = (np.arange(nb) + 0.5) * BIN
    return xr.DataArray(np.array(rows, float)[:, :, None, :], dims=("member", "time", "x", "y"),
                        coords={"time": list(times), "x": [x_centre], "y": y})


def spectra_of(c, ly):
    return xr.concat([instability_map.band_spectra(c.isel(member=m), ly=ly) for m in range(c.sizes["member"])],
                     dim="member")


def test_growth_rate_of_a_known_exponential():
    t = np.round(np.arange(0.0, 4.0001, 0.05), 10)
    sigma, t_on = 1.7, 2.0
    ratio = xr.DataArray(1.0 + 0.5 * np.exp(sigma * (t - 1.0)), dims="time", coords={"time": t})
    g = instability_map.growth_rate(ratio, t_on, window=1.0)
    assert g["rate"] == pytest.approx(sigma, rel=1e-9)
    assert g["t_from"] == pytest.approx(2.0) and g["t_to"] == pytest.approx(3.0) and g["samples"] == 21
    # leave-one-out series whose rates scatter by a known amount: the jackknife error is (M-1)/sqrt(M) times
    # their spread over sqrt(M - 1)... computed here the jackknife way
    rates = sigma + np.array([-0.02, 0.01, 0.0, 0.03, -0.01])
    loo = xr.concat([1.0 + 0.5 * np.exp(r * (ratio.time - 1.0)) for r in rates], dim="member")
    g = instability_map.growth_rate(ratio, t_on, window=1.0, replicates=loo)
    m = rates.size
    assert g["rate_se"] == pytest.approx(np.sqrt((m - 1) / m * np.sum((rates - rates.mean()) ** 2)), rel=1e-6)
    # no onset, or too few samples above the noise floor: no rate
    assert np.isnan(instability_map.growth_rate(ratio, np.nan)["rate"])
    flat = xr.ones_like(ratio) * 0.9
    assert np.isnan(instability_map.growth_rate(flat, t_on)["rate"])


@pytest.mark.parametrize("ly, k", [(17.2, 5), (68.8, 20)])
def test_dominant_wavelength_of_an_imposed_mode(ly, k):
    # Disks whose density across the strip is 1 + 0.6 cos(pi k y / L_y): the cosine mode k of the reflective
    # walls, wavelength 2 L_y / k = 6.88 λ1 in both strips; structureless noise on top (8 members).
    rng = np.random.default_rng(1)
    per_member = int(300 * ly)

    def draw(n):
        y = rng.uniform(0, ly, 3 * n)
        keep = rng.uniform(0, 1.6, y.size) < 1 + 0.6 * np.cos(np.pi * k * y / ly)
        return y[keep][:n]

    c = counts([[draw(per_member)] for _ in range(8)], ly)
    spectra = spectra_of(c, ly)
    # (the transform spans the bins wholly inside the strip, 17.0 and 68.5 λ1: mode k is 2 x that / k)
    window = np.floor(ly / BIN) * BIN
    dom = instability_map.dominant_wavelength(spectra.sum("member").isel(band=0), 0.0)
    assert dom["wavelength"] == pytest.approx(2 * window / k, rel=1e-9)
    assert dom["wavelength"] == pytest.approx(6.88, rel=0.015)
    # the same structure read in the 4-10 λ1 band makes the map's measure far above its no-structure level
    m = instability_map.measure(spectra)
    assert float(m["instability_ratio"].isel(band=0, time=0)) > 3 * m.attrs["no_structure_level"]


def test_long_band_counts_modes_by_wavelength_not_index():
    for ly, modes in ((17.0, [8.5, 6.8, 5.667, 4.857, 4.25]), (68.5, None)):
        wl = 2 * ly / np.arange(1, int(ly / BIN))
        sel = wl[instability_map.long_band_modes(wl)]
        assert sel.min() >= 4 and sel.max() <= 10
        if modes:
            assert np.allclose(sel, modes, rtol=1e-3)
        else:
            assert sel.size == 21  # k = 14..34


def test_c_minus_time_of_a_uniform_state():
    # Gas at rest in the piston frame, uniform T and density: the C- from the front at x_s = 5 when it stops
    # (t = 1) runs at -c and reaches the piston at 1 + 5 / c.
    t = np.round(np.arange(0.0, 6.0001, 0.05), 10)
    x = np.arange(0.25, 40.0, 0.5)
    shape = (t.size, x.size)
    ds = xr.Dataset({"density": (("time", "x"), np.full(shape, 2.0)), "T": (("time", "x"), np.full(shape, 4.0)),
                     "ux": (("time", "x"), np.zeros(shape))}, coords={"time": t, "x": x},
                    attrs={"eta": 0.012, "model": "md", "eps": 0.9})
    x_s = xr.DataArray(np.full(t.size, 5.0), dims="time", coords={"time": t})
    out = {"pullback": {"occurred": True, "t_start": 1.0}, "stall": {"stalled": False, "t_start": np.nan}}
    for kind in ("eos", "paper"):
        field = characteristics.FlowField(ds, sound_speed=kind)
        res = diagnostics._c_minus_from_stop(ds, out, x_s, field, kind)
        c = float(closures.sound_speed(4.0, 2.0, 0.012, 1.0, kind))
        assert res["t_stop"] == 1.0 and res["stopped_by"] == "pullback"
        assert res[f"t_c_minus_{kind}"] == pytest.approx(1.0 + 5.0 / c, abs=2e-3)
    events = instability_map.events({"c_minus_from_stop": res, "pullback": {"occurred": True, "drop": 0.7},
                                     "equilibrium": {"t_start": 2.1}, "stall": {"stalled": False}})
    assert events["t_c_minus"] == res["t_c_minus"] and events["pullback_depth"] == 0.7 and events["t_eq"] == 2.1


@pytest.mark.parametrize("ly, members", [(17.2, 10), (17.2, 3), (68.8, 10)])
def test_no_structure_level_against_monte_carlo(ly, members):
    # Structureless disks (uniform in y, 100 per λ1 of strip in the band) through the map's counts, cosine
    # transform and pooling: the pooled ratio follows F(M n_long, M n_short), so its quantiles are the
    # F quantiles, which depend on the member count and, through n_long, on the strip.
    rng = np.random.default_rng(7)
    trials = 2000  # (one "time" per trial)
    n = int(100 * ly)
    c = counts([rng.uniform(0, ly, (trials, n)) for _ in range(members)], ly, times=range(trials))
    m = instability_map.measure(spectra_of(c, ly))
    ratios = m["instability_ratio"].isel(band=0).values
    dof_long, dof_short = m.attrs["dof_long"], m.attrs["dof_short"]
    assert dof_long == (5 if ly == 17.2 else 21) and dof_short == 8
    law = scipy.stats.f(members * dof_long, members * dof_short)
    for q in (0.5, 0.9, 0.99):  # the share of trials above each F quantile, within 4 binomial errors
        above = float(np.mean(ratios > law.ppf(q)))
        assert abs(above - (1 - q)) <= 4 * np.sqrt(q * (1 - q) / trials), (q, above)
    assert m.attrs["no_structure_level"] == pytest.approx(law.ppf(1 - 1e-3))
    # the level falls with more members and with the wider strip's more modes
    assert instability_map.no_structure_level(5, 8, 10) < instability_map.no_structure_level(5, 8, 3)
    assert instability_map.no_structure_level(21, 8, 10) < instability_map.no_structure_level(5, 8, 10)


def test_the_events_are_compared_with_the_onset_over_the_same_cases():
    # A front that never stops has t_eq but no t_stop or t_C-: it must not enter t_eq's RMS alone.
    nan = np.nan
    ds = xr.Dataset({"onset": (("ratio", "eps"), [[2.0], [4.0], [nan]]),
                     "t_c_minus": (("ratio", "eps"), [[2.0], [nan], [1.0]]),
                     "t_stop": (("ratio", "eps"), [[1.5], [nan], [0.5]]),
                     "t_eq": (("ratio", "eps"), [[2.5], [1.0], [1.2]])},
                    coords={"ratio": [1.5, 1.0, 2.0], "eps": [0.95]})
    rms, n = instability_map.event_rms(ds)
    assert n == 1
    assert rms == pytest.approx({"t_c_minus": 0.0, "t_stop": 0.5, "t_eq": 0.5})

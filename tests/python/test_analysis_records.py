"""The typed diagnostics records (analysis.records) and their one serializer: what is written comes back."""
import json
import math

import numpy as np
import pytest
import xarray as xr

from analysis import products, records
from analysis.records import CaseDiagnostics, CMinusFromStop, Instability, Pullback


def _case():
    t = xr.DataArray(np.linspace(0, 2, 5), dims="time")
    return CaseDiagnostics(
        model="md", up=20.0, eps=0.95, ustar=10.0, up_over_ustar=2.0, x_s_max=np.float64(9.25),
        pullback=Pullback(occurred=None, t_start=1.5, drop=np.nan),
        pullback_cells={"cells2": Pullback(occurred=True, t_start=1.0, samples=3)},
        c_minus_from_stop=CMinusFromStop(t_stop=1.5, stopped_by="pullback", t_c_minus=2.25),
        instability=Instability(measure="instability_ratio", onset={0: 1.85, 1: np.nan}, bands=[[0.0, 1.5], [1.5, 3.0]],
                                onset_at_level={"half": {0: 1.6, 1: np.nan}}, onset_se={0: 0.09, 1: np.nan},
                                series=xr.DataArray(np.ones((5, 2)), dims=("time", "band"), coords={"time": t})),
        shock_front=xr.DataArray(np.arange(5.0), dims="time", coords={"time": t}))


def test_a_record_comes_back_from_its_json_with_its_types():
    d = _case()
    back = records.from_plain(CaseDiagnostics, json.loads(json.dumps(records.plain(d))))
    assert back.pullback.occurred is None and back.pullback.t_start == 1.5 and math.isnan(back.pullback.drop)
    assert math.isnan(back.pullback.t_end)  # unset: its default
    assert back.pullback_cells["cells2"].occurred is True and back.pullback_cells["cells2"].samples == 3
    assert back.instability.onset[0] == 1.85 and math.isnan(back.instability.onset[1])  # band keys are ints again
    assert back.instability.onset_at_level["half"][0] == 1.6
    assert back.c_minus_from_stop.stopped_by == "pullback" and back.x_s_max == 9.25
    assert back.instability.series is None and back.shock_front is None  # arrays are not JSON


def test_plain_writes_nan_as_null_and_leaves_arrays_out():
    p = records.plain(_case())
    assert "shock_front" not in p and "series" not in p["instability"]
    assert p["pullback"]["drop"] is None and "occurred" not in p["pullback"]  # None: unset
    assert records.plain({"a": 1.23456789}, digits=4) == {"a": 1.2346}


def test_an_unknown_field_is_refused():
    with pytest.raises(ValueError, match="Pullback: unknown fields"):
        records.from_plain(Pullback, {"occurred": True, "depth": 1.0})
    with pytest.raises(TypeError):
        Pullback(depth=1.0)


def test_a_record_reads_by_key_like_its_json():
    pb = Pullback(occurred=None, t_start=1.5)
    assert pb["occurred"] is None and pb["t_start"] == 1.5
    assert "occurred" not in pb and "t_start" in pb and dict(pb)["t_start"] == 1.5
    with pytest.raises(KeyError):
        pb["depth"]


def test_the_products_round_trip_numbers_and_curves(tmp_path):
    d = _case()
    products.save_diagnostics(d, tmp_path / "md_up20_eps0.95", provenance={"git_commit": "abc"})
    back = products.load_diagnostics(tmp_path / "md_up20_eps0.95")
    assert isinstance(back, CaseDiagnostics) and back.provenance["git_commit"] == "abc"
    np.testing.assert_array_equal(back.shock_front.values, d.shock_front.values)
    np.testing.assert_array_equal(back.instability.series.values, d.instability.series.values)
    assert back.instability.onset == {0: 1.85, 1: back.instability.onset[1]} and math.isnan(back.instability.onset[1])

"""The resolution study of the 2D continuum (analysis/resolution.py, SPEC section 9): the runs of the
resolution profile as SPEC section 9 lays them out, the dominant transverse wavelength of a known field,
and the convergence test of the onset on synthetic onsets."""
from collections import Counter

import numpy as np
import pytest
import xarray as xr

from analysis import config as configuration
from analysis import resolution

SCHEMA = configuration.load_schema()


def test_the_resolution_profile_runs_the_grids_solvers_and_seeds_of_spec_section_9():
    import yaml
    from pathlib import Path
    from snakemake.utils import update_config
    config = yaml.safe_load(Path("workflow/config/default.yaml").read_text())
    update_config(config, yaml.safe_load(Path("workflow/config/profiles/resolution.yaml").read_text()))
    configuration.check_merged(config, SCHEMA)
    plan = resolution.run_plan(config["resolution"])
    count = Counter((r["case"], r["dx"], r["solver"]) for r in plan)
    # the default solver (hybrid) on 0.343, 0.172 (one seed), 0.086, 0.039 (three seeds), u_p = 20 and 10;
    # HLLC and HLLE at the two finest grids for u_p = 20, three seeds each
    expected = {}
    for case in ("up20_eps0.95", "up10_eps0.95"):
        expected.update({(case, 0.343, "hybrid"): 1, (case, 0.172, "hybrid"): 1,
                         (case, 0.086, "hybrid"): 3, (case, 0.039, "hybrid"): 3})
    for dx in (0.086, 0.039):
        expected.update({("up20_eps0.95", dx, "hllc"): 3, ("up20_eps0.95", dx, "hlle"): 3})
    assert dict(count) == expected
    assert len({r["name"] for r in plan}) == len(plan) == 28
    assert {r["seed"] for r in plan if r["dx"] == 0.039} == {1, 2, 3}


def test_dominant_wavelength_of_a_known_transverse_mode():
    # ρ = 1 + 0.1 cos(2π y / 4.3) on 17.2 λ1 between reflective walls (cosine mode k = 8), plus a weaker
    # mode of wavelength 2.15: the strongest is 4.3. Beyond x = 5 a stronger mode that must not count.
    y = (np.arange(200) + 0.5) * 17.2 / 200
    x = (np.arange(100) + 0.5) * 0.1
    near = 1 + 0.1 * np.cos(2 * np.pi * y / 4.3) + 0.03 * np.cos(2 * np.pi * y / 2.15)
    far = 1 + 0.5 * np.cos(2 * np.pi * y / 8.6)
    field = np.where(x[:, None] < 5, near[None, :], far[None, :])
    rho = xr.DataArray(field, dims=("x", "y"), coords={"x": x, "y": y})
    assert resolution.dominant_wavelength(rho) == pytest.approx(4.3)


def _study(onsets_fine, onsets_next, case="up20_eps0.95"):
    rows = [(0.039, o) for o in onsets_fine] + [(0.086, o) for o in onsets_next]
    return xr.Dataset({"onset_near": ("run", [o for _, o in rows])},
                      coords={"run": [f"r{i}" for i in range(len(rows))], "case": ("run", [case] * len(rows)),
                              "dx": ("run", [d for d, _ in rows]), "solver": ("run", ["hybrid"] * len(rows))})


@pytest.mark.parametrize("fine, coarse, converged", [
    ([2.0, 2.1, 1.9], [2.05, 1.95, 2.1], True),     # difference 0 ± 0.08
    ([1.2, 1.25, 1.3], [2.0, 2.1, 2.05], False),    # moves by 0.8, uncertainty 0.04
    ([2.0, np.nan, 1.9], [2.05, 1.95, 2.1], None),  # a seed without onset: unknown
    ([np.nan] * 3, [np.nan] * 3, True),             # no onset on either grid
    ([np.nan] * 3, [2.0, 2.1, 2.05], False),        # an onset on one grid only
    ([], [2.0, 2.1, 2.05], None),                   # no run on the finest grid
])
def test_onset_convergence_between_the_two_finest_grids(fine, coarse, converged):
    result = resolution.convergence(_study(fine, coarse), "hybrid", grids=[0.343, 0.172, 0.086, 0.039])
    assert result["converged"] is converged
    row = result["cases"][0]
    assert row["grids"] == [0.039, 0.086] and row["why"]
    if converged is not None and np.isfinite(fine).all() and np.isfinite(coarse).all():
        se = np.hypot(np.std(fine, ddof=1) / np.sqrt(3), np.std(coarse, ddof=1) / np.sqrt(3))
        assert row["uncertainty"] == pytest.approx(se)
        assert row["difference"] == pytest.approx(np.mean(fine) - np.mean(coarse))

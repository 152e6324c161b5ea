"""Ensemble statistics shared by the analysis modules."""
from __future__ import annotations

import numpy as np
import xarray as xr


def jackknife_error(leave_one_out: xr.DataArray, dim: str = "member") -> xr.DataArray:
    """Jackknife standard error √((M-1)/M Σ_k (θ_k - θ̄)²) of the leave-one-out estimates θ_k along ``dim``."""
    m = leave_one_out.sizes[dim]
    return np.sqrt((m - 1) / m * ((leave_one_out - leave_one_out.mean(dim)) ** 2).sum(dim))

"""Analysis of piston-driven shocks in granular gases: loading engine outputs, ensemble reduction,
shock tracking, characteristics, relaxation fits, instability measures and the paper's claims.

Every function works on xarray objects with named dimensions (``time``, ``x``, ``y``, ``member``)
in the units of SPEC section 1 (lengths in λ1, speeds in u_rms1, T/T1, ρ/ρ1, p/p1).
"""
from .io import open_group, provenance

__all__ = ["open_group", "provenance"]

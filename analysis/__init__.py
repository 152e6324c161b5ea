"""Analysis of piston-driven shocks in granular gases: loading engine outputs, ensemble reduction,
shock tracking, characteristics, relaxation fits, instability measures and the paper's claims.

Every function works on xarray objects with named dimensions (``time``, ``x``, ``y``, ``member``)
in the units of SPEC section 1 (lengths in λ1, speeds in u_rms1, T/T1, ρ/ρ1, p/p1).

Modules (one concept each): ``io`` (engine outputs), ``closures`` (SPEC section 2), ``ensemble``
(member reduction, reduced files), ``shock`` (front x_s(t), dx_s/dt), ``characteristics`` (P, C+, C-),
``relaxation`` (τ_R fits), ``structure`` (pullback, stall, re-pressurisation, equilibrium zone,
developed speed), ``instability`` (transverse power ratio, density-RMS growth, onset),
``diagnostics`` (all of these for one case, as the typed records of ``records``, written and read back by
``products``), ``instability_map`` (the map of SPEC section 11: a measure
that compares across cases and strip widths) and ``claims`` (SPEC sections 6, 8 and 11).
"""
from .io import open_group, open_members, open_snapshots, provenance

__all__ = ["open_group", "open_members", "open_snapshots", "provenance"]

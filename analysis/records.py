"""The typed records of one case's diagnostics, and their one serializer.

analysis.structure returns its readings of a front (pullback, stall, developed speed, ...) as these
records; analysis.diagnostics gathers them with the case's curves into a `CaseDiagnostics`; the
products (analysis.products) write the numbers with `plain` (JSON) and read them back with
`from_plain`, which rebuilds every record from the field types declared here. Each record is a frozen
dataclass, read by attribute or, like the JSON it is written as, by key (a record is a read-only
Mapping of its fields that are set, so that it splats into a claim's evidence).

To add a diagnostic: add a field (with its type and default) to the record it belongs to, or a new
record and a field of `CaseDiagnostics`; the serializer follows the declarations.
"""
from __future__ import annotations

import dataclasses
import types
import typing
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
import xarray as xr

NAN = float("nan")


class Record(Mapping):
    """A dataclass as a read-only Mapping: every declared field reads by key (None where unset), and its
    keys, ``in`` and iteration are the fields that are set (not None), as in the JSON it is written as."""

    def __getitem__(self, name):
        if name not in _field_names(type(self)):
            raise KeyError(name)
        return getattr(self, name)

    def __contains__(self, name):
        return name in _field_names(type(self)) and getattr(self, name) is not None

    def __iter__(self):
        return (f for f in _field_names(type(self)) if getattr(self, f) is not None)

    def __len__(self):
        return sum(1 for _ in self)


def _field_names(cls) -> tuple:
    return tuple(f.name for f in dataclasses.fields(cls))


@dataclass(frozen=True, eq=False)
class Pullback(Record):
    """A retreat of the front toward the piston (structure.pullback, structure.pullback_deterministic)."""
    occurred: bool | None = None
    t_start: float = NAN  # the front stops: time of the running maximum
    t_end: float = NAN  # the deepest point
    drop: float = NAN  # λ1
    x_peak: float = NAN
    x_min: float = NAN
    min_drop: float = NAN  # the depth that counts as a pullback
    samples: int | None = None  # (deterministic fronts) samples the retreat must hold


@dataclass(frozen=True, eq=False)
class Stall(Record):
    """The front stopping in the piston frame (structure.stall)."""
    stalled: bool | None = None
    t_start: float = NAN
    t_end: float = NAN
    v_min: float = NAN
    v_max: float = NAN
    speed: float = NAN  # the stall level
    min_duration: float = NAN


@dataclass(frozen=True, eq=False)
class DevelopedSpeed(Record):
    """The slope of x_s over the late window (structure.developed_front_speed)."""
    speed: float = NAN
    speed_se: float = NAN
    t_from: float = NAN
    t_to: float = NAN
    r_squared: float = NAN
    speed_se_kind: str | None = None  # "fit" or the jackknife over members
    speed_se_fit: float = NAN


@dataclass(frozen=True, eq=False)
class Equilibrium(Record):
    """The start of the equilibrium zone at the piston (structure.equilibrium_zone_start)."""
    t_start: float = NAN
    T_peak: float = NAN
    T_eq: float = NAN
    t_peak: float = NAN
    band: list[float] | None = None
    fraction: float = NAN


@dataclass(frozen=True, eq=False)
class DevelopedStage(Record):
    """From when the front runs at its developed speed (structure.developed_stage_start)."""
    t_start: float = NAN
    tolerance: float = NAN
    window: float = NAN


@dataclass(frozen=True, eq=False)
class LateSpeed(Record):
    """The slopes of the two halves of the late window (structure.late_speed_halves)."""
    speed_first: float = NAN
    speed_second: float = NAN
    difference: float = NAN
    difference_se: float = NAN
    difference_se_kind: str | None = None
    halves: list[list[float]] | None = None


@dataclass(frozen=True, eq=False)
class CMinusFromStop(Record):
    """t_stop and t_C-: the C- launched from the front when it stops reaches the piston (SPEC section 8)."""
    t_stop: float = NAN
    stopped_by: str = "none"  # "pullback", "stall" or "none"
    t_c_minus_eos: float = NAN
    t_c_minus_paper: float = NAN
    t_c_minus: float = NAN  # with the case's own sound speed


@dataclass(frozen=True, eq=False)
class Instability(Record):
    """Onsets of the instability measure per band over t <= until (analysis.instability)."""
    measure: str = ""
    threshold: float = NAN
    persist: int | None = None
    until: float = NAN
    onset: dict[int, float] = field(default_factory=dict)  # by band index; NaN: no onset
    bands: list[list[float]] = field(default_factory=list)  # [lo, hi) λ1 from the piston
    onset_at_level: dict[str, dict[int, float]] = field(default_factory=dict)
    onset_se: dict[int, float] = field(default_factory=dict)
    series: xr.DataArray | None = None  # the measure the onsets are read from (time, band)
    series_se: xr.DataArray | None = None


@dataclass(frozen=True, eq=False)
class Seed(Record):
    """Continuum 2D: the seed that reached the front (SPEC section 9), the incoming RMS over the seeded
    RMS (its time mean and minimum over t > 0)."""
    seeded_rms: float = NAN
    reached: float = NAN
    reached_min: float = NAN


@dataclass(frozen=True, eq=False)
class CaseDiagnostics(Record):
    """Everything analysis.diagnostics.case_diagnostics reads off one reduced case."""
    model: str = ""
    up: float = NAN
    eps: float = NAN
    ustar: float = NAN
    up_over_ustar: float = NAN
    front_criterion: str = "temperature"
    x_s_max: float = NAN
    t_x_s_max: float = NAN
    front_half_speed_time: float = NAN
    pullback: Pullback | None = None
    stall: Stall | None = None
    developed_speed: DevelopedSpeed | None = None
    equilibrium: Equilibrium | None = None
    developed_stage: DevelopedStage | None = None
    late_speed: LateSpeed | None = None
    pullback_cells: dict[str, Pullback] | None = None  # deterministic fronts: by retreat depth in cells
    c_minus_from_stop: CMinusFromStop | None = None
    instability: Instability | None = None
    seed: Seed | None = None
    # the curves (the netCDF product's groups)
    shock_front: xr.DataArray | None = None
    shock_front_density: xr.DataArray | None = None
    front_velocity: xr.DataArray | None = None
    particle_paths: xr.DataArray | None = None
    relaxation: xr.Dataset | None = None
    relaxation_floored: xr.Dataset | None = None
    repressurisation: xr.Dataset | None = None
    repressurisation_event: xr.Dataset | None = None
    provenance: dict | None = None  # (manifest.stamp) where the product came from


@dataclass(frozen=True, eq=False)
class MapCase(Record):
    """One case of the instability map (analysis.instability_map.case_map; SPEC section 11)."""
    model: str = "md"
    up: float = NAN
    eps: float = NAN
    ustar: float = NAN
    up_over_ustar: float = NAN
    map_set: str = "md_map"  # md_map (the grid) or md_wide (the wide strips)
    ly: float = NAN
    n: int | None = None
    t_end: float = NAN
    lx: float = NAN
    far_wall_margin: float = NAN  # λ1 between the front's furthest reach plus the piston's travel and the far wall
    onset: float = NAN  # the earliest onset among the bands within 3 λ1 of the piston
    onset_se: float = NAN
    onset_band: int | None = None
    until: float = NAN
    threshold: float = NAN
    no_structure_level: float = NAN
    long_band: list[float] = field(default_factory=list)  # λ1: the long modes by wavelength
    members: int | None = None
    dof_long: int | None = None
    dof_short: int | None = None
    common_delay: float = NAN
    growth_window: float = NAN
    growth_rate: float = NAN
    growth_rate_se: float = NAN
    growth_samples: int | None = None
    dominant_wavelength: float = NAN
    dominant_time: float = NAN
    dominant_wavelength_late: float = NAN
    spectrum_at_dominant: dict[str, list[float]] | None = None
    t_stop: float = NAN
    stopped_by: str = "none"
    t_c_minus: float = NAN
    t_c_minus_paper: float = NAN
    t_eq: float = NAN
    pullback: bool | None = None
    pullback_depth: float = NAN
    stalled: bool | None = None
    x_s_max: float = NAN
    t_repressurisation: float = NAN
    instability: Instability | None = None  # the map's measure (long modes by wavelength)
    provenance: dict | None = None


def flag(value):
    """A yes/no diagnostic as True, False or None (undefined); NaN does not pass for True."""
    if value is None or (np.ndim(value) == 0 and isinstance(value, (float, np.floating)) and not np.isfinite(value)):
        return None
    return bool(value)


ARRAYS = (xr.DataArray, xr.Dataset)


def plain(value, digits: int | None = None):
    """A JSON value: records and mappings as objects (without their arrays), numbers as numbers, NaN and
    infinities as null; floats rounded to ``digits`` when given."""
    if isinstance(value, Record):  # (its fields that are set; from_plain restores the others' defaults)
        return {name: plain(x, digits) for name, x in value.items() if not isinstance(x, ARRAYS)}
    if isinstance(value, Mapping):
        return {str(k): plain(x, digits) for k, x in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [plain(x, digits) for x in value]
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, (float, np.floating)):
        if not np.isfinite(value):
            return None
        return round(float(value), digits) if digits is not None else float(value)
    return value


def from_plain(kind, value):
    """The value of declared type ``kind`` from its JSON form (the inverse of `plain` for records)."""
    origin, args = typing.get_origin(kind), typing.get_args(kind)
    if origin in (typing.Union, types.UnionType):
        if value is None:
            return NAN if float in args else None
        inner = [a for a in args if a is not type(None)]
        return from_plain(inner[0], value)
    if isinstance(kind, type) and issubclass(kind, Record):
        hints = typing.get_type_hints(kind)
        unknown = set(value) - set(hints)
        if unknown:
            raise ValueError(f"{kind.__name__}: unknown fields {sorted(unknown)}")
        return kind(**{k: from_plain(hints[k], v) for k, v in value.items()})
    if origin is dict:
        key, item = args
        return {key(k): from_plain(item, v) for k, v in value.items()}
    if origin is list:
        return [from_plain(args[0], v) for v in value]
    if kind is float:
        return NAN if value is None else float(value)
    return value


def updated(record: Record, **fields) -> Record:
    """``record`` with ``fields`` replaced (the products: their netCDF groups read back, their provenance)."""
    return dataclasses.replace(record, **fields)

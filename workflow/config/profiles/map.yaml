# The instability map (SPEC section 11): MD ensembles on u_p/u* x eps at the paper's N and strip, and wide
# strips (L_y = 68.8, N = 120,000: the same L_x) of the main case and of u_p/u* = 1.5, to tell whether the
# dominant transverse wavelength belongs to the gas or to the box. `snakemake --config profile=map` builds
# the map only (targets); the paper's sections below are the paper profile's, which the schema requires and
# the map's targets do not run.
# Run length (SPEC section 8): t_end = (L_x - x_s,max - 5)/u_p, L_x = 173.886, rounded down to the output grid
# and capped at t_end_cap; x_s,max per u_p/u* (front_reach): 8 at u_p = 20 (the extended profile's
# measurement), and otherwise above the front positions measured in single members at eps = 0.95 (9.9 by
# t = 6 at u_p = 17.5, 9.2 at 25, 17.9 by t = 10 at 7.5) plus the developed front's travel to t_end; only
# u_p >= 17.5 (t_end 8.9, 8.0, 6.35, 5.3) fall below the cap. map.nc records each case's measured margin.
description: "map: MD ensembles on u_p/u* in 0.75-3 x eps in 0.7-0.95 (N = 30,000, L_y = 17.2), and two wide strips"
targets: [map]
map:
  n: 30000
  ly: 17.2
  t_therm: 20
  dt_out: 0.05
  dx: 0.5
  walls: reflective
  snapshots: [3.9]
  members: 10
  ratios: [0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 2.5, 3.0]
  front_reach: [18, 15, 13, 11, 12, 8, 9.5, 9.5]
  eps: [0.95, 0.90, 0.80, 0.70]
  t_end_cap: 10
  stability_until: 6           # judged over t <= min(6, t_end), so that cases of different lengths compare
  long_band: [4, 10]           # lambda1: the long modes by wavelength, the same band at every strip height
  common_delay: 1.0            # the dominant wavelength at t = t_onset + 1
  wide:
    n: 120000
    ly: 68.8
    cases:
      - {ratio: 2.0, eps: 0.95}
      - {ratio: 1.5, eps: 0.95}
  resources: {mem_mb: 3000, runtime: 60}
gas: {eta: 0.012, ustar: 10}
md:
  n: 30000
  ly: 17.2
  t_therm: 20
  t_end: 6
  dt_out: 0.05
  dx: 0.5
  walls: reflective
  snapshots: [0.3, 1.5, 2.7, 3.9]
  members: 25
  cases: &cases
    - {up: 20, eps: 0.95}
    - {up: 15, eps: 0.95}
    - {up: 10, eps: 0.95}
    - {up: 20, eps: 0.90}
    - {up: 20, eps: 0.80}
  resources: {mem_mb: 3000, runtime: 120}
continuum_1d:
  # Long enough that every particle path fitted for τ_R starts inside the domain (ξ ≤ u_p t_end).
  length: 130
  dx: 0.039
  t_end: 6
  dt_out: 0.05
  cases: *cases
continuum_2d:
  length: 60
  height: 17.2
  dx: 0.343
  t_end: 6
  dt_out: 0.05
  perturb: 0.10
  perturb_cell: 0.5
  seed: 1
  snapshots: [0.3, 1.5, 2.7, 3.9]
  cases:
    - {up: 20, eps: 0.95}
    - {up: 10, eps: 0.95}
# Figure 1: the purely inelastic gas (u* = 0) against the viscoelastic one, both continuum 1D.
# Kamenetsky et al. (2000) make collisions elastic above a packing threshold; this is ours.
inelastic_1d:
  eta_elastic: 0.5
  t_end: 6
  cases:
    - {up: 20, eps: 0.95}
analysis:
  sound_speed: eos            # eos (SPEC section 2) or paper (the printed formula)
  xi_paths: {start: 4, stop: 100, step: 8}   # particle paths drawn on the x-t maps, ξ = x(t=0)
  relaxation_paths: 24          # particle paths fitted for τ_R, spread over the ξ that cross the front
  characteristic_interval: 0.25                # C+ from the piston and C- from the front, every Δt
  instability_bands: [[0.0, 1.5], [1.5, 3.0], [3.0, 5.0], [0.0, 5.0]]   # [0, 5): the growth test of SPEC section 8
  superseded_by:
    profile: extended
    claims: [strong_pullback, tau_plateau]
    reason: "they read the developed stage (the constant late speed; the paths crossing the front after it has begun), which runs to t = 6 barely reach; the extended profile runs each case until its shock nears the far wall and adds the confirmation ensemble"
  instability_threshold: 2.0  # onset level: the MD power ratio (at least its no-structure 99.9 % quantile for the member count: 7.1 for 4 members, 1.55 for 25) or the continuum RMS growth

# The resolution and solver study of the 2D continuum (SPEC section 9, figure S2): its targets alone
# (resolution.only); the other sections are the ci profile's, required by the schema and not run.
description: "the 2D continuum's resolution and solver study: dx = 0.343 to 0.039 lambda1, three solvers, three seeds"
gas: {eta: 0.012, ustar: 10}
md:
  n: 1200
  ly: 2.0
  t_therm: 3
  t_end: 2
  dt_out: 0.1
  dx: 0.5
  walls: reflective
  snapshots: [0.3, 1.5]
  members: 2
  confirmation_seed_base: confirmation-1
  cases: &cases
    - {up: 20, eps: 0.95, t_end: 2.5}
    - {up: 15, eps: 0.95}
    - {up: 10, eps: 0.95}
    - {up: 20, eps: 0.90}
    - {up: 20, eps: 0.80}
  resources: {mem_mb: 500, runtime: 10}
continuum_1d:
  # Long enough that every particle path fitted for τ_R starts inside the domain (ξ ≤ u_p t_end).
  length: 55
  dx: 0.2
  t_end: 2
  dt_out: 0.1
  cases: *cases
continuum_2d:
  length: 30
  height: 4.0
  dx: 0.5
  t_end: 2
  dt_out: 0.1
  perturb: 0.10
  perturb_cell: 0.5
  perturb_mode: entropy
  threads: 2
  seed: 1
  snapshots: [0.3, 1.5]
  cases:
    - {up: 20, eps: 0.95}
    - {up: 10, eps: 0.95}
inelastic_1d:
  eta_elastic: 0.5
  t_end: 2
  cases:
    - {up: 20, eps: 0.95}
analysis:
  sound_speed: eos
  xi_paths: {start: 2, stop: 40, step: 4}
  relaxation_paths: 24          # particle paths fitted for τ_R, spread over the ξ that cross the front
  characteristic_interval: 0.25
  instability_bands: [[0.0, 1.5], [1.5, 3.0], [3.0, 5.0], [0.0, 5.0]]   # [0, 5): the growth test of SPEC section 8
  instability_threshold: 2.0  # onset level: the MD power ratio (at least its no-structure 99.9 % quantile for the member count: 7.1 for 4 members, 1.55 for 25) or the continuum RMS growth
resolution:
  only: true
  # A short domain fed by the inflow (the front stays within 8 λ1 of the piston to t = 6 at u_p = 20).
  length: 20
  height: 17.2
  dt_out: 0.05
  perturb: 0.10
  perturb_cell: 0.5
  perturb_mode: entropy
  snapshots: [1.5, 2.1, 2.7, 3.3, 3.9]
  threads: 2
  grids: [0.343, 0.172, 0.086, 0.039]
  solvers: [hybrid, hllc, hlle]   # the default (hybrid) first
  solver_grids: 2                 # the other solvers at the two finest grids, u_p = 20
  solver_up: 20
  seeds: [1, 2, 3]
  seed_grids: 2                   # three seeds per run at the two finest grids
  # u_p = 20 to 4.5: the onset window [1.5, 2.7] and the growth from 2.7 to 3.9 of the instability
  # claims (the paper's window); u_p = 10 to 6, the stability claim's horizon.
  cases:
    - {up: 20, eps: 0.95, t_end: 4.5}
    - {up: 10, eps: 0.95, t_end: 6}

# The smallest run that still exercises every rule and figure (CI): tiny systems, short times.
description: "CI: N = 1,200 on a 2 λ1 strip to t = 2, 2 members per case"
targets: [paper, map]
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
# The resolution study of SPEC section 9 on tiny grids (every rule and figure S2; the paper's study:
# profiles/resolution.yaml).
resolution:
  length: 12
  height: 4.0
  dt_out: 0.1
  perturb: 0.10
  perturb_cell: 0.5
  perturb_mode: entropy
  snapshots: [1.5, 2.0]
  threads: 2
  grids: [0.5, 0.25]
  solvers: [hybrid, hllc, hlle]
  solver_grids: 1
  solver_up: 20
  seeds: [1, 2, 3]
  seed_grids: 2
  cases:
    - {up: 20, eps: 0.95, t_end: 2}
    - {up: 10, eps: 0.95, t_end: 2}
# The instability map (SPEC section 11) on a 2 x 2 mini grid of tiny systems, and one wider strip: every map
# rule, figure 10 and the map's claims. An 8 λ1 strip holds 3 cosine modes of 4-10 λ1 (16 at L_y = 16, 6).
map:
  n: 2400
  ly: 8.0
  t_therm: 3
  dt_out: 0.1
  dx: 0.5
  walls: reflective
  snapshots: [0.5]
  members: 3
  ratios: [1.0, 2.0]
  front_reach: [9, 8]
  eps: [0.95, 0.80]
  t_end_cap: 2
  stability_until: 6
  long_band: [4, 10]
  common_delay: 0.3
  wide:
    n: 4800
    ly: 16.0
    cases:
      - {ratio: 2.0, eps: 0.95}
  resources: {mem_mb: 500, runtime: 10}

# A first look in minutes: the paper's cases and resolution of the physics, on a narrow strip
# (L_y = 3.44 λ1, N = 6000, so L_x is the paper's) with 4 members per case; continuum at 2× coarser 1D.
description: "quick look: N = 6,000 on a 3.44 λ1 strip, 4 members per case"
gas: {eta: 0.012, ustar: 10}
md:
  n: 6000
  ly: 3.44
  t_therm: 10
  t_end: 6
  dt_out: 0.05
  dx: 0.5
  walls: reflective
  snapshots: [0.3, 1.5, 2.7, 3.9]
  members: 4
  cases: &cases
    - {up: 20, eps: 0.95}
    - {up: 15, eps: 0.95}
    - {up: 10, eps: 0.95}
    - {up: 20, eps: 0.90}
    - {up: 20, eps: 0.80}
  resources: {mem_mb: 1000, runtime: 30}
continuum_1d:
  # Long enough that every particle path fitted for τ_R starts inside the domain (ξ ≤ u_p t_end).
  length: 130
  dx: 0.078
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
inelastic_1d:
  eta_elastic: 0.5
  t_end: 6
  cases:
    - {up: 20, eps: 0.95}
analysis:
  sound_speed: eos
  xi_paths: {start: 4, stop: 100, step: 8}   # particle paths drawn on the x-t maps, ξ = x(t=0)
  relaxation_paths: 24          # particle paths fitted for τ_R, spread over the ξ that cross the front
  characteristic_interval: 0.25
  instability_bands: [[0.0, 1.5], [1.5, 3.0], [3.0, 5.0], [0.0, 5.0]]   # [0, 5): the growth test of SPEC section 8
  instability_threshold: 2.0  # onset level: the MD power ratio (at least its no-structure 99.9 % quantile for the member count: 7.1 for 4 members, 1.55 for 25) or the continuum RMS growth

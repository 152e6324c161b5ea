# The paper's parameters (SPEC sections 1, 3, 4 and 6). Every number here reaches the engines as a flag.
description: "paper scale: N = 30,000 disks and 25 members per case; continuum at the paper's resolution"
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
  # SPEC section 9: a short domain fed by the inflow (the front stays within 8 λ1 of the piston to
  # t = 6), pressure-balanced (entropy) seeds, and the finest grid of the resolution study that fits
  # the profile's budget (0.039 λ1 would add about 6 minutes on 2 cores; 0.086 adds about half a minute).
  length: 20
  height: 17.2
  dx: 0.086
  t_end: 6
  dt_out: 0.05
  perturb: 0.10
  perturb_cell: 0.5
  perturb_mode: entropy
  threads: 2
  seed: 1
  snapshots: [0.3, 1.5, 2.7, 3.9]
  cases:
    - {up: 20, eps: 0.95}
    - {up: 10, eps: 0.95}
  # SPEC section 10: the main case also with the Navier-Stokes model on the same grid and seed (cont2d_ns).
  navier_stokes_cases:
    - {up: 20, eps: 0.95}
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
  # The gate of the 2D continuum in the instability claims (SPEC section 9): the resolution profile's verdict.
  continuum_convergence: results/resolution/resolution/convergence.json
  instability_threshold: 2.0  # onset level: the MD power ratio (at least its no-structure 99.9 % quantile for the member count: 7.1 for 4 members, 1.55 for 25) or the continuum RMS growth

# The paper profile with SPEC section 8's run lengths and a confirmation ensemble (fresh seeds), for the
# claims that need the developed stage (tau_plateau, the constant late speed) and for the confirmation
# verdicts. Run length: the shock must not reach the far wall, t_end = (L_x - x_s,max - 5)/u_p with
# L_x = 173.886 and x_s,max about 8 at u_p = 20, 10.5 at 15, 15 at 10 (SPEC section 8), rounded down to
# the output grid. The runs to t = 6 are the paper profile's (the same seeds: the dynamics do not depend
# on t_end); figures keep the paper's t <= 6 window and stability is judged over t <= 6.
description: "extended: the paper's cases run until the shock nears the far wall, plus a confirmation ensemble"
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
  confirmation_seed_base: confirmation-1
  cases: &cases
    - {up: 20, eps: 0.95, t_end: 8.0}
    - {up: 15, eps: 0.95, t_end: 10.55}
    - {up: 10, eps: 0.95, t_end: 15.35}
    - {up: 20, eps: 0.90, t_end: 8.0}
    - {up: 20, eps: 0.80, t_end: 8.0}
  resources: {mem_mb: 3000, runtime: 120}
continuum_1d:
  # Long enough that every particle path fitted for τ_R starts inside the domain (ξ ≤ u_p t_end).
  length: 170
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
  instability_threshold: 2.0  # onset level: the MD power ratio (at least its no-structure 99.9 % quantile for the member count: 7.1 for 4 members, 1.55 for 25) or the continuum RMS growth

# JSON schema of the merged configuration (workflow/config/default.yaml, then the profile's file, then
# --config), checked by workflow/rules/common.smk before any rule is defined. Every level sets
# additionalProperties: false, so that a misspelt key (md={nn: 100}) is an error, not silently ignored.
# Ranges follow the engines' own flag checks (engines/md/main.cpp, engines/continuum/main.cpp); what
# several keys allow together (t_end and dt_out, snapshots and t_end, the MD box) is analysis/config.py's.
# Draft 4 on purpose: its "integer" rejects 2.0 (later drafts accept it, and range(2.0) then fails);
# its exclusiveMinimum/exclusiveMaximum are booleans that make minimum/maximum strict.
$schema: "http://json-schema.org/draft-04/schema#"
description: configuration of the granular shock-instability workflow
type: object
additionalProperties: false
required: [profile, results, gas, md, continuum_1d, continuum_2d, inelastic_1d, analysis]

definitions:
  positive:
    type: number
    minimum: 0
    exclusiveMinimum: true
  non_negative:
    type: number
    minimum: 0
  count:
    type: integer
    minimum: 1
  times:
    description: output times in (0, t_end] (checked against t_end by analysis/config.py), sorted and each kept once before a job sees them
    type: array
    minItems: 1
    items: {$ref: "#/definitions/positive"}
  case:
    description: one case, piston speed up (u_rms1) and restitution eps
    type: object
    additionalProperties: false
    required: [up, eps]
    properties:
      up:
        description: piston speed in u_rms1
        type: number
        minimum: 0
        exclusiveMinimum: true
      eps:
        description: coefficient of restitution, 0 < eps <= 1
        type: number
        minimum: 0
        exclusiveMinimum: true
        maximum: 1
      t_end:
        description: this case's end time, in place of its section's (SPEC section 8's run-length rule)
        $ref: "#/definitions/positive"
  cases:
    type: array
    minItems: 1
    items: {$ref: "#/definitions/case"}

properties:
  profile:
    description: name of a file of workflow/config/profiles/ (checked against that directory first)
    type: string
    minLength: 1
  results:
    description: outputs go to <results>/<profile>/
    type: string
    minLength: 1
  description:
    description: one line saying what the profile is for
    type: string

  targets:
    description: "what `snakemake` with no target builds: paper (figures 1-9 and S1, claims, summary, manuscript) and/or map (the instability map of SPEC section 11: map.nc, map.md, figure 10, map_claims)"
    type: array
    minItems: 1
    uniqueItems: true
    items: {enum: [paper, map]}

  gas:
    type: object
    additionalProperties: false
    required: [eta, ustar]
    properties:
      eta:
        description: initial packing fraction, 0 < eta <= 0.53 (the MD set-up's random sequential addition jams near 0.547)
        type: number
        minimum: 0
        exclusiveMinimum: true
        maximum: 0.53
      ustar:
        description: impact-speed threshold u* in u_rms1 (0 = purely inelastic)
        $ref: "#/definitions/non_negative"

  md:
    description: event-driven MD (engines/md), one job per case and member
    type: object
    additionalProperties: false
    required: [n, ly, t_therm, t_end, dt_out, dx, walls, snapshots, members, cases, resources]
    properties:
      n:
        description: number of disks (at most 2^29)
        type: integer
        minimum: 1
        maximum: 536870912
      ly: {description: box height in lambda1, $ref: "#/definitions/positive"}
      t_therm: {description: elastic thermalisation time before the piston starts, $ref: "#/definitions/non_negative"}
      t_end: {description: end time (piston started at t = 0), $ref: "#/definitions/positive"}
      dt_out: {description: output interval, $ref: "#/definitions/positive"}
      dx: {description: strip width and 2D bin side in lambda1, $ref: "#/definitions/positive"}
      walls:
        description: top and bottom boundaries
        enum: [reflective, periodic]
      snapshots: {$ref: "#/definitions/times"}
      members: {description: ensemble members per case, $ref: "#/definitions/count"}
      confirmation_seed_base:
        description: "seed base of the confirmation ensemble (the same cases and member count, fresh seeds, SPEC section 8); null: none"
        type: [string, "null"]
        minLength: 1
      cases: {$ref: "#/definitions/cases"}
      resources:
        description: Snakemake resources of one member's job
        type: object
        additionalProperties: false
        required: [mem_mb, runtime]
        properties:
          mem_mb: {description: memory in MB, $ref: "#/definitions/count"}
          runtime: {description: wall time in minutes, $ref: "#/definitions/count"}

  continuum_1d:
    description: 1D continuum runs (engines/continuum), one per case
    type: object
    additionalProperties: false
    required: [length, dx, t_end, dt_out, cases]
    properties:
      length: {description: domain length in lambda1, $ref: "#/definitions/positive"}
      dx: {description: cell size in lambda1, $ref: "#/definitions/positive"}
      t_end: {$ref: "#/definitions/positive"}
      dt_out: {$ref: "#/definitions/positive"}
      cases: {$ref: "#/definitions/cases"}

  continuum_2d:
    description: 2D continuum runs with density perturbations, one per case
    type: object
    additionalProperties: false
    required: [length, height, dx, t_end, dt_out, perturb, perturb_cell, seed, snapshots, cases]
    properties:
      length: {description: domain length in lambda1, $ref: "#/definitions/positive"}
      height: {description: domain height in lambda1, $ref: "#/definitions/positive"}
      dx: {description: cell size in lambda1, $ref: "#/definitions/positive"}
      t_end: {$ref: "#/definitions/positive"}
      dt_out: {$ref: "#/definitions/positive"}
      perturb:
        description: standard deviation of the density perturbations (1 - 3 perturb must stay > 0)
        type: number
        minimum: 0
        maximum: 0.3333333333333333
        exclusiveMaximum: true
      perturb_cell: {description: side of the perturbation cells in lambda1, $ref: "#/definitions/positive"}
      perturb_mode:
        description: "SPEC section 9: entropy (pressure-balanced, the engine's default) or density (at fixed T)"
        enum: [entropy, density]
      threads: {description: OpenMP threads of each 2D run (the job's threads; at most the workflow's cores), $ref: "#/definitions/count"}
      seed: {description: seed of the perturbations, type: integer, minimum: 0}
      snapshots: {$ref: "#/definitions/times"}
      cases: {$ref: "#/definitions/cases"}
      navier_stokes_cases:
        description: "SPEC section 10: cases of continuum_2d.cases also run with the Navier-Stokes model (cont2d_ns)"
        $ref: "#/definitions/cases"

  resolution:
    description: "the resolution and solver study of the 2D continuum (SPEC section 9; analysis/resolution.py): grids, solvers and seeds"
    type: object
    additionalProperties: false
    required: [length, height, dt_out, perturb, perturb_cell, perturb_mode, snapshots, threads, grids, solvers,
               solver_grids, solver_up, seeds, seed_grids, cases]
    properties:
      only:
        description: the profile's targets are the study's products alone (its other sections are not run)
        type: boolean
      length: {description: domain length in lambda1, $ref: "#/definitions/positive"}
      height: {description: domain height in lambda1, $ref: "#/definitions/positive"}
      dt_out: {$ref: "#/definitions/positive"}
      perturb:
        type: number
        minimum: 0
        maximum: 0.3333333333333333
        exclusiveMaximum: true
      perturb_cell: {$ref: "#/definitions/positive"}
      perturb_mode: {enum: [entropy, density]}
      snapshots: {$ref: "#/definitions/times"}
      threads: {$ref: "#/definitions/count"}
      grids:
        description: cell sizes in lambda1 (at least two)
        type: array
        minItems: 2
        items: {$ref: "#/definitions/positive"}
      solvers:
        description: Riemann solvers, the default first; the others run at the finest solver_grids grids for up = solver_up
        type: array
        minItems: 1
        items: {enum: [hybrid, hllc, hlle]}
      solver_grids: {$ref: "#/definitions/count"}
      solver_up: {$ref: "#/definitions/positive"}
      seeds:
        description: perturbation seeds at the finest seed_grids grids (the first one on the others)
        type: array
        minItems: 1
        items: {type: integer, minimum: 0}
      seed_grids: {$ref: "#/definitions/count"}
      cases:
        description: the cases, each with its t_end
        type: array
        minItems: 1
        items:
          type: object
          additionalProperties: false
          required: [up, eps, t_end]
          properties:
            up: {$ref: "#/definitions/positive"}
            eps: {type: number, minimum: 0, exclusiveMinimum: true, maximum: 1}
            t_end: {$ref: "#/definitions/positive"}

  inelastic_1d:
    description: the purely inelastic 1D comparison of figure 1 (u* = 0)
    type: object
    additionalProperties: false
    required: [eta_elastic, t_end, cases]
    properties:
      eta_elastic:
        description: no cooling above this packing fraction, 0 <= eta_elastic < 0.9069 (0 = off)
        type: number
        minimum: 0
        maximum: 0.9069
        exclusiveMaximum: true
      t_end: {$ref: "#/definitions/positive"}
      cases: {$ref: "#/definitions/cases"}

  analysis:
    type: object
    additionalProperties: false
    required: [sound_speed, xi_paths, relaxation_paths, characteristic_interval, instability_bands,
               instability_threshold]
    properties:
      sound_speed:
        description: eos (SPEC section 2) or paper (the printed formula)
        enum: [eos, paper]
      xi_paths:
        description: particle paths drawn on the x-t maps, xi = x(t=0) from start to stop by step
        type: object
        additionalProperties: false
        required: [start, stop, step]
        properties:
          start: {type: integer, minimum: 0}
          stop: {type: integer, minimum: 0}
          step: {$ref: "#/definitions/count"}
      relaxation_paths: {description: particle paths fitted for tau_R, $ref: "#/definitions/count"}
      characteristic_interval: {description: time between the C+ and C- characteristics drawn, $ref: "#/definitions/positive"}
      instability_bands:
        description: bands [lo, hi) of distance from the piston in lambda1
        type: array
        minItems: 1
        items:
          type: array
          minItems: 2
          maxItems: 2
          items: {$ref: "#/definitions/non_negative"}
      continuum_convergence:
        description: "the resolution study's convergence.json (a path in the repository) that gates the 2D continuum in the instability claims (SPEC section 9); used if it exists"
        type: string
      superseded_by:
        description: "claims this profile cannot decide and the profile whose claims supersede them (SPEC section 12)"
        type: object
        additionalProperties: false
        required: [profile, claims, reason]
        properties:
          profile: {type: string, minLength: 1}
          claims: {type: array, minItems: 1, uniqueItems: true, items: {type: string}}
          reason: {type: string, minLength: 1}
      instability_threshold: {description: "onset level of the power ratio (MD: at least the no-structure 99.9 % quantile for the member count) or of the RMS growth (continuum)", $ref: "#/definitions/positive"}

  map:
    description: "the instability map (SPEC section 11): MD ensembles on a grid of u_p/u* and eps, and wide strips"
    type: object
    additionalProperties: false
    required: [n, ly, t_therm, dt_out, dx, walls, snapshots, members, ratios, front_reach, eps, t_end_cap,
               stability_until, long_band, common_delay, wide, resources]
    properties:
      n: {description: number of disks of the grid's runs, type: integer, minimum: 1, maximum: 536870912}
      ly: {description: strip height in lambda1 of the grid's runs, $ref: "#/definitions/positive"}
      t_therm: {$ref: "#/definitions/non_negative"}
      dt_out: {$ref: "#/definitions/positive"}
      dx: {description: strip width and 2D bin side in lambda1, $ref: "#/definitions/positive"}
      walls: {enum: [reflective, periodic]}
      snapshots: {$ref: "#/definitions/times"}
      members: {description: ensemble members per map case, $ref: "#/definitions/count"}
      ratios:
        description: the grid's u_p/u* values
        type: array
        minItems: 1
        uniqueItems: true
        items: {$ref: "#/definitions/positive"}
      front_reach:
        description: "per ratio, the largest front distance from the piston x_s,max (lambda1) in the run-length rule t_end = (L_x - x_s,max - 5)/u_p (SPEC section 8); as long as ratios"
        type: array
        minItems: 1
        items: {$ref: "#/definitions/non_negative"}
      eps:
        description: the grid's restitution coefficients
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, minimum: 0, exclusiveMinimum: true, maximum: 1}
      t_end_cap: {description: no map run longer than this, $ref: "#/definitions/positive"}
      stability_until: {description: "stability judged over t <= min(this, t_end)", $ref: "#/definitions/positive"}
      long_band:
        description: "the long transverse modes by wavelength, [lo, hi] lambda1"
        type: array
        minItems: 2
        maxItems: 2
        items: {$ref: "#/definitions/positive"}
      common_delay: {description: "the dominant wavelength is read at t = t_onset + this (lambda1/u_rms1)", $ref: "#/definitions/non_negative"}
      wide:
        description: "wide strips: cases of the grid rerun at another height and N (the same L_x)"
        type: object
        additionalProperties: false
        required: [n, ly, cases]
        properties:
          n: {type: integer, minimum: 1, maximum: 536870912}
          ly: {$ref: "#/definitions/positive"}
          cases:
            type: array
            items:
              type: object
              additionalProperties: false
              required: [ratio, eps]
              properties:
                ratio: {$ref: "#/definitions/positive"}
                eps: {type: number, minimum: 0, exclusiveMinimum: true, maximum: 1}
      resources:
        type: object
        additionalProperties: false
        required: [mem_mb, runtime]
        properties:
          mem_mb: {$ref: "#/definitions/count"}
          runtime: {$ref: "#/definitions/count"}

# Continuum model (SPEC section 4): 1D for every case (cont1d), 2D with perturbations (cont2d), and
# the purely inelastic 1D comparison of figure 1 (inelastic1d, u* = 0); the Navier-Stokes model of
# SPEC section 10 on the 1D grid for every 1D case (cont1d_ns) and on the 2D grid for the 2D cases of
# continuum_2d.navier_stokes_cases (cont2d_ns).
C1, C2, CI = config["continuum_1d"], config["continuum_2d"], config["inelastic_1d"]
CONTINUUM_CASES = {"cont1d": CONT1D_CASES, "cont2d": CONT2D_CASES, "inelastic1d": INELASTIC_CASES,
                   "cont1d_ns": CONT1D_CASES, "cont2d_ns": CONT2D_NS_CASES}


def continuum_flags(wc):
    case = CONTINUUM_CASES[wc.model][wc.case]
    values = {"eta": config["gas"]["eta"], "eps": case["eps"], "up": case["up"], "ustar": config["gas"]["ustar"],
              "length": C1["length"], "dx": C1["dx"], "t_end": C1["t_end"], "dt_out": C1["dt_out"], "dim": 1,
              "timing": "off"}  # (wall-clock times go to the job's benchmark file: the run's bytes stay its own)
    if wc.model in ("cont2d", "cont2d_ns"):
        values.update({k: C2[k] for k in ("length", "height", "dx", "t_end", "dt_out", "perturb", "perturb_cell",
                                          "seed", "snapshots")}, dim=2, perturb_mode=C2.get("perturb_mode", "entropy"))
    if wc.model in ("cont1d_ns", "cont2d_ns"):
        values.update(model="navier-stokes")
    if wc.model == "inelastic1d":
        values.update(ustar=0, eta_elastic=CI["eta_elastic"], t_end=CI["t_end"])
    values["t_end"] = case.get("t_end", values["t_end"])
    return flags(values)


rule continuum:
    input:
        engine="build/bin/granular-continuum",
    output:
        f"{R}/runs/{{model}}/{{case}}.h5",
    wildcard_constraints:
        model="cont1d|cont2d|inelastic1d|cont1d_ns|cont2d_ns",
    params:
        flags=continuum_flags,
    log:
        f"{R}/logs/{{model}}/{{case}}.log",
    benchmark:
        f"{R}/benchmarks/{{model}}/{{case}}.tsv"
    threads: lambda wc: C2.get("threads", 1) if wc.model in ("cont2d", "cont2d_ns") else 1
    shell:
        "rm -f {output:q}.tmp-*; {input.engine:q} {params.flags} --threads {threads} --out {output:q} 2> {log:q}"

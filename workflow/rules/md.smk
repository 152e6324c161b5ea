# Discrete model: one job per ensemble member (SPEC section 3), seeds from member_seed(); the
# ensembles (main, and confirmation where configured) are ENSEMBLES of common.smk.
MD = config["md"]


def md_flags(wc):
    case = MD_CASES[wc.case]
    return flags({
        "n": MD["n"], "eta": config["gas"]["eta"], "ly": MD["ly"], "eps": case["eps"],
        "ustar": config["gas"]["ustar"], "up": case["up"], "t_therm": MD["t_therm"],
        "t_end": case.get("t_end", MD["t_end"]), "dt_out": MD["dt_out"], "dx": MD["dx"],
        "snapshots": MD["snapshots"], "walls": MD["walls"],
        "seed": member_seed(wc.case, int(wc.member), wc.ensemble),
        "timing": "off",  # (wall-clock times go to the job's benchmark file: the run's bytes stay its own)
    })


rule md_member:
    input:
        engine="build/bin/granular-md",
    output:
        f"{R}/runs/{{ensemble}}/{{case}}/member{{member}}.h5",
    params:
        flags=md_flags,
    log:
        f"{R}/logs/{{ensemble}}/{{case}}/member{{member}}.log",
    benchmark:
        f"{R}/benchmarks/{{ensemble}}/{{case}}/member{{member}}.tsv"
    threads: 1
    resources:
        mem_mb=MD["resources"]["mem_mb"],
        runtime=MD["resources"]["runtime"],
    shell:
        "rm -f {output:q}.tmp-*; {input.engine:q} {params.flags} --out {output:q} 2> {log:q}"

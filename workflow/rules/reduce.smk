# Reduction: MD members summed into one file per case; continuum runs renamed to the same variables.
BANDS = config["analysis"]["instability_bands"]


def reduce_inputs(wc):
    if wc.model in ENSEMBLES:
        return expand(f"{R}/runs/{wc.model}/{wc.case}/member{{m}}.h5", m=MEMBERS)
    if wc.model in MAP_CASES:  # (the instability map's ensembles, rules/map.smk)
        return map_member_files(wc.model, wc.case)
    return [f"{R}/runs/{wc.model}/{wc.case}.h5"]


rule reduce:
    input:
        runs=reduce_inputs,
        code=analysis_code("ensemble", "instability", "closures"),
    output:
        f"{R}/reduced/{{model}}_{{case}}.nc",
    wildcard_constraints:
        model="|".join([*ENSEMBLES, *MAP_CASES, "cont1d", "cont2d", "inelastic1d", "cont1d_ns", "cont2d_ns"]),
    params:
        bands=BANDS,
        threshold=config["analysis"]["instability_threshold"],
        seeds=lambda wc: ([member_seed(wc.case, m, wc.model) for m in MEMBERS] if wc.model in ENSEMBLES else
                          map_seeds(wc.model, wc.case) if wc.model in MAP_CASES else []),
    log:
        f"{R}/logs/reduce/{{model}}_{{case}}.log",
    resources:
        mem_mb=4000,
    script:
        "../scripts/reduce.py"

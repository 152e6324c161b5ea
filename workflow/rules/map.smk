# The instability map (SPEC section 11): MD ensembles on the grid u_p/u* x eps (md_map) and the wide strips
# (md_wide), one job per member as for the paper's ensembles; each case reduced and diagnosed by the rules of
# reduce.smk and analyse.smk; then the map's own measure per case (analysis.instability_map), one map.nc and
# map.md, the map's claims (analysis.claims MAP_CLAIMS) and figure 10 (analysis/figure_registry.py).
# (MAP_CASES: common.smk, from analysis.config.map_cases)
MAP = config.get("map") or {}
MAP_MEMBERS = list(range(MAP.get("members", 0)))
MAP_RESOURCES = MAP.get("resources", {"mem_mb": 1000, "runtime": 10})  # (without a map section no member runs)
MAP_CODE = analysis_code("instability_map", "diagnostics", "products")


def map_seeds(mapset, case):
    """The seeds of one map case's members: member_seed with the ensemble's own base (map/md, map-wide/md)."""
    base = {"md_map": "map/md", "md_wide": "map-wide/md"}[mapset]
    return [configuration.member_seed(case, m, base) for m in MAP_MEMBERS]


def map_member_files(mapset, case):
    return [f"{R}/runs/{mapset}/{case}/member{m}.h5" for m in MAP_MEMBERS]


def map_member_flags(wc):
    case = MAP_CASES[wc.mapset][wc.case]
    return flags({
        "n": case["n"], "eta": config["gas"]["eta"], "ly": case["ly"], "eps": case["eps"],
        "ustar": config["gas"]["ustar"], "up": case["up"], "t_therm": MAP["t_therm"], "t_end": case["t_end"],
        "dt_out": MAP["dt_out"], "dx": MAP["dx"], "snapshots": MAP["snapshots"], "walls": MAP["walls"],
        "seed": map_seeds(wc.mapset, wc.case)[int(wc.member)],
        "timing": "off",  # (wall-clock times go to the job's benchmark file)
    })


def map_names(mapset):
    return [f"{mapset}_{c}" for c in MAP_CASES.get(mapset, {})]


def map_targets():
    return [f"{R}/{name}" for name in ("map.nc", "map.md", "map_claims.json", "map_claims.md")] + [
        f"{R}/figures/{f.name}.{ext}" for f in figure_registry.FIGURES if f.targets == "map"
        for ext in ("png", "pdf", "nc")]


def map_products():
    """Every product of the map (for the manifest), none without a map target."""
    if "map" not in TARGETS:
        return []
    names = map_names("md_map") + map_names("md_wide")
    return map_targets() + [f"{R}/{d}/{n}.{ext}" for n in names for d, ext in
                            (("reduced", "nc"), ("analysis", "json"), ("analysis", "nc"), ("analysis/map", "json"),
                             ("analysis/map", "nc"))]


def map_runs():
    if "map" not in TARGETS:
        return []
    return [f for mapset in MAP_CASES for case in MAP_CASES[mapset] for f in map_member_files(mapset, case)]


# (on a cluster: the members are the batch jobs; the table is light)
localrules: map_table


rule map_member:
    input:
        engine="build/bin/granular-md",
    output:
        f"{R}/runs/{{mapset}}/{{case}}/member{{member}}.h5",
    wildcard_constraints:
        mapset="md_map|md_wide",
    params:
        flags=map_member_flags,
    log:
        f"{R}/logs/{{mapset}}/{{case}}/member{{member}}.log",
    benchmark:
        f"{R}/benchmarks/{{mapset}}/{{case}}/member{{member}}.tsv"
    threads: 1
    resources:
        mem_mb=MAP_RESOURCES["mem_mb"],
        runtime=MAP_RESOURCES["runtime"],
    shell:
        "rm -f {output:q}.tmp-*; {input.engine:q} {params.flags} --out {output:q} 2> {log:q}"


rule map_case:
    input:
        runs=lambda wc: map_member_files(wc.mapset, wc.case),
        diagnostics=[f"{R}/analysis/{{mapset}}_{{case}}.json", f"{R}/analysis/{{mapset}}_{{case}}.nc"],
        code=MAP_CODE,
    output:
        json=f"{R}/analysis/map/{{mapset}}_{{case}}.json",
        nc=f"{R}/analysis/map/{{mapset}}_{{case}}.nc",
    wildcard_constraints:
        mapset="md_map|md_wide",
    params:
        case=lambda wc: MAP_CASES[wc.mapset][wc.case],
        long_band=MAP.get("long_band"),
        stability_until=MAP.get("stability_until"),
        common_delay=MAP.get("common_delay"),
        threshold=config["analysis"]["instability_threshold"],
        bands=config["analysis"]["instability_bands"],
    log:
        f"{R}/logs/map/{{mapset}}_{{case}}.log",
    resources:
        mem_mb=4000,
    script:
        "../scripts/map_case.py"


rule map_table:
    input:
        cases=[f"{R}/analysis/map/{n}.{ext}" for n in map_names("md_map") + map_names("md_wide") for ext in ("json", "nc")],
        diagnostics=[f"{R}/analysis/{n}.{ext}" for n in map_names("md_map") + map_names("md_wide")
                     for ext in ("json", "nc")],
        code=analysis_code("instability_map", "claims", "products"),
    output:
        nc=f"{R}/map.nc",
        md=f"{R}/map.md",
        claims=f"{R}/map_claims.json",
        claims_md=f"{R}/map_claims.md",
    log:
        f"{R}/logs/map/map.log",
    script:
        "../scripts/map_table.py"

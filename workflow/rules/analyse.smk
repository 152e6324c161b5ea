# Analyses per case: shock front, structure, particle paths and τ_R fits, instability onset
# (analysis.diagnostics), and the characteristic families P, C+, C- for the x-t figures.
AN = config["analysis"]
DIAGNOSE_CODE = analysis_code("diagnostics", "shock", "structure", "characteristics", "relaxation", "instability",
                              "closures", "products")


def xi_paths():
    r = AN["xi_paths"]
    return [float(x) for x in range(int(r["start"]), int(r["stop"]) + 1, int(r["step"]))]


rule diagnose:
    input:
        reduced=f"{R}/reduced/{{model}}_{{case}}.nc",
        code=DIAGNOSE_CODE,
    output:
        json=f"{R}/analysis/{{model}}_{{case}}.json",
        nc=f"{R}/analysis/{{model}}_{{case}}.nc",
    wildcard_constraints:
        model="|".join([*ENSEMBLES, *MAP_CASES, "cont1d", "cont2d", "inelastic1d", "cont1d_ns", "cont2d_ns"]),
    params:
        sound_speed=AN["sound_speed"],
        n_paths=AN["relaxation_paths"],
        front="temperature",
    log:
        f"{R}/logs/diagnose/{{model}}_{{case}}.log",
    script:
        "../scripts/diagnose.py"


# The same diagnostics read off the density criterion's front: the claims' sensitivity check (SPEC 5).
use rule diagnose as diagnose_density_front with:
    output:
        json=f"{R}/analysis/density_front/{{model}}_{{case}}.json",
        nc=f"{R}/analysis/density_front/{{model}}_{{case}}.nc",
    params:
        sound_speed=AN["sound_speed"],
        n_paths=AN["relaxation_paths"],
        front="density",
    log:
        f"{R}/logs/diagnose/density_front/{{model}}_{{case}}.log",


rule characteristics:
    input:
        reduced=f"{R}/reduced/{{model}}_{{case}}.nc",
        diagnostics=f"{R}/analysis/{{model}}_{{case}}.nc",
        code=DIAGNOSE_CODE,
    output:
        f"{R}/analysis/{{model}}_{{case}}_characteristics_{{sound_speed}}.nc",
    wildcard_constraints:
        model="md|cont1d|cont2d|inelastic1d|cont1d_ns",
        sound_speed="eos|paper",
    params:
        xi=xi_paths(),
        interval=AN["characteristic_interval"],
    log:
        f"{R}/logs/characteristics/{{model}}_{{case}}_{{sound_speed}}.log",
    script:
        "../scripts/characteristics.py"

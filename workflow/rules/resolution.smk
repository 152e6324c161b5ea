# The resolution and solver study of the 2D continuum (SPEC section 9): the runs of
# analysis.resolution.run_plan (grids x solvers x seeds per case), one study file with every run's
# measures, and the convergence verdict of the 2D continuum's onset (read by the claims). Figure S2 is
# drawn from the study file through the figure registry. Only where the profile has a `resolution`
# section (profiles/resolution.yaml; ci on tiny grids).
from analysis import resolution as resolution_study

RS = config.get("resolution")
RESOLUTION_PLAN = resolution_study.run_plan(RS) if RS else []
RESOLUTION_RUNS = {r["name"]: r for r in RESOLUTION_PLAN}
# The study's products (figure S2 reads the first two; the claims the convergence verdict).
RESOLUTION_PRODUCTS = [f"{R}/resolution/{name}" for name in ("study.nc", "convergence.json", "convergence.md")]


def resolution_flags(wc):
    r = RESOLUTION_RUNS[wc.run]
    case = next(c for c in RS["cases"] if resolution_study.run_name(c, r["dx"], r["solver"], r["seed"]) == wc.run)
    values = {"dim": 2, "eta": config["gas"]["eta"], "ustar": config["gas"]["ustar"], "eps": r["eps"], "up": r["up"],
              "length": RS["length"], "height": RS["height"], "dx": r["dx"], "t_end": case["t_end"],
              "dt_out": RS["dt_out"], "perturb": RS["perturb"], "perturb_cell": RS["perturb_cell"],
              "perturb_mode": RS["perturb_mode"], "seed": r["seed"], "riemann": r["solver"],
              "snapshots": [t for t in RS["snapshots"] if t <= case["t_end"]], "timing": "off"}
    return flags(values)


if RS:

    rule resolution_run:
        input:
            engine="build/bin/granular-continuum",
        output:
            f"{R}/runs/res2d/{{run}}.h5",
        wildcard_constraints:
            run="|".join(RESOLUTION_RUNS),
        params:
            flags=resolution_flags,
        log:
            f"{R}/logs/res2d/{{run}}.log",
        benchmark:
            f"{R}/benchmarks/res2d/{{run}}.tsv"
        threads: RS["threads"]
        shell:
            "rm -f {output:q}.tmp-*; {input.engine:q} {params.flags} --threads {threads} --out {output:q} 2> {log:q}"

    rule resolution_summary:
        input:
            runs=[f"{R}/runs/res2d/{r['name']}.h5" for r in RESOLUTION_PLAN],
            benchmarks=[f"{R}/benchmarks/res2d/{r['name']}.tsv" for r in RESOLUTION_PLAN],
            code=analysis_code("resolution", "instability"),
        output:
            study=RESOLUTION_PRODUCTS[0],
            json=RESOLUTION_PRODUCTS[1],
            md=RESOLUTION_PRODUCTS[2],
        params:
            plan=RESOLUTION_PLAN,
            bands=config["analysis"]["instability_bands"],
            threshold=config["analysis"]["instability_threshold"],
            default_solver=RS["solvers"][0],
            grids=RS["grids"],
        log:
            f"{R}/logs/resolution/summary.log",
        script:
            "../scripts/resolution.py"

# Figures of SPEC section 6 (PNG + PDF + the data behind each, .nc), at screen size in figures/ and at the
# paper's layout in manuscript/figures/. Each figure (name, inputs, draw call, caption) is declared once in
# analysis/figure_registry.py; its inputs are built here from the cases read off the config: the paper's main
# case (u_p = 20, ε = 0.95), the ε = 0.95 cases by u_p (figures 5, 6), the u_p = 20 cases by ε (figure 7).
# (MAIN, UP_SERIES, EPS_SERIES: common.smk, whose checks need them)
from analysis import figure_registry

FIGURE_CODE = analysis_code("figure_registry", "products", "ensemble")


def diag(name):
    return [f"{R}/analysis/{name}.json", f"{R}/analysis/{name}.nc"]


def reduced(name):
    return f"{R}/reduced/{name}.nc"


def families(name, kind="eos"):
    return f"{R}/analysis/{name}_characteristics_{kind}.nc"


def run(path):
    return f"{R}/runs/{path}"


# Figure S2's inputs: the resolution study (rules/resolution.smk) and the runs it shows, the default
# solver's first seed on every grid of the first case, then the other solvers' on the finest grid.
STUDY_RUNS = [r for r in RESOLUTION_PLAN if r["case"] == RESOLUTION_PLAN[0]["case"] and r["seed"] == RS["seeds"][0] and
              (r["solver"] == RS["solvers"][0] or r["dx"] == min(RS["grids"]))] if RS else []
FIGURE_CASES = figure_registry.Cases(main=MAIN, up_series=UP_SERIES, eps_series=EPS_SERIES, md_cases=list(MD_CASES),
                                     cont2d_cases=list(CONT2D_CASES), diag=diag, reduced=reduced, families=families,
                                     run=run, study=tuple(RESOLUTION_PRODUCTS[:2]) if RS else (),
                                     study_runs=tuple(run(f"res2d/{r['name']}.h5") for r in STUDY_RUNS),
                                     map_table=lambda: f"{R}/map.nc")
# The figures of the profile's targets (analysis.config.targets: paper, map) that have inputs in it (a figure
# without inputs in this profile, as S2 without a resolution study, is not drawn).
FIGURE_INPUTS = {f.name: ins for f in figure_registry.FIGURES if f.targets in TARGETS and (ins := f.inputs(FIGURE_CASES))}
PAPER_FIGURES = [f.name for f in figure_registry.FIGURES if f.targets == "paper" and f.name in FIGURE_INPUTS]


def all_figures():
    """The paper target's figures (the map's are map_targets', rules/map.smk)."""
    return [f"{R}/figures/{name}.{ext}" for name in PAPER_FIGURES for ext in ("png", "pdf", "nc")]


def figure_inputs(wc):
    return {**FIGURE_INPUTS[wc.figure], "code": FIGURE_CODE}


rule figure:
    input:
        unpack(figure_inputs),
    output:
        png=report(f"{R}/figures/{{figure}}.png", category="Figures", caption="../report/figure.rst"),
        pdf=f"{R}/figures/{{figure}}.pdf",
        data=f"{R}/figures/{{figure}}.nc",
    wildcard_constraints:
        figure="|".join(FIGURE_INPUTS),
    params:
        style="screen",
        ly=config["md"]["ly"],
    log:
        f"{R}/logs/figures/{{figure}}.log",
    script:
        "../scripts/figure.py"


rule manuscript_figure:
    input:
        unpack(figure_inputs),
    output:
        pdf=f"{R}/manuscript/figures/{{figure}}.pdf",
    wildcard_constraints:
        figure="|".join(FIGURE_INPUTS),
    params:
        style="manuscript",
        ly=config["md"]["ly"],
    log:
        f"{R}/logs/manuscript/{{figure}}.log",
    script:
        "../scripts/figure.py"

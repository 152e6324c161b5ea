# Figures of SPEC section 6 (PNG + PDF + the data behind each, .nc), at screen size in figures/ and at the
# paper's layout in manuscript/figures/. Cases are read off the config: the paper's main case
# (u_p = 20, ε = 0.95), the ε = 0.95 cases by u_p (figures 5, 6), the u_p = 20 cases by ε (figure 7).
# (MAIN, UP_SERIES, EPS_SERIES: common.smk, whose checks need them)
FIGURE_CODE = analysis_code("figures", "products", "ensemble", "characteristics")


def diag(name):
    return [f"{R}/analysis/{name}.json", f"{R}/analysis/{name}.nc"]


def reduced(name):
    return f"{R}/reduced/{name}.nc"


def families(name, kind="eos"):
    return f"{R}/analysis/{name}_characteristics_{kind}.nc"


FIGURE_INPUTS = {
    "fig1_developed_structures": lambda: dict(
        reduced=[reduced(f"inelastic1d_{MAIN}"), reduced(f"cont1d_{MAIN}")],
        diagnostics=diag(f"inelastic1d_{MAIN}") + diag(f"cont1d_{MAIN}")),
    "fig2_xt_temperature": lambda: dict(
        reduced=[reduced(f"md_{MAIN}"), reduced(f"cont1d_{MAIN}")],
        diagnostics=diag(f"md_{MAIN}") + diag(f"cont1d_{MAIN}"),
        families=[families(f"md_{MAIN}"), families(f"cont1d_{MAIN}")]),
    "fig3_xt_density_pressure": lambda: dict(
        reduced=[reduced(f"md_{MAIN}")], diagnostics=diag(f"md_{MAIN}"), families=[families(f"md_{MAIN}")]),
    "fig4_morphology": lambda: dict(
        runs=[f"{R}/runs/md/{MAIN}/member0.h5", f"{R}/runs/cont2d/{MAIN}.h5"]),
    "fig5_xt_up_ratio": lambda: dict(
        reduced=[reduced(f"md_{c}") for c in UP_SERIES], diagnostics=sum((diag(f"md_{c}") for c in UP_SERIES), []),
        families=[families(f"md_{c}") for c in UP_SERIES]),
    "fig6_relaxation_up_ratio": lambda: dict(
        diagnostics=sum((diag(f"{m}_{c}") for m in ("md", "cont1d") for c in UP_SERIES), [])),
    "fig7_front_relaxation_eps": lambda: dict(
        diagnostics=sum((diag(f"{m}_{c}") for m in ("md", "cont1d") for c in EPS_SERIES), [])),
    "fig8_instability": lambda: dict(
        reduced=[reduced(f"md_{c}") for c in MD_CASES],
        diagnostics=sum((diag(f"md_{c}") for c in MD_CASES), []) + sum((diag(f"cont2d_{c}") for c in CONT2D_CASES), [])),
    "figS1_sound_speed_characteristics": lambda: dict(
        reduced=[reduced(f"md_{MAIN}")], diagnostics=diag(f"md_{MAIN}"),
        families=[families(f"md_{MAIN}", "eos"), families(f"md_{MAIN}", "paper")]),
}


def all_figures():
    return [f"{R}/figures/{name}.{ext}" for name in FIGURE_INPUTS for ext in ("png", "pdf", "nc")]


def figure_inputs(wc):
    return {**FIGURE_INPUTS[wc.figure](), "code": FIGURE_CODE}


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

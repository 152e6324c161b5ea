# Report: the claims of SPEC section 6 evaluated from the data, the key numbers, the provenance manifest.
# (The HTML report is `workflow/scripts/report results/<profile>/report.html --config profile=<profile>`,
# run by scripts/reproduce after the workflow.)
DIAGNOSED = ([f"md_{c}" for c in MD_CASES] + [f"cont1d_{c}" for c in CONT1D_CASES] +
             [f"cont2d_{c}" for c in CONT2D_CASES] + [f"inelastic1d_{c}" for c in INELASTIC_CASES] +
             [f"cont1d_ns_{c}" for c in CONT1D_CASES] + [f"cont2d_ns_{c}" for c in CONT2D_NS_CASES])


def diagnostics_files(names=DIAGNOSED, front=""):
    """The diagnose products of the cases; front="density_front/": those of the sensitivity check."""
    return [f"{R}/analysis/{front}{n}.{ext}" for n in names for ext in ("json", "nc")]


def engine_benchmarks():
    files = [f"{R}/benchmarks/md/{c}/member{m}.tsv" for c in MD_CASES for m in MEMBERS]
    files += [f"{R}/benchmarks/{model}/{c}.tsv" for model, cases in CONTINUUM_CASES.items() for c in cases]
    return files


CLAIMED = [n for n in DIAGNOSED if not n.startswith("inelastic1d")]
# The confirmation ensemble's MD cases (SPEC section 8), claimed with the same continuum cases.
CONFIRMATION = [f"md_confirmation_{c}" for c in MD_CASES] if "md_confirmation" in ENSEMBLES else []


def continuum_convergence():
    """The resolution study's convergence verdict the claims gate the 2D continuum with (SPEC section 9):
    this profile's own study, else the file analysis.continuum_convergence names if it exists (a committed
    results/resolution/resolution/convergence.json), else none (the claims then say what decides it)."""
    if config.get("resolution"):
        return [RESOLUTION_PRODUCTS[1]]
    path = config["analysis"].get("continuum_convergence")
    return [path] if path and Path(path).is_file() else []


rule claims:
    input:
        diagnostics=diagnostics_files(CLAIMED),
        density_front=diagnostics_files(CLAIMED, front="density_front/"),
        confirmation=diagnostics_files(CONFIRMATION),
        convergence=continuum_convergence(),
        code=analysis_code("claims", "diagnostics", "products", "resolution"),
    output:
        json=f"{R}/claims.json",
        md=f"{R}/claims.md",
    script:
        "../scripts/claims.py"


rule summary:
    input:
        diagnostics=diagnostics_files(),
        benchmarks=engine_benchmarks(),
        code=analysis_code("summary", "diagnostics", "products"),
    output:
        json=f"{R}/summary.json",
        md=f"{R}/summary.md",
    script:
        "../scripts/summary.py"


rule manifest:
    input:
        artifacts=[*all_figures(), f"{R}/claims.json", f"{R}/claims.md", f"{R}/summary.json", f"{R}/summary.md",
                   *expand(f"{R}/reduced/{{name}}.nc", name=DIAGNOSED + CONFIRMATION), *diagnostics_files(),
                   *diagnostics_files(CONFIRMATION),
                   *diagnostics_files(CLAIMED, front="density_front/"),
                   *sorted({path for inputs in FIGURE_INPUTS.values() for path in inputs.get("families", [])}),
                   *(f"{R}/manuscript/{name}" for name in ("numbers.tex", "numbers_table.tex", "claims.tex",
                                                          "figures.tex", "reproduction.pdf")),
                   *(f"{R}/manuscript/figures/{figure}.pdf" for figure in FIGURE_INPUTS),
                   *map_products(), *(RESOLUTION_PRODUCTS if RS else [])],
        runs=[*expand(f"{R}/runs/{{ensemble}}/{{case}}/member{{m}}.h5", ensemble=ENSEMBLES, case=MD_CASES, m=MEMBERS),
              *(f"{R}/runs/{model}/{c}.h5" for model, cases in CONTINUUM_CASES.items() for c in cases),
              *map_runs(), *(f"{R}/runs/res2d/{name}.h5" for name in RESOLUTION_RUNS)],
        code=["analysis/manifest.py"],
    output:
        f"{R}/manifest.json",
    script:
        "../scripts/manifest.py"


rule claims_table:
    input:
        claims=f"{R}/claims.json",
        code=analysis_code("report"),
    output:
        report(f"{R}/report/claims.html", category="Claims"),
    script:
        "../scripts/claims_table.py"


# On a cluster (workflow/profiles/slurm) these light jobs run where Snakemake runs, not as batch jobs.
localrules: build_engine, claims, claims_table, summary, manifest, manuscript_tex, reproduction_pdf

# Manuscript artifacts (results/<profile>/manuscript/): figure PDFs at the paper's layout, numbers.tex,
# claims.tex, figures.tex, and reproduction.pdf compiled from workflow/manuscript/reproduction.tex.
M = f"{R}/manuscript"


rule manuscript_tex:
    input:
        summary=f"{R}/summary.json",
        claims=f"{R}/claims.json",
        map_claims=[f"{R}/map_claims.json"] if "map" in TARGETS else [],
        code=["analysis/manuscript.py", "analysis/figure_registry.py", "analysis/manifest.py", "analysis/closures.py"],
    output:
        numbers=f"{M}/numbers.tex",
        table=f"{M}/numbers_table.tex",
        claims=f"{M}/claims.tex",
        figures=f"{M}/figures.tex",
    params:
        figures=list(FIGURE_INPUTS),
    script:
        "../scripts/manuscript.py"


rule reproduction_pdf:
    input:
        tex="workflow/manuscript/reproduction.tex",
        parts=rules.manuscript_tex.output,
        figures=expand(f"{M}/figures/{{figure}}.pdf", figure=list(FIGURE_INPUTS)),
    output:
        f"{M}/reproduction.pdf",
    log:
        f"{R}/logs/manuscript/pdflatex.log",
    # Compiled in {M} (its \input files and figures/ are relative to it) with the by-products
    # (.aux, .out, .log) in a fresh directory below it (TeX writes neither to dot names nor outside
    # its working directory): an .aux truncated by an interrupted run had made every later run fail
    # until removed by hand.
    shell:
        "log=$(realpath -m {log:q}) && tex=$(realpath {input.tex:q}) && pdf=$(realpath -m {output:q}) && "
        "cd {M:q} && work=$(mktemp -d pdflatex-XXXXXX) && trap 'rm -rf \"$PWD/$work\"' EXIT && "
        "(pdflatex -interaction=nonstopmode -halt-on-error -output-directory=\"$work\" \"$tex\" && "
        " pdflatex -interaction=nonstopmode -halt-on-error -output-directory=\"$work\" \"$tex\") > \"$log\" 2>&1 && "
        "mv \"$work/reproduction.pdf\" \"$pdf\""

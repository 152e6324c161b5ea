"""numbers.tex, numbers_table.tex, claims.tex and figures.tex of the reproduction report."""
import json
from pathlib import Path

from analysis import claims as claims_module, closures, manifest, manuscript
from analysis.io import write_text

sm = snakemake  # noqa: F821 (injected by Snakemake)
config = sm.config
summary = json.loads(Path(sm.input.summary).read_text())
claims = claims_module.read_claims(sm.input.claims)
for path in sm.input.get("map_claims", []):  # (the instability map's, where the profile builds it)
    claims += claims_module.read_claims(path)
commit = manifest.git_commit()
head = manuscript.header(commit, config["profile"], manifest.config_digest(config))

md = config["md"]
lx = md["n"] / (closures.number_density(config["gas"]["eta"]) * md["ly"])  # the engine's L_x
numbers = manuscript.numbers_from(summary, lx)
text = manuscript.numbers_tex(numbers, head)
text += f"\\newcommand{{\\ProfileName}}{{{config['profile']}}}\n\\newcommand{{\\CommitShort}}{{{commit[:12]}}}\n"
write_text(sm.output.numbers, text)
write_text(sm.output.table, manuscript.numbers_table_tex(numbers, head))
write_text(sm.output.claims, manuscript.claims_tex(
    [{**c, "evidence": c["evidence"].get("criterion", "") if isinstance(c["evidence"], dict) else str(c["evidence"])}
     for c in claims], head))
captions = manuscript.figure_captions(config)
write_text(sm.output.figures, manuscript.figures_tex(
    [{"file": f"figures/{name}.pdf", "caption": captions[name], "label": f"fig:{name}"}
     for name in sm.params.figures], head))

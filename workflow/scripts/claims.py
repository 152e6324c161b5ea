"""The claims of SPEC sections 6 and 8, evaluated from the diagnostics of every case (and of the
confirmation ensemble, where the profile has one, with the same continuum cases)."""
from analysis import claims, manifest, products

sm = snakemake  # noqa: F821 (injected by Snakemake)
main = products.load_case_diagnostics(sm.input.diagnostics)
fresh = products.load_case_diagnostics(sm.input.confirmation)
confirmation = None
if fresh:
    confirmation = {**{k: v for k, v in main.items() if not k.startswith("md_")}, **fresh}
verdicts = claims.evaluate_claims(main, density_front=products.load_case_diagnostics(sm.input.density_front),
                                  confirmation=confirmation)
claims.write_claims(verdicts, sm.output.json, sm.output.md, superseded=sm.config["analysis"].get("superseded_by"),
                    provenance=manifest.stamp([*sm.input.diagnostics, *sm.input.density_front, *sm.input.confirmation],
                                              sm.config, "workflow/scripts/claims.py"))

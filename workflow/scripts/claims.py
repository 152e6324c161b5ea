"""The claims of SPEC sections 6 and 8, evaluated from the diagnostics of every case (and of the
confirmation ensemble, where the profile has one, with the same continuum cases)."""
from analysis import claims, manifest, products, resolution

sm = snakemake  # noqa: F821 (injected by Snakemake)
main = products.load_case_diagnostics(sm.input.diagnostics)
fresh = products.load_case_diagnostics(sm.input.confirmation)
confirmation = None
if fresh:
    confirmation = {**{k: v for k, v in main.items() if not k.startswith("md_")}, **fresh}
# The 2D continuum's gate (SPEC section 9): the resolution study's convergence verdict, where there is one.
convergence = resolution.read_convergence(sm.input.convergence[0]) if sm.input.convergence else None
verdicts = claims.evaluate_claims(main, density_front=products.load_case_diagnostics(sm.input.density_front),
                                  confirmation=confirmation, continuum_convergence=convergence)
claims.write_claims(verdicts, sm.output.json, sm.output.md, superseded=sm.config["analysis"].get("superseded_by"),
                    provenance=manifest.stamp([*sm.input.diagnostics, *sm.input.density_front, *sm.input.confirmation,
                                               *sm.input.convergence],
                                              sm.config, "workflow/scripts/claims.py"))

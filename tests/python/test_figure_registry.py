"""The figure registry (analysis/figure_registry.py) is self-consistent: every figure's inputs are built from
the workflow's cases in the form workflow/scripts/figure.py reads (diagnostics as [json, nc] pairs of one
product), its draw call exists, and its caption formats with a run's parameters into balanced LaTeX that
quotes those parameters."""
import re

from analysis import figure_registry, figures, manuscript

CASES = figure_registry.Cases(
    main="up20_eps0.95", up_series=["up10_eps0.95", "up20_eps0.95"], eps_series=["up20_eps0.95", "up20_eps0.9"],
    md_cases=["up10_eps0.95", "up20_eps0.95", "up20_eps0.9"], cont2d_cases=["up20_eps0.95"],
    diag=lambda n: [f"R/analysis/{n}.json", f"R/analysis/{n}.nc"], reduced=lambda n: f"R/reduced/{n}.nc",
    families=lambda n, kind="eos": f"R/analysis/{n}_characteristics_{kind}.nc", run=lambda p: f"R/runs/{p}",
    study=("R/resolution/study.nc", "R/resolution/convergence.json"), study_runs=("R/runs/res2d/a.h5",),
    map_table=lambda: "R/map.nc")
# Distinct values, so that each one quoted can be found in the captions.
CONFIG = dict(gas=dict(ustar=0.37, eta=0.123), md=dict(n=4321, members=7), continuum_1d=dict(dx=0.061),
              continuum_2d=dict(dx=0.52, perturb=0.0143), inelastic_1d=dict(eta_elastic=0.571),
              analysis=dict(sound_speed="eos-consistent"))
MAP_CONFIG = dict(CONFIG, targets=["paper", "map"], map=dict(n=31234, ly=9.3, members=6, long_band=[3.5, 11],
                                                             wide=dict(ly=44.1), common_delay=0.7))


def test_every_figure_has_its_inputs_in_the_form_the_script_reads():
    assert len(set(figure_registry.NAMES)) == len(figure_registry.FIGURES) > 0
    for f in figure_registry.FIGURES:
        inputs = f.inputs(CASES)
        assert inputs and set(inputs) <= {"reduced", "diagnostics", "families", "runs", "study", "map"}, f.name
        assert f.targets in ("paper", "map"), f.name
        d = inputs.get("diagnostics", [])
        assert [p[-5:] for p in d[::2]] == [".json"] * (len(d) // 2) and len(d) % 2 == 0, f.name
        assert [p[:-3] for p in d[1::2]] == [p[:-5] for p in d[::2]], f.name
        assert all(p.startswith("R/") for paths in inputs.values() for p in paths), f.name
        assert callable(f.draw) and hasattr(figures, f.name), f.name


def test_series_figures_take_every_case_of_their_series_md_then_continuum():
    fig7 = figure_registry.BY_NAME["fig7_front_relaxation_eps"].inputs(CASES)["diagnostics"][::2]
    assert fig7 == [f"R/analysis/{m}_{c}.json" for m in ("md", "cont1d") for c in CASES.eps_series]
    fig8 = figure_registry.BY_NAME["fig8_instability"].inputs(CASES)
    assert "reduced" not in fig8 and len(fig8["diagnostics"]) == 2 * (3 + 1)  # (MD errors: the diagnostics' series_se)


def test_captions_quote_the_run_parameters_in_balanced_latex():
    assert list(manuscript.figure_captions(CONFIG)) == [f.name for f in figure_registry.FIGURES if f.targets == "paper"]
    captions = manuscript.figure_captions(MAP_CONFIG)
    assert list(captions) == figure_registry.NAMES
    text = " ".join(captions.values())
    for value in ("31234", "9.3", "6 members", "3.5--11", "44.1", "0.7 time units"):  # the map's (figure 10)
        assert value in text, value
    for value in ("0.37", "0.123", "4321", "7 members", "0.061", "0.52", "0.0143", "0.571", "eos-consistent"):
        assert value in text, value
    for name, caption in captions.items():
        depth = 0
        for ch in re.sub(r"\\[{}]", "", caption):
            depth += {"{": 1, "}": -1}.get(ch, 0)
            assert depth >= 0, name
        assert depth == 0 and caption.count("$") % 2 == 0, name


def test_figure_s2_is_drawn_only_where_the_profile_has_the_resolution_study():
    s2 = figure_registry.BY_NAME["figS2_resolution"]
    assert s2.inputs(CASES) == dict(study=list(CASES.study), runs=list(CASES.study_runs))
    without = figure_registry.Cases(**{**CASES.__dict__, "study": (), "study_runs": ()})
    assert s2.inputs(without) == {}

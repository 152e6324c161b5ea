"""analysis.config, the workflow's configuration checks, on configurations built here: each refusal is
one line naming the key, every shipped profile passes, and the option guard stops oversized or
alias-expanding YAML before Snakemake would parse it."""
import copy
import subprocess
import time

import pytest
import yaml

from analysis import config as configuration
from conftest import ROOT

SCHEMA = configuration.load_schema(ROOT / configuration.SCHEMA)


def profile(name="ci"):
    merged = yaml.safe_load((ROOT / "workflow/config/default.yaml").read_text())
    merged.update(yaml.safe_load((ROOT / f"workflow/config/profiles/{name}.yaml").read_text()))
    merged["profile"] = name
    return merged


def refusal(config):
    with pytest.raises(configuration.ConfigError) as e:
        configuration.check_merged(config, SCHEMA)
    message = str(e.value)
    assert "\n" not in message
    return message


@pytest.mark.parametrize("name", ["ci", "quick", "paper", "extended", "resolution", "map"])
def test_shipped_profiles_pass_and_name_their_cases(name):
    cases = configuration.check_merged(profile(name), SCHEMA)
    assert set(cases) == set(configuration.SECTIONS)
    assert all("up20_eps0.95" in cases[s] for s in configuration.SECTIONS)


@pytest.mark.parametrize("section, key, value, start", [
    ("md", "snapshots", [], "invalid configuration, md.snapshots: [] is too short"),
    ("continuum_2d", "snapshots", [], "invalid configuration, continuum_2d.snapshots: [] is too short"),
    ("md", "snapshots", [0, 1.5], "invalid configuration, md.snapshots[0]: 0 is less than or equal to the minimum of 0"),
    ("md", "snapshots", [0.3, 2.5], "invalid configuration, md.snapshots: 2.5 is after md.t_end = 2"),
    ("continuum_2d", "snapshots", [3.0], "invalid configuration, continuum_2d.snapshots: 3 is after continuum_2d.t_end = 2"),
    ("gas", "eta", 0.6, "invalid configuration, gas.eta: 0.6 is greater than the maximum of 0.53"),
    ("md", "dx", 3.0, "invalid configuration, md.dx: 3 is wider than md.ly = 2"),
    ("md", "n", 100, "invalid configuration, md.cases: u_p = 20 to t_end = 2.5 compresses the gas beyond eta = 0.8"),
    ("md", "dt_out", 0.3, "invalid configuration, md.t_end: 2 is not a whole number of md.dt_out = 0.3 intervals"),
    ("continuum_1d", "dx", 20.0, "invalid configuration, continuum_1d.dx: 20 gives 3 cells along continuum_1d.length = 55"),
    ("continuum_2d", "height", 0.2, "invalid configuration, continuum_2d.height: 0.2 is below half a cell side (0.5)"),
    ("continuum_2d", "perturb_cell", 0.01, "invalid configuration, continuum_2d.perturb_cell: 0.01 is below a tenth"),
    ("continuum_2d", "navier_stokes_cases", [{"up": 15, "eps": 0.95}],
     "invalid configuration, continuum_2d.navier_stokes_cases[0]: {up: 15, eps: 0.95} is not one of continuum_2d.cases"),
])
def test_values_the_engines_would_refuse_are_refused_naming_the_key(section, key, value, start):
    config = profile()
    config[section][key] = value
    message = refusal(config)
    assert message.startswith(start), message


def test_the_largest_packing_the_md_set_up_takes_passes():
    # (granular-md takes 0 < eta <= 0.53; the ci box is then too short for the piston, so a slow one)
    config = profile()
    config["gas"]["eta"] = 0.53
    config["md"].update(n=20000, ly=20.0)
    configuration.check_merged(config, SCHEMA)


def test_snapshot_lists_are_sorted_and_deduplicated():
    config = profile()
    config["md"]["snapshots"] = [1.5, 0.3, 1.5]
    config["continuum_2d"]["snapshots"] = [1.5, 0.3]
    configuration.check_merged(config, SCHEMA)
    assert config["md"]["snapshots"] == [0.3, 1.5] and config["continuum_2d"]["snapshots"] == [0.3, 1.5]


def test_case_lists_and_unknown_profile():
    config = profile()
    config["md"]["cases"] = [{"up": 20, "eps": 0.95}, {"up": 20, "eps": 0.951}]
    assert "md.cases[1]: {up: 20, eps: 0.951} is not spelt exactly" in refusal(copy.deepcopy(config))
    config["md"]["cases"] = [{"up": 10, "eps": 0.95}]
    assert refusal(config).startswith("invalid configuration, md.cases: no {up: 20, eps: 0.95}")
    with pytest.raises(configuration.ConfigError, match="unknown profile 'nosuch'; valid profiles: ci, extended, map, paper, quick"):
        configuration.check_profile("nosuch", ROOT / configuration.PROFILES_DIR)


def test_nested_override_strings_become_numbers():
    assert configuration.numbers_from_strings({"members": "3", "walls": "reflective", "x": ["0.3", "nan"]}) == \
        {"members": 3, "walls": "reflective", "x": [0.3, "nan"]}


def test_member_seeds_are_the_documented_hash():
    # first 8 hex digits of SHA-256("md/up20_eps0.95/0"), computed independently
    import hashlib
    assert configuration.member_seed("up20_eps0.95", 0) == int(hashlib.sha256(b"md/up20_eps0.95/0").hexdigest()[:8], 16)
    assert len({configuration.member_seed(c, m) for c in ("up20_eps0.95", "up10_eps0.95") for m in range(25)}) == 50


def bomb(levels):
    """A YAML "billion laughs": 9**levels list items from about 30 characters a level."""
    parts = ["&a0 [1,1,1,1,1,1,1,1,1]"]
    for k in range(1, levels):
        parts.append(f"&a{k} [" + ",".join([f"*a{k - 1}"] * 9) + "]")
    return "[" + ",".join(parts) + "]"


def test_alias_bomb_is_counted_without_expanding_it():
    start = time.process_time()
    assert configuration.expanded_nodes(bomb(9)) > configuration.MAX_EXPANDED_NODES
    assert time.process_time() - start < 5  # (expanded, 9**9 items: minutes and gigabytes)
    assert configuration.expanded_nodes("md: {members: 3, snapshots: [0.3, 1.5]}") == 9


def test_guard_refuses_a_bomb_in_config_and_configfile_before_snakemake(tmp_path):
    def guard(*args):
        return subprocess.run(["/usr/bin/python3", "-m", "analysis.config", *args], cwd=ROOT,
                              capture_output=True, text=True, timeout=60)
    r = guard("--config", "profile=ci", f"x={bomb(7)}")
    assert r.returncode == 2 and r.stderr.startswith("reproduce: --config x: expands to more than 100000 YAML nodes"), r.stderr
    f = tmp_path / "bomb.yaml"
    f.write_text(f"md: {{snapshots: {bomb(7)}}}\n")
    r = guard("--configfile", str(f))
    assert r.returncode == 2 and "--configfile" in r.stderr and "YAML nodes" in r.stderr, r.stderr
    f.write_text("x: '" + "a" * 70000 + "'\n")
    r = guard("--configfile", str(f))
    assert r.returncode == 2 and "more than the 65536 allowed" in r.stderr, r.stderr
    r = guard("--config", "profile=ci", "md={members: 3}", "--configfile", str(ROOT / "workflow/config/profiles/paper.yaml"))
    assert r.returncode == 0, r.stderr


def test_perturbed_densities_stay_below_close_packing():
    config = profile()
    config["gas"]["eta"], config["continuum_2d"]["perturb"] = 0.5, 0.3  # 1.9 x 0.5 > 0.9069
    with pytest.raises(configuration.ConfigError, match="continuum_2d.perturb: 0.3: the densities 1 \\+ 3 perturb"):
        configuration.check_continuum_grids(config)
    config["continuum_2d"]["perturb"] = 0.2  # 1.6 x 0.5 = 0.8
    configuration.check_continuum_grids(config)


def test_a_case_t_end_is_checked_as_its_runs_see_it():
    # A case's own t_end (SPEC section 8's run lengths) must be a whole number of output intervals, and
    # its piston's travel u_p t_end must leave the gas below eta = 0.8 (ci: L_x = 59.8, room 58.9).
    c = profile("ci")
    c["md"]["cases"][1]["t_end"] = 2.05
    assert refusal(c).startswith("invalid configuration, md.cases[1].t_end: 2.05 is not a whole number")
    c = profile("ci")
    c["md"]["cases"][1]["t_end"] = 4.0  # u_p = 15: 60 > 58.9, though the section's t_end = 2 leaves room
    assert refusal(copy.deepcopy(c)).startswith("invalid configuration, md.cases: u_p = 15 to t_end = 4 compresses")


def test_the_confirmation_ensemble_has_seeds_of_its_own():
    bases = configuration.seed_bases(profile("ci"))
    assert bases == {"md": "md", "md_confirmation": "confirmation-1/md"}
    assert configuration.seed_bases(profile("paper")) == {"md": "md"}
    main = {configuration.member_seed("up20_eps0.95", m) for m in range(25)}
    fresh = {configuration.member_seed("up20_eps0.95", m, bases["md_confirmation"]) for m in range(25)}
    assert len(main) == len(fresh) == 25 and not main & fresh


def test_map_cases_follow_the_run_length_rule():
    # SPEC section 8: t_end = (L_x - x_s,max - 5)/u_p on the output grid, capped; the wide strips are the
    # same box (same L_x), so they keep their narrow twin's t_end.
    config = profile("map")
    cases = configuration.map_cases(config)
    grid, wide = cases["md_map"], cases["md_wide"]
    assert len(grid) == 32 and sorted(wide) == ["up15_eps0.95", "up20_eps0.95"]
    lx = configuration.box_length(30000, 17.2, 0.012)
    assert lx == pytest.approx(173.886, abs=1e-3)
    assert grid["up20_eps0.70"]["t_end"] == 8.0  # (173.886 - 8 - 5)/20 = 8.04
    assert grid["up30_eps0.95"]["t_end"] == 5.3 and grid["up25_eps0.95"]["t_end"] == 6.35
    assert {grid[f"up{u:g}_eps0.95"]["t_end"] for u in (7.5, 10, 12.5, 15)} == {10.0}  # the cap
    assert wide["up20_eps0.95"] == {**grid["up20_eps0.95"], "n": 120000, "ly": 68.8}
    assert configuration.map_cases(profile("paper")) == {}


@pytest.mark.parametrize("change, start", [
    (dict(front_reach=[1.0]), "invalid configuration, map.front_reach: 1 values for 2 map.ratios"),
    (dict(wide={"n": 4000, "ly": 16.0, "cases": [{"ratio": 2.0, "eps": 0.95}]}), "invalid configuration, map.wide: n = 4000"),
    (dict(wide={"n": 4800, "ly": 16.0, "cases": [{"ratio": 1.5, "eps": 0.95}]}), "invalid configuration, map.wide.cases[0]"),
    (dict(long_band=[10, 4]), "invalid configuration, map.long_band: [10, 4] is empty"),
])
def test_map_refusals_name_the_key(change, start):
    config = profile("ci")
    config["map"].update(change)
    with pytest.raises(configuration.ConfigError) as e:
        configuration.map_cases(config)
    assert str(e.value).startswith(start) and "\n" not in str(e.value)

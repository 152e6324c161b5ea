"""The workflow's configuration: checked, normalised and turned into case lists and seeds before any
rule is defined (workflow/rules/common.smk calls these), and the size guard scripts/reproduce runs
before Snakemake reads its options.

Every check raises ConfigError with one line naming the key ("invalid configuration, md.snapshots:
..."), so that a value the engines would refuse stops even a dry run. The schema
(workflow/schemas/config.schema.yaml) states what one key allows; the checks here state what
several keys allow together (t_end against dt_out, snapshot times against t_end, the MD box against
the piston's travel, the case lists the figures need).

Usage of the guard: ``/usr/bin/python3 -m analysis.config [snakemake options...]`` (exit 2 with one
line when a --config value or a --configfile is too large or expands too far through YAML aliases).
"""
from __future__ import annotations

import hashlib
import math
import sys
from pathlib import Path

import yaml

from . import closures

PROFILES_DIR = "workflow/config/profiles"
SCHEMA = "workflow/schemas/config.schema.yaml"
SECTIONS = ("md", "continuum_1d", "continuum_2d", "inelastic_1d")
MAIN_CASE = {"up": 20, "eps": 0.95}  # the paper's main case, which figures 1-4 and S1 draw
MAX_OPTION_BYTES = 64 * 1024      # one --config value or one --configfile
MAX_EXPANDED_NODES = 100_000      # YAML nodes after aliases are expanded (the paper profile: about 200)


class ConfigError(ValueError):
    """A configuration the workflow refuses: one line naming the key."""


def invalid(key: str, problem: str) -> ConfigError:
    return ConfigError(f"invalid configuration, {key}: {problem}")


# -- before the profile is merged ------------------------------------------------------------------

def check_profile(profile, profiles_dir: str | Path = PROFILES_DIR) -> None:
    """Unless `profile` names a file of profiles_dir: an error naming the valid profiles."""
    valid = sorted(p.stem for p in Path(profiles_dir).glob("*.yaml"))
    if not isinstance(profile, str) or profile not in valid:
        given = "no profile given" if profile in (None, "") else f"unknown profile {profile!r}"
        raise ConfigError(f"--config profile={'' if profile is None else profile}: {given}; "
                          f"valid profiles: {', '.join(valid)} (the files of {profiles_dir}/)")


def load_schema(path: str | Path = SCHEMA) -> dict:
    return yaml.safe_load(Path(path).read_text())


def check_sections_given_whole(overrides: dict, schema: dict) -> None:
    """`--config md=5` replaces the section md by a number (and Snakemake's merge of the profile then
    fails with a TypeError): named here instead."""
    sections = schema["properties"]
    for key, value in overrides.items():
        section = sections.get(key, {})
        if section.get("type") == "object" and not isinstance(value, dict):
            raise invalid(key, f"{value!r} where a section (a mapping) is expected, "
                               f"e.g. --config '{key}={{{next(iter(section['properties']))}: ...}}'")


def numbers_from_strings(value):
    """A nested --config value with its numeric strings read as numbers. Snakemake 7 reads
    `md={members: 5}` with YAML's BaseLoader, which leaves every nested scalar a string ('5'), where the
    same line in a config file gives 5; other strings ('reflective', or 'two', for the schema to reject)
    stay strings."""
    if isinstance(value, dict):
        return {k: numbers_from_strings(v) for k, v in value.items()}
    if isinstance(value, list):
        return [numbers_from_strings(v) for v in value]
    if isinstance(value, str):
        for number in (int, float):
            try:
                if math.isfinite(number(value)):  # 'nan' and 'inf' stay strings (and are rejected)
                    return number(value)
            except ValueError:
                pass
    return value


# -- the merged configuration ----------------------------------------------------------------------

def validate(config: dict, schema: dict, schema_path: str = SCHEMA) -> None:
    """The merged configuration against its schema. jsonschema's own message prints the whole failing
    sub-schema and instance (for a misspelt md key, sixty lines): this one names the key, what is
    wrong, and for a misspelt key the allowed ones. The first error, as Snakemake's validate reports."""
    from jsonschema import validators
    error = next(iter(validators.validator_for(schema)(schema).iter_errors(config)), None)
    if error is None:
        return
    key = "".join(f"[{k}]" if isinstance(k, int) else f".{k}" for k in error.absolute_path)[1:] or "(top level)"
    allowed = ""
    if error.validator == "additionalProperties":
        allowed = f"; allowed keys: {', '.join(error.schema.get('properties', {}))}"
    raise invalid(key, f"{error.message}{allowed} (checked against {schema_path})")


def run_ends(config: dict, section: str) -> list[tuple[str, float]]:
    """(key, t_end) of the section and of each case that sets its own (SPEC section 8's run lengths)."""
    return [(f"{section}.t_end", config[section]["t_end"])] + [
        (f"{section}.cases[{k}].t_end", c["t_end"]) for k, c in enumerate(config[section]["cases"]) if "t_end" in c]


def case_end(config: dict, section: str, case: dict) -> float:
    """One case's end time: its own t_end, else its section's."""
    return case.get("t_end", config[section]["t_end"])


def check_output_grids(config: dict) -> None:
    """Each run's t_end (its section's or its case's) a whole number of its output intervals (the
    inelastic 1D runs use continuum_1d's)."""
    for section in SECTIONS:
        dt_section = "continuum_1d" if section == "inelastic_1d" else section
        dt_out = config[dt_section]["dt_out"]
        for key, t_end in run_ends(config, section):
            k = t_end / dt_out
            if abs(k - round(k)) > 1e-9 * max(1.0, k):
                raise invalid(key, f"{t_end:g} is not a whole number of {dt_section}.dt_out = {dt_out:g} "
                                   "intervals (the engines would refuse the run)")


def check_snapshots(config: dict) -> None:
    """Snapshot times within (0, t_end]: a later one would be skipped and its figure drawn empty."""
    for section in ("md", "continuum_2d"):
        t_end = min(t for _, t in run_ends(config, section))
        late = [t for t in config[section]["snapshots"] if t > t_end]
        if late:
            raise invalid(f"{section}.snapshots", f"{late[0]:g} is after {section}.t_end = {t_end:g} "
                                                  "(snapshot times must lie in (0, t_end])")


def check_md_box(config: dict) -> None:
    """The MD box as granular-md's own rules see it: at least 3 disk diameters across and along, strips no
    wider than the box, and room for the piston (the gas ahead of it below η = 0.8 on average)."""
    md, eta = config["md"], config["gas"]["eta"]
    d = float(closures.diameter(eta))
    lx = box_length(md["n"], md["ly"], eta)
    if md["ly"] < 3 * d:
        raise invalid("md.ly", f"{md['ly']:g} is less than 3 disk diameters ({3 * d:.4g} at gas.eta = {eta:g})")
    if lx < 3 * d:
        raise invalid("md.n", f"{md['n']} disks give a box shorter than 3 disk diameters (L_x = {lx:.4g})")
    if md["dx"] > md["ly"]:
        raise invalid("md.dx", f"{md['dx']:g} is wider than md.ly = {md['ly']:g}")
    room = lx * (1 - eta / 0.8)
    c = max(md["cases"], key=lambda case: case["up"] * case_end(config, "md", case))
    if c["up"] * case_end(config, "md", c) >= room:
        raise invalid("md.cases", f"u_p = {c['up']:g} to t_end = {case_end(config, 'md', c):g} compresses the gas "
                                  f"beyond eta = 0.8 (u_p t_end must stay below {room:.4g} in a box of L_x = {lx:.4g})")


def check_continuum_grids(config: dict) -> None:
    """The continuum grids as granular-continuum's own rules see them: at least 4 cells along x, a row of
    square cells across the 2D height, perturbation cells of at least a tenth of a grid cell, and the
    perturbed densities 1 ± 3 perturb below close packing."""
    eta = config["gas"]["eta"]
    for section in ("continuum_1d", "continuum_2d"):
        c = config[section]
        nx = max(1, round(c["length"] / c["dx"]))
        if nx < 4:
            raise invalid(f"{section}.dx", f"{c['dx']:g} gives {nx} cells along {section}.length = {c['length']:g} "
                                           "(at least 4)")
    c = config["continuum_2d"]
    side = c["length"] / max(1, round(c["length"] / c["dx"]))
    if round(c["height"] / side) < 1:
        raise invalid("continuum_2d.height", f"{c['height']:g} is below half a cell side ({side:g}): no row of cells")
    if c["perturb"] > 0 and c["perturb_cell"] < 0.1 * side:
        raise invalid("continuum_2d.perturb_cell", f"{c['perturb_cell']:g} is below a tenth of a grid cell ({side:g})")
    if c["perturb"] > 0 and not (1 + 3 * c["perturb"]) * eta < 0.9069:
        raise invalid("continuum_2d.perturb", f"{c['perturb']:g}: the densities 1 + 3 perturb exceed close packing "
                                              f"at gas.eta = {eta:g} ((1 + 3 perturb) eta must stay below 0.9069)")


def check_analysis_ranges(config: dict) -> None:
    """Each instability band [lo, hi) with lo < hi, ξ paths start < stop."""
    a = config["analysis"]
    for k, (lo, hi) in enumerate(a["instability_bands"]):
        if not lo < hi:
            raise invalid(f"analysis.instability_bands[{k}]", f"[{lo:g}, {hi:g}) is empty "
                                                              "(the lower bound must be below the upper)")
    if not a["xi_paths"]["start"] < a["xi_paths"]["stop"]:
        raise invalid("analysis.xi_paths", f"start {a['xi_paths']['start']:g} is not below stop "
                                           f"{a['xi_paths']['stop']:g} (no particle path would be drawn)")


def normalise(config: dict) -> None:
    """Snapshot times sorted and each once, so that the order in which they were written changes no job."""
    for section in ("md", "continuum_2d"):
        config[section]["snapshots"] = sorted(set(config[section]["snapshots"]))


# -- cases and seeds -------------------------------------------------------------------------------

def case_tag(up: float, eps: float) -> str:
    """The case part of every file name, e.g. ``up20_eps0.95`` (SPEC section 7; ε with two decimals)."""
    return f"up{float(up):g}_eps{float(eps):.2f}"


def check_navier_stokes_2d(config: dict, cases: dict) -> None:
    """continuum_2d.navier_stokes_cases: each one of the 2D cases (the Navier-Stokes run shares its grid and seed)."""
    for k, c in enumerate(config["continuum_2d"].get("navier_stokes_cases", [])):
        if case_tag(c["up"], c["eps"]) not in cases["continuum_2d"]:
            raise invalid(f"continuum_2d.navier_stokes_cases[{k}]",
                          f"{{up: {c['up']}, eps: {c['eps']}}} is not one of continuum_2d.cases")


def cases_by_name(config: dict, section: str) -> dict:
    """The cases of a section by file name. A name keeps u_p as %g and ε to two decimals, so a case it
    does not spell exactly (ε = 0.951 as eps0.95), or one given twice, would overwrite another's files."""
    named = {}
    for k, c in enumerate(config[section]["cases"]):
        name = case_tag(c["up"], c["eps"])
        if float(name.split("_eps")[1]) != c["eps"] or float(name.split("_")[0][2:]) != c["up"]:
            raise invalid(f"{section}.cases[{k}]", f"{{up: {c['up']}, eps: {c['eps']}}} is not spelt exactly by its "
                                                   f"file name {name} (u_p to 6 digits, eps to 2 decimals)")
        if name in named:
            raise invalid(f"{section}.cases[{k}]", f"the case {name} is given twice")
        named[name] = c
    return named


def series(md_cases: dict) -> tuple[list[str], list[str]]:
    """The MD cases the figures draw as series: at ε = 0.95 by u_p (figures 5, 6), at u_p = 20 by ε (7)."""
    up = [n for n, c in sorted(md_cases.items(), key=lambda nc: nc[1]["up"]) if c["eps"] == 0.95]
    eps = [n for n, c in sorted(md_cases.items(), key=lambda nc: -nc[1]["eps"]) if c["up"] == 20]
    return up, eps


def check_case_lists(cases: dict[str, dict]) -> None:
    """The main case in every section, and a 1D twin for each MD case of the u_p and ε series."""
    main = case_tag(**MAIN_CASE)
    for section in SECTIONS:
        if main not in cases[section]:
            raise invalid(f"{section}.cases", "no {up: 20, eps: 0.95}, the paper's main case, which figures 1-4 "
                                              "and S1 draw")
    up_series, eps_series = series(cases["md"])
    for name in dict.fromkeys(up_series + eps_series):
        if name not in cases["continuum_1d"]:
            c = cases["md"][name]
            raise invalid("continuum_1d.cases", f"no {{up: {c['up']}, eps: {c['eps']}}}, the 1D twin of that md case "
                                                "(figures 6 and 7 pair every MD case at eps = 0.95 or u_p = 20 with it)")


def seed_bases(config: dict) -> dict[str, str]:
    """The MD ensembles and their seed bases: "md" for the main one, and "<confirmation_seed_base>/md"
    for the confirmation ensemble where the profile asks for one (SPEC section 8)."""
    bases = {"md": "md"}
    if config["md"].get("confirmation_seed_base"):
        bases["md_confirmation"] = f"{config['md']['confirmation_seed_base']}/md"
    return bases


def member_seed(case: str, member: int, base: str = "md") -> int:
    """Seed of one MD member: the first 8 hex digits of SHA-256("<base>/<case>/<member>"), so seeds are
    deterministic, distinct across cases, members and ensembles, and independent of the profile."""
    return int(hashlib.sha256(f"{base}/{case}/{member}".encode()).hexdigest()[:8], 16)


# -- the instability map (SPEC section 11) ------------------------------------------------------------

MAP_ENSEMBLES = ("md_map", "md_wide")  # the grid's ensembles and the wide strips', each its own runs and seeds
FAR_WALL_MARGIN = 5.0  # λ1: the shock stops this far from the far wall (SPEC section 8's run-length rule)


def box_length(n: int, ly: float, eta: float) -> float:
    """L_x of an MD box of n disks at packing eta and height ly (λ1)."""
    return n / (float(closures.number_density(eta)) * ly)


def map_run_end(up: float, front_reach: float, lx: float, dt_out: float, cap: float) -> float:
    """SPEC section 8's run length, t_end = (L_x - x_s,max - 5)/u_p, rounded down to the output grid and
    capped at ``cap``."""
    t = min(cap, (lx - front_reach - FAR_WALL_MARGIN) / up)
    return round(math.floor(t / dt_out + 1e-9) * dt_out, 10)


def map_cases(config: dict) -> dict[str, dict[str, dict]]:
    """The map's cases by ensemble (md_map: the grid; md_wide: the wide strips), each by file name:
    {up, eps, ratio, t_end, n, ly}; {} without a map section."""
    m = config.get("map")
    if not m:
        return {}
    ustar, eta = config["gas"]["ustar"], config["gas"]["eta"]
    if len(m["front_reach"]) != len(m["ratios"]):
        raise invalid("map.front_reach", f"{len(m['front_reach'])} values for {len(m['ratios'])} map.ratios "
                                         "(one x_s,max per u_p/u*)")
    if not m["long_band"][0] < m["long_band"][1]:
        raise invalid("map.long_band", f"[{m['long_band'][0]:g}, {m['long_band'][1]:g}] is empty")
    if ustar <= 0:
        raise invalid("gas.ustar", "0: the map's grid is in u_p/u*, which needs u* > 0")
    lx = box_length(m["n"], m["ly"], eta)
    reach = dict(zip(m["ratios"], m["front_reach"]))
    grid = {}
    for ratio in m["ratios"]:
        for eps in m["eps"]:
            up = round(ratio * ustar, 10)
            t_end = map_run_end(up, reach[ratio], lx, m["dt_out"], m["t_end_cap"])
            if t_end < 3 * m["dt_out"] or up * t_end >= lx * (1 - eta / 0.8):
                raise invalid("map.front_reach", f"u_p/u* = {ratio:g} gives t_end = {t_end:g}: no room for the run "
                                                 f"in a box of L_x = {lx:.4g}")
            late = [t for t in m["snapshots"] if t > t_end]
            if late:
                raise invalid("map.snapshots", f"{late[0]:g} is after the t_end = {t_end:g} of u_p/u* = {ratio:g}")
            grid[case_tag(up, eps)] = dict(up=up, eps=eps, ratio=ratio, t_end=t_end, n=m["n"], ly=m["ly"])
    wide = {}
    lx_wide = box_length(m["wide"]["n"], m["wide"]["ly"], eta)
    if abs(lx_wide - lx) > 1e-6 * lx:
        raise invalid("map.wide", f"n = {m['wide']['n']} at ly = {m['wide']['ly']:g} gives L_x = {lx_wide:.6g}, "
                                  f"not the grid's {lx:.6g} (a wide strip is the same box, wider)")
    for k, c in enumerate(m["wide"]["cases"]):
        name = case_tag(round(c["ratio"] * ustar, 10), c["eps"])
        if name not in grid:
            raise invalid(f"map.wide.cases[{k}]", f"{{ratio: {c['ratio']:g}, eps: {c['eps']:g}}} is not a case of the grid")
        wide[name] = {**grid[name], "n": m["wide"]["n"], "ly": m["wide"]["ly"]}
    return {"md_map": grid, "md_wide": wide}


def targets(config: dict) -> list[str]:
    """What the default target builds: "paper" and/or "map" (a map target needs a map section)."""
    out = list(config.get("targets", ["paper"]))
    if "map" in out and not config.get("map"):
        raise invalid("targets", "map without a map section")
    return out


def check_merged(config: dict, schema: dict, schema_path: str = SCHEMA) -> dict[str, dict]:
    """Every check of the merged configuration, in order, then the snapshot lists normalised; returns
    the case lists of the four sections by file name."""
    validate(config, schema, schema_path)
    check_output_grids(config)
    check_snapshots(config)
    check_md_box(config)
    check_continuum_grids(config)
    check_analysis_ranges(config)
    cases = {section: cases_by_name(config, section) for section in SECTIONS}
    check_case_lists(cases)
    check_navier_stokes_2d(config, cases)
    normalise(config)
    return cases


# -- the guard before Snakemake reads --config and --configfile --------------------------------------

def expanded_nodes(text: str, limit: int = MAX_EXPANDED_NODES) -> int:
    """How many YAML nodes `text` stands for once its aliases are expanded, counted on the composed
    graph (an alias is one shared node there, so a "billion laughs" costs nothing to count); stops
    counting past `limit`."""
    sizes: dict[int, int] = {}

    def size(node) -> int:
        if id(node) in sizes:
            return sizes[id(node)]
        sizes[id(node)] = limit + 1  # (a node met again while it is being counted: a recursive alias)
        if isinstance(node, yaml.MappingNode):
            n = 1 + sum(size(k) + size(v) for k, v in node.value)
        elif isinstance(node, yaml.SequenceNode):
            n = 1 + sum(size(v) for v in node.value)
        else:
            n = 1
        sizes[id(node)] = min(n, limit + 1)
        return sizes[id(node)]

    return sum(size(node) for node in yaml.compose_all(text, Loader=yaml.SafeLoader) if node is not None)


def check_option_text(what: str, text: str) -> None:
    """One --config value or --configfile's text: within MAX_OPTION_BYTES and MAX_EXPANDED_NODES."""
    if len(text.encode()) > MAX_OPTION_BYTES:
        raise ConfigError(f"{what}: {len(text.encode())} bytes, more than the {MAX_OPTION_BYTES} allowed")
    try:
        n = expanded_nodes(text)
    except yaml.YAMLError as e:
        raise ConfigError(f"{what}: not YAML ({str(e).splitlines()[0]})") from None
    if n > MAX_EXPANDED_NODES:
        raise ConfigError(f"{what}: expands to more than {MAX_EXPANDED_NODES} YAML nodes through its aliases "
                          "(a configuration needs a few hundred)")


def guard_options(argv: list[str]) -> None:
    """Snakemake's --config values and --configfile files checked before Snakemake parses them (it does
    so before the Snakefile runs, so the workflow's own checks come too late for these)."""
    import snakemake
    args = snakemake.get_argument_parser().parse_args(argv)
    for entry in args.config or []:
        key, _, value = entry.partition("=")
        check_option_text(f"--config {key}", value)
    for path in args.configfile or []:
        try:
            with open(path, "rb") as f:
                data = f.read(MAX_OPTION_BYTES + 1)
        except OSError as e:
            raise ConfigError(f"--configfile {path}: {e.strerror}") from None
        check_option_text(f"--configfile {path}", data.decode(errors="replace"))


def main(argv: list[str]) -> int:
    try:
        guard_options(argv)
    except ConfigError as e:
        print(f"reproduce: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

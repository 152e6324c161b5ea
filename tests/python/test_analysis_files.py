"""Reduction from engine-shaped HDF5 files (SPEC section 7 layout) for MD members and a continuum 2D run."""
import h5py
import numpy as np
import pytest
import xarray as xr

from analysis import closures, ensemble

TIMES = np.array([0.0, 0.05, 0.1])
X = 0.25 + 0.5 * np.arange(10)
Y = 0.25 + 0.5 * np.arange(34)


def _write(path, groups, attrs):
    mode = "w"
    for name, ds in groups.items():
        ds.to_netcdf(path, engine="h5netcdf", group=name, mode=mode)
        mode = "a"
    with h5py.File(path, "a") as f:
        for k, v in attrs.items():
            f.attrs[k] = v


N = 400  # disks of the synthetic members: Σ count over the strips at every time, as in an engine run


def _md_member(path, seed, **attrs):
    rng = np.random.default_rng(seed)
    count = rng.multinomial(N, np.full(10, 0.1), size=3).astype(float)
    vx = rng.normal(-1.0, 1.0, (3, 10))
    prof = xr.Dataset({"count": (("time", "x"), count), "sum_vx": (("time", "x"), count * vx),
                       "sum_vy": (("time", "x"), 0 * count), "sum_vxx": (("time", "x"), count * (vx**2 + 0.5)),
                       "sum_vyy": (("time", "x"), count * 0.5), "sum_vxy": (("time", "x"), 0 * count),
                       "p": (("time", "x"), rng.normal(1.0, 0.1, (3, 10)))}, coords={"time": TIMES, "x": X})
    f2d = xr.Dataset({"count": (("time", "x", "y"), rng.poisson(8, (3, 10, 34)).astype(np.int32))},
                     coords={"time": TIMES, "x": X, "y": Y})
    work, lost = np.array([0.0, 50.0, 90.0]), np.array([0.0, 5.0, 20.0])
    diag = xr.Dataset({"kinetic_energy": ("time", 200.0 + work - lost), "piston_work": ("time", work),
                       "dissipated": ("time", lost)}, coords={"time": TIMES})
    _write(path, {"profiles": prof, "field2d": f2d, "diagnostics": diag},
           {"engine": "granular-md", "n": N, "eta": 0.012, "ly": 17.2, "dx": 0.5, "eps": 0.95, "up": 20.0,
            "ustar": 10.0, "seed": seed, "walls": "reflective", **attrs})
    return prof


def test_reduce_md_files(tmp_path):
    paths = [tmp_path / f"seed{s}.h5" for s in (1, 2)]
    members = [_md_member(p, s) for p, s in zip(paths, (1, 2))]
    red = ensemble.reduce_md(paths)
    total = members[0]["count"] + members[1]["count"]
    np.testing.assert_allclose(red.density, total / (2 * 0.5 * 17.2 * closures.number_density(0.012)))
    np.testing.assert_allclose(red.ux, (members[0].sum_vx + members[1].sum_vx) / total)
    # T/T1 = (<c_x²> + <c_y²>)/(2 T1): each member has <c_x²> = <c_y²> = 0.5 about its own mean u_k,
    # so the union adds the spread of the member means, Σ n_k (u_k - u)²/n.
    u = red.ux
    spread = sum(m["count"] * (m.sum_vx / m["count"] - u) ** 2 for m in members) / total
    np.testing.assert_allclose(red["T"], 1.0 + spread, rtol=1e-12)
    assert list(red.attrs["seeds"]) == [1, 2] and red.attrs["model"] == "md"
    assert red.count2d.dims == ("time", "x2d", "y") and red.instability_ratio.sizes["band"] == 3
    out = ensemble.write_reduced(red, tmp_path / "reduced" / f"{ensemble.case_name(red.attrs)}.nc")
    assert out.name == "md_up20_eps0.95.nc" and not list(out.parent.glob(out.name + ".tmp*"))
    back = ensemble.open_reduced(out)
    xr.testing.assert_allclose(back["T"], red["T"])


def _members(tmp_path, seeds=(1, 2, 3)):
    paths = [tmp_path / f"member{k}.h5" for k in range(len(seeds))]
    for p, s in zip(paths, seeds):
        _md_member(p, s)
    return paths


@pytest.mark.parametrize("edit, problem", [
    # (a member of the ε = 0.90 case copied over one of ε = 0.95 had gone into md_up20_eps0.95.nc)
    (lambda f: f.attrs.modify("eps", 0.90), "member2.h5: eps = 0.9, where .*member0.h5 has 0.95"),
    (lambda f: f.attrs.modify("seed", 1), "member2.h5: seed 1 again"),
    (lambda f: f["profiles/count"].__setitem__((1, 4), 836299.0), "member2.h5: the strips hold 836.* disks at output 1, not n = 400"),
    (lambda f: f["diagnostics/dissipated"].__setitem__(2, 21.0), "member2.h5: energy balance off by 0.0037 of the kinetic energy at output 2"),
    (lambda f: f.attrs.modify("engine", "granular-continuum"), "member2.h5: written by granular-continuum, not granular-md"),
    (lambda f: f.__delitem__("diagnostics"), "member2.h5: no profiles/count or energy diagnostics"),
])
def test_reduce_md_refuses_a_member_that_does_not_belong(tmp_path, edit, problem):
    paths = _members(tmp_path)
    ensemble.check_members(paths)  # (the healthy ensemble passes)
    with h5py.File(paths[2], "a") as f:
        edit(f)
    with pytest.raises(ensemble.MemberError, match=problem):
        ensemble.reduce_md(paths)


def test_reduce_md_checks_the_case_and_the_workflows_seeds(tmp_path):
    paths = _members(tmp_path, seeds=(11, 12))
    ensemble.check_members(paths, case="up20_eps0.95", seeds=[11, 12])
    with pytest.raises(ensemble.MemberError, match="member0.h5: a member of up20_eps0.95, not of up20_eps0.90"):
        ensemble.check_members(paths, case="up20_eps0.90")
    with pytest.raises(ensemble.MemberError, match="member1.h5: seed 12, where the workflow derived 13 for member 1"):
        ensemble.check_members(paths, seeds=[11, 13])


def test_a_flipped_byte_in_an_engine_member_stops_the_reduction(bin_dir, tmp_path):
    from conftest import run
    paths = [tmp_path / f"member{s}.h5" for s in (1, 2)]
    for s, p in zip((1, 2), paths):
        r = run([bin_dir / "granular-md", "--n", 1200, "--ly", 3, "--t-therm", 1, "--t-end", 1, "--seed", s,
                 "--progress", "off", "--out", p])
        assert r.returncode == 0, r.stderr
    ensemble.check_members(paths)
    with h5py.File(paths[1], "r") as f:
        offset = f["profiles/count"].id.get_chunk_info(0).byte_offset
    data = bytearray(paths[1].read_bytes())
    data[offset + 3] ^= 0x01
    paths[1].write_bytes(bytes(data))
    with pytest.raises(ensemble.MemberError, match="member2.h5: cannot be read"):
        ensemble.reduce_md(paths)


def test_reduce_continuum_refuses_an_md_file(tmp_path):
    paths = _members(tmp_path, seeds=(1,))
    with pytest.raises(ensemble.MemberError, match="member0.h5: written by granular-md, not granular-continuum"):
        ensemble.reduce_continuum(paths[0])


def test_reduce_continuum_2d(tmp_path):
    t = np.arange(0.0, 2.0001, 0.05)
    x = 0.17 + 0.343 * np.arange(20)
    rms = 0.05 * np.where(t[:, None] > 1.0, 4.0, 1.0) * np.ones(x.size)
    prof = xr.Dataset({v: (("time", "x"), np.ones((t.size, x.size))) for v in ("density", "ux", "T", "p")},
                      coords={"time": t, "x": x})
    prof["density_rms"] = (("time", "x"), rms)
    path = tmp_path / "cont2d.h5"
    _write(path, {"profiles": prof}, {"engine": "granular-continuum", "dim": 2, "eta": 0.012, "eps": 0.95,
                                      "up": 20.0, "ustar": 10.0})
    red = ensemble.reduce_continuum(path)
    assert red.attrs["model"] == "cont2d" and ensemble.case_name(red.attrs) == "cont2d_up20_eps0.95"
    np.testing.assert_allclose(red.instability_growth.sel(time=1.5), 4.0)
    assert set(red.data_vars) >= {"density", "ux", "T", "p", "density_rms"}


def test_strip_beyond_the_far_wall_uses_its_inside_area():
    # L_x = 4.8, u_p = 2: at t = 0.1 the far wall is at x = 4.6, inside the strip [4.5, 5.0): width 0.1.
    attrs = {"eta": 0.012, "dx": 0.5, "ly": 17.2, "lx": 4.8, "up": 2.0}
    mom = xr.Dataset({k: (("time", "x"), np.ones((1, 10))) for k in ensemble.MOMENTS},
                     coords={"time": [0.1], "x": X}, attrs=attrs)
    area = ensemble.strip_areas(mom, attrs)
    np.testing.assert_allclose(area.sel(x=4.75), 0.1 * 17.2)
    np.testing.assert_allclose(area.sel(x=4.25), 0.5 * 17.2)


def test_overhanging_y_bin_is_left_out():
    from analysis import instability
    y = 0.25 + 0.5 * np.arange(35)  # L_y = 17.2: the 35th bin [17.0, 17.5) overhangs the wall
    count = xr.DataArray(np.ones((2, 35)), dims=("x", "y"), coords={"x": [0.25, 0.75], "y": y})
    assert instability.full_bins(count, 17.2).sizes["y"] == 34
    assert instability.full_bins(count, 17.5).sizes["y"] == 35


def test_one_member_reproduces_the_engine_fields(bin_dir, tmp_path):
    """The reduction's derivation matches granular-md's own derived profiles (same conventions)."""
    from conftest import run
    out = tmp_path / "md.h5"
    r = run([bin_dir / "granular-md", "--n", 1500, "--ly", 4.3, "--up", 20, "--t-end", 1.0, "--seed", 3,
             "--out", out])
    assert r.returncode == 0, r.stderr
    engine = ensemble.open_group(out, "profiles")
    red = ensemble.reduce_md([out])
    for name in ("density", "ux", "uy", "T", "Txx", "Tyy", "p", "pxx"):
        xr.testing.assert_allclose(red[name], engine[name], rtol=1e-10, atol=1e-12)


def test_open_members_stacks_seeds(tmp_path):
    from analysis import open_members
    paths = [tmp_path / f"seed{s}.h5" for s in (4, 5)]
    members = [_md_member(p, s) for p, s in zip(paths, (4, 5))]
    ds = open_members(paths, variables=["count", "p"])
    assert ds["count"].dims == ("member", "time", "x") and list(ds.member.values) == [4, 5]
    np.testing.assert_allclose(ds["count"].sel(member=5), members[1]["count"])
    # The stacked form reduces like the list of members.
    red = ensemble.reduce_members(open_members(paths))
    xr.testing.assert_allclose(red.density, ensemble.reduce_md(paths).density)


def test_config_digest_ignores_where_the_results_go():
    from analysis.manifest import config_digest
    config = {"profile": "paper", "results": "results", "md": {"members": 25}}
    assert config_digest({**config, "results": "/elsewhere"}) == config_digest(config)
    assert config_digest({**config, "md": {"members": 24}}) != config_digest(config)


def test_figure_files_carry_the_provenance_of_their_data(tmp_path):
    import matplotlib.pyplot as plt
    from PIL import Image
    from analysis import figures
    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1])
    data = xr.Dataset({"y": ("x", [0.0, 1.0])}, attrs={"git_commit": "abc123", "profile": "ci", "config_sha256": "f00"})
    out = figures.save(fig, tmp_path / "figX", data)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["figX.nc", "figX.pdf", "figX.png"]  # no temporary left
    origin = "git_commit abc123; profile ci; config_sha256 f00"
    assert Image.open(tmp_path / "figX.png").text["Description"] == origin
    assert f"/Subject ({origin})".encode() in (tmp_path / "figX.pdf").read_bytes()
    assert len(out) == 3


def test_a_product_that_fails_midway_leaves_the_old_one_and_no_temporary(tmp_path):
    from analysis.io import replacing, write_text
    target = tmp_path / "claims.json"
    write_text(target, "old")
    with pytest.raises(RuntimeError):
        with replacing(target) as tmp:
            tmp.write_text("half")
            raise RuntimeError("killed mid-write")
    assert target.read_text() == "old" and [p.name for p in tmp_path.iterdir()] == ["claims.json"]


def test_derived_netcdf_bytes_do_not_depend_on_hash_order_or_time(tmp_path):
    # (xarray orders a variable's, and the file's, "coordinates" attribute as a set: by PYTHONHASHSEED;
    # HDF5 stamps groups with their creation time)
    import subprocess
    import sys
    from conftest import ROOT
    script = f"""import sys; sys.path.insert(0, {str(ROOT)!r})
import numpy as np, xarray as xr
from analysis.io import write_netcdf
ds = xr.Dataset({{"a": (("time", "x"), np.arange(6.0).reshape(2, 3))}},
                coords={{"time": [0.0, 1.0], "x": [0.0, 1.0, 2.0], "lat": ("time", [5.0, 6.0]), "lon": ("time", [7.0, 8.0]),
                        "zz": ("time", [1.0, 2.0]), "k": [0, 1], "w1": ("k", [1.0, 2.0]), "w2": ("k", [3.0, 4.0])}},
                attrs={{"z": 1, "a": "x"}})
write_netcdf(ds, sys.argv[1])"""
    written = []
    for seed in ("1", "2", "3"):
        out = tmp_path / f"seed{seed}.nc"
        subprocess.run([sys.executable, "-c", script, str(out)], check=True, env={"PYTHONHASHSEED": seed})
        written.append(out.read_bytes())
    assert written[0] == written[1] == written[2]
    back = ensemble.open_reduced(tmp_path / "seed1.nc")
    assert set(back.coords) == {"time", "x", "lat", "lon", "zz", "k", "w1", "w2"}

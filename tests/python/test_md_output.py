"""granular-md output and interface (SPEC section 7): HDF5 layout readable by xarray,
provenance and run statistics, piston-frame strips beyond the far wall, the energy balance
KE(t) - KE(0) = W_piston - Q at every sample (1e-9), per-strip tallies adding up to the global
diagnostics, seeds (same seed: identical bytes with --timing off; other seed: another run), flag
errors and the atomic write."""
import filecmp
import os
import signal
import subprocess
import time
from pathlib import Path

import h5py
import numpy as np
import pytest

from analysis import open_group, provenance
from conftest import run
from test_md_common import run_md

PISTON = dict(n=5000, ly=6, eps=0.9, ustar=3, up=12, t_therm=2, t_end=1.5, dt_out=0.05,
              snapshots="0.3,0.9,7", seed=5)


@pytest.fixture(scope="module")
def piston_run(bin_dir, tmp_path_factory):
    return run_md(bin_dir, tmp_path_factory.mktemp("piston") / "piston.h5", **PISTON)


def test_layout_opens_as_labelled_datasets(piston_run):
    prof = open_group(piston_run, "profiles")
    nt = int(round(PISTON["t_end"] / PISTON["dt_out"])) + 1
    for name in ("count", "sum_vx", "sum_vy", "sum_vxx", "sum_vyy", "sum_vxy", "density", "ux", "uy", "T", "Txx",
                 "Tyy", "p", "pxx", "collisions", "inelastic_collisions", "dissipation"):
        assert prof[name].dims == ("time", "x"), name
    assert prof.sizes["time"] == nt
    np.testing.assert_allclose(prof["time"], np.arange(nt) * PISTON["dt_out"], atol=1e-12)
    lx = prof.attrs["lx"]
    assert prof.sizes["x"] == int(np.ceil(lx / 0.5))  # strips of 0.5 λ1 cover [0, L_x)
    field = open_group(piston_run, "field2d")
    assert field["count"].dims == ("time", "x", "y")
    np.testing.assert_array_equal(field["count"].sum("y"), prof["count"])
    diag = open_group(piston_run, "diagnostics")
    for name in ("kinetic_energy", "piston_work", "dissipated", "collisions", "inelastic_collisions", "events",
                 "wall_seconds"):
        assert diag[name].dims == ("time",)
    with h5py.File(piston_run) as f:
        assert sorted(f["snapshots"]) == ["0", "1"]  # 7 > t_end is skipped
        np.testing.assert_allclose(f.attrs["snapshots_written"], [0.3, 0.9])
    snap = open_group(piston_run, "snapshots/1")
    assert snap["x"].dims == ("disk",) and snap.sizes["disk"] == PISTON["n"]
    assert snap.attrs["time"] == pytest.approx(0.9)
    assert snap["x"].min() > 0 and snap["x"].max() < lx - 0.9 * PISTON["up"]  # piston frame


def test_provenance_and_run_statistics(piston_run):
    a = provenance(piston_run)
    assert a["engine"] == "granular-md"
    for flag in ("n", "eta", "ly", "eps", "ustar", "up", "t_therm", "t_end", "dt_out", "dx", "snapshots", "walls",
                 "seed", "tc", "cell_size"):
        assert flag in a, flag
    for stat in ("d", "lx", "n_events", "events_per_second", "n_collisions", "collisions_per_second",
                 "wall_seconds", "cell_size_initial", "cell_size_final", "git_commit", "version"):
        assert stat in a, stat
    assert a["d"] == pytest.approx(0.039028, rel=1e-4)  # SPEC section 1 at η1 = 0.012
    assert a["lx"] == pytest.approx(PISTON["n"] / (10.030640 * PISTON["ly"]), rel=1e-6)
    assert a["cell_size"] == 0 and a["cell_size_initial"] >= a["d"]  # the flag as given (0: auto), the side used
    assert a["n_collisions"] > 0 and a["collisions_per_second"] > 0 and a["wall_seconds"] > 0
    assert a["max_overlap"] < 1e-9 * a["d"]


def test_energy_balance_at_every_sample(piston_run):
    d = open_group(piston_run, "diagnostics")
    ke = d["kinetic_energy"].values
    balance = (ke - ke[0]) - (d["piston_work"].values - d["dissipated"].values)
    assert np.max(np.abs(balance) / ke) < 1e-9
    assert d["dissipated"].values[-1] > 0.01 * ke[-1]  # the balance is not trivially satisfied
    assert d["piston_work"].values[-1] > ke[0]


def test_strip_tallies_add_up_to_diagnostics(piston_run):
    prof, diag = open_group(piston_run, "profiles"), open_group(piston_run, "diagnostics")
    for strip, total in (("collisions", "collisions"), ("inelastic_collisions", "inelastic_collisions"),
                         ("dissipation", "dissipated")):
        per_interval = prof[strip].sum("x").values[1:]
        np.testing.assert_allclose(per_interval, np.diff(diag[total].values), rtol=1e-9, atol=1e-9)
    assert (prof["inelastic_collisions"] <= prof["collisions"]).all()


def test_density_counts_every_disk_in_the_strips_inside_the_box(piston_run):
    # Σ_k ρ_k/ρ1 · n1 · L_y · (width of strip k inside the box, the last one partial: the far wall is
    # at x' = L_x - u_p t in the piston frame) = N at every sample: mass, and the partial strip's area.
    prof = open_group(piston_run, "profiles")
    width = np.clip(prof.attrs["lx"] - PISTON["up"] * prof["time"] - (prof["x"] - 0.25), 0.0, 0.5)
    assert ((width > 0) & (width < 0.5)).sum("x").min() == 1  # one partial strip at every sample
    total = (prof["density"] * prof.attrs["n1"] * PISTON["ly"] * width).sum("x")
    np.testing.assert_allclose(total, PISTON["n"], rtol=1e-9)


def test_strips_beyond_the_far_wall_are_empty(piston_run):
    prof = open_group(piston_run, "profiles")
    last = prof.isel(time=-1)
    beyond = prof["x"] - 0.25 >= prof.attrs["lx"] - PISTON["up"] * PISTON["t_end"]
    assert int(beyond.sum()) >= 30
    assert (last["count"][beyond] == 0).all() and (last["density"][beyond] == 0).all()
    for name in ("ux", "T", "p", "pxx"):
        assert np.isnan(last[name][beyond]).all(), name
    # the collisional tallies too: collisions are tallied at the contact point in the piston frame
    for name in ("collisions", "inelastic_collisions", "dissipation", "sum_virial_xx", "sum_virial_yy"):
        assert (last[name][beyond] == 0).all(), name
    assert float(last["collisions"].sum()) > 0
    # ahead of the shock the gas is undisturbed: ρ/ρ1 ≈ 1, u ≈ -u_p in the piston frame, T/T1 ≈ 1
    ahead = (prof["x"] > 12) & (prof["x"] < prof.attrs["lx"] - PISTON["up"] * PISTON["t_end"] - 1)
    assert float(last["density"][ahead].mean()) == pytest.approx(1.0, abs=0.05)
    assert float(last["ux"][ahead].mean()) == pytest.approx(-PISTON["up"], abs=0.1)
    assert float(last["T"][ahead].mean()) == pytest.approx(1.0, abs=0.1)


def test_same_seed_same_bytes_other_seed_other_run(bin_dir, tmp_path):
    flags = dict(n=1500, ly=5, eps=0.95, ustar=10, up=20, t_therm=1, t_end=0.5, snapshots="0.3", timing="off")
    # the same --out text in three directories: the output path is itself a recorded parameter
    paths = {}
    for sub, seed in (("a", 1), ("b", 1), ("c", 2)):
        (tmp_path / sub).mkdir()
        run_md(bin_dir, "run.h5", seed=seed, cwd=tmp_path / sub, **flags)
        paths[sub] = tmp_path / sub / "run.h5"
    a, b, c = paths["a"], paths["b"], paths["c"]
    assert filecmp.cmp(a, b, shallow=False)
    with h5py.File(a) as fa, h5py.File(c) as fc:
        assert not np.array_equal(fa["snapshots/0/x"][:], fc["snapshots/0/x"][:])
        assert fa.attrs["wall_seconds"] == 0.0


@pytest.mark.parametrize("args, flag", [
    (["--eps", "1.5"], "--eps"),
    (["--eps", "0"], "--eps"),
    (["--eta", "0.95"], "--eta"),
    (["--eta", "0.6", "--up", "0"], "--eta"),  # beyond the set-up's random addition (it blamed --up, or failed late)
    (["--eta", "0.5", "--n", "5000", "--up", "0"], "--eta"),  # RSA jams between walls 3.45 d apart (found by trying)
    (["--n", "-5"], "--n"),
    (["--n", "abc"], "--n"),
    (["--ustar", "-1"], "--ustar"),
    (["--dt-out", "0"], "--dt-out"),
    (["--t-end", "0.1", "--dt-out", "1"], "--dt-out"),  # the run would stop at t = 0 (it once did, silently)
    (["--walls", "sticky"], "--walls"),
    (["--snapshots", "1,x"], "--snapshots"),
    (["--snapshots", "0.3,1,0.3"], "--snapshots"),  # a repeated time
    (["--snapshots", "1,,2"], "--snapshots"),  # an empty item (CLI11 alone drops it)
    (["--cell-size", "0.01"], "--cell-size"),
    (["--walls", "periodic", "--cell-size", "4"], "--cell-size"),  # 17.2 / 4: 4 rows, periodic needs 5
    (["--walls", "periodic", "--ly", "0.15"], "--ly"),  # 3.8 d: fewer than 5 diameters
    (["--dx", "20"], "--dx"),  # wider than L_y
    (["--dx", "0.001"], "--dx"),  # a density field of many GiB
    (["--n", "600000000"], "--n"),  # beyond the queue's 2^29
    (["--up", "200"], "--up"),
    (["--bogus", "1"], "--bogus"),
])
def test_bad_flags_stop_with_one_line(bin_dir, tmp_path, args, flag):
    out = tmp_path / "x.h5"
    r = run([bin_dir / "granular-md", "--out", out, *args])
    assert r.returncode != 0
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and flag in lines[0], r.stderr
    assert not out.exists()


@pytest.mark.parametrize("typo, meant", [("--etaa", "--eta"), ("--t_end", "--t-end"), ("--sed", "--seed")])
def test_a_misspelt_flag_gets_the_nearest_one(bin_dir, tmp_path, typo, meant):
    r = run([bin_dir / "granular-md", "--out", tmp_path / "x.h5", typo, "1"])
    assert r.returncode == 2 and f"(did you mean {meant}?)" in r.stderr, r.stderr
    r = run([bin_dir / "granular-md", "--out", tmp_path / "x.h5", "--nonsense", "1"])  # nothing near: no hint
    assert r.returncode == 2 and "did you mean" not in r.stderr


def test_unwritable_output(bin_dir, tmp_path):
    r = run([bin_dir / "granular-md", "--out", tmp_path / "missing" / "x.h5"])
    assert r.returncode != 0 and "--out" in r.stderr and len(r.stderr.strip().splitlines()) == 1
    # a directory where no file can be created (access() says yes to root): refused before the run
    r = run([bin_dir / "granular-md", "--out", "/proc/x.h5"])
    assert r.returncode == 2 and "--out" in r.stderr and len(r.stderr.strip().splitlines()) == 1, r.stderr


@pytest.mark.parametrize("engine", ["granular-md", "granular-continuum"])
def test_an_output_path_that_is_no_regular_file_is_left_alone(bin_dir, tmp_path, engine):
    # The finished file is renamed over --out: it had replaced a FIFO, a symbolic link (not its
    # target), and as root /dev/null itself, with an HDF5 file.
    fifo, link = tmp_path / "f.h5", tmp_path / "l.h5"
    os.mkfifo(fifo)
    link.symlink_to(tmp_path / "target.h5")
    for out, kind in ((fifo, "FIFO"), (link, "symbolic link"), (Path("/dev/null"), "device")):
        r = run([bin_dir / engine, "--out", out, "--t-end", "0.1", "--dt-out", "0.1"], cwd=tmp_path)
        lines = r.stderr.strip().splitlines()
        assert r.returncode == 2 and len(lines) == 1 and "--out" in lines[0] and kind in lines[0], r.stderr
    assert fifo.is_fifo() and link.is_symlink() and not (tmp_path / "target.h5").exists()
    assert Path("/dev/null").is_char_device()
    # a link where the writer's temporary (name.tmp-<its pid>) goes: refused, neither followed nor opened
    r = subprocess.run(["bash", "-c", 'ln -s "$1/elsewhere" "$1/t.h5.tmp-$$"; exec "$0" --out "$1/t.h5" --t-end 0.1 '
                        '--dt-out 0.1', bin_dir / engine, tmp_path], capture_output=True, text=True)
    assert r.returncode == 2 and "the writer's temporary file, exists and is not a regular file" in r.stderr, r.stderr
    assert not (tmp_path / "elsewhere").exists()
    for p in tmp_path.glob("t.h5.tmp-*"):
        p.unlink()
    # a name whose temporary file (name.tmp-<pid>) would be too long: refused before the run
    r = run([bin_dir / engine, "--out", tmp_path / ("a" * 250 + ".h5")], cwd=tmp_path)
    assert r.returncode == 2 and "--out: file name too long" in r.stderr, r.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["f.h5", "l.h5"]


def test_snapshots_written_in_the_order_of_their_groups(bin_dir, tmp_path):
    # Times given out of order (one after t_end): /snapshots/<i> are in time order, and so is the
    # list of times written. The thermalisation's samples (not stored) do not count against the
    # density field's size.
    # (2D bins of 0.05: 320 KB a sample; counting the 15,000 samples of thermalisation too, the
    # field would have been 4.8 GB and the run refused, while the run stores 11 samples)
    out = run_md(bin_dir, tmp_path / "s.h5", n=2000, ly=5, dx=0.05, t_therm=15, t_end=0.01, dt_out=0.001,
                 snapshots="0.006,0.002,5,0.004", timing="off")
    with h5py.File(out) as f:
        times = [f[f"snapshots/{i}"].attrs["time"] for i in range(3)]
        np.testing.assert_allclose(times, [0.002, 0.004, 0.006])
        np.testing.assert_allclose(f.attrs["snapshots_written"], times)
    assert not list(tmp_path.glob("*.tmp-*"))  # the --out check's probe file is gone


def test_killed_run_leaves_no_finished_file(bin_dir, tmp_path):
    out = tmp_path / "killed.h5"
    proc = subprocess.Popen([str(bin_dir / "granular-md"), "--n", "30000", "--t-end", "6", "--progress", "off",
                             "--out", str(out)], stderr=subprocess.DEVNULL)
    time.sleep(0.5)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert not out.exists()


def test_strip_moments_and_density_field_are_those_of_the_snapshot_disks(piston_run):
    # The sampler's raw moments and 2D counts, rebuilt independently from the disks of each snapshot
    # (taken at a sample time): x' binned into 0.5 λ1 strips from the piston face, y into 0.5 λ1 rows.
    prof, field = open_group(piston_run, "profiles"), open_group(piston_run, "field2d")
    half = 0.25
    x_edges = np.append(prof["x"].values - half, prof["x"].values[-1] + half)
    y_edges = np.append(field["y"].values - half, field["y"].values[-1] + half)
    for k in ("0", "1"):
        snap = open_group(piston_run, f"snapshots/{k}")
        sample = prof.sel(time=snap.attrs["time"], method="nearest")
        assert float(sample["time"]) == pytest.approx(snap.attrs["time"], abs=1e-12)
        x, vx, vy = snap["x"].values, snap["vx"].values, snap["vy"].values
        counts, _ = np.histogram(x, x_edges)
        np.testing.assert_array_equal(sample["count"], counts)
        for name, weight in (("sum_vx", vx), ("sum_vy", vy), ("sum_vxx", vx * vx), ("sum_vyy", vy * vy),
                             ("sum_vxy", vx * vy)):
            rebuilt, _ = np.histogram(x, x_edges, weights=weight)
            scale = np.abs(weight).max()
            np.testing.assert_allclose(sample[name], rebuilt, rtol=0, atol=1e-12 * scale * len(x), err_msg=name)
        grid, _, _ = np.histogram2d(x, snap["y"].values, [x_edges, y_edges])
        np.testing.assert_array_equal(field["count"].sel(time=sample["time"]), grid)


def test_measured_pressure_rebuilt_from_raw_sums_is_the_engines(piston_run):
    # analysis.ensemble.measured_pressure on one member's raw moments and virial sums (Δt = Δt_out,
    # the strip area inside the box) must give the engine's own p and p_xx, strip by strip.
    from analysis import closures, ensemble
    prof = open_group(piston_run, "profiles")
    a = prof.attrs
    p1 = closures.pressure_unit(a["eta"])
    assert p1 == pytest.approx(a["p1"], rel=1e-12)
    dt = ensemble.sample_intervals(prof.time, a["dt_out"], a["t_therm"])
    rebuilt = ensemble.measured_pressure(prof, ensemble.strip_areas(prof, a), dt, p1)
    for name in ("p", "pxx"):
        engine = prof[name]
        assert (rebuilt[name].isnull() == engine.isnull()).all()
        np.testing.assert_allclose(rebuilt[name], engine, rtol=1e-10, atol=1e-12)


@pytest.mark.parametrize("t_therm", [0, 0.03])
def test_first_sample_pressure_uses_the_thermalisation_it_had(bin_dir, tmp_path, t_therm):
    # t_0's tally interval is the last Δt_out of thermalisation, or all of it if shorter: none at
    # t_therm = 0 (p NaN at t = 0 in every strip, not its kinetic part alone), 0.03 of 0.05 here.
    from analysis import closures, ensemble
    out = run_md(bin_dir, tmp_path / "t0.h5", n=2000, eta=0.3, ly=200, dx=2, up=0, t_therm=t_therm,
                 t_end=0.2, dt_out=0.05, snapshots=9, timing="off")
    prof = open_group(out, "profiles").isel(x=slice(0, -1))  # (the last strip reaches the far wall)
    a = prof.attrs
    first = prof.p.isel(time=0)
    assert bool(first.isnull().all()) == (t_therm == 0)
    assert bool(prof.p.isel(time=slice(1, None)).notnull().all())
    p1 = closures.pressure_unit(a["eta"])
    dt = ensemble.sample_intervals(prof.time, a["dt_out"], a["t_therm"])
    rebuilt = ensemble.measured_pressure(prof, ensemble.strip_areas(prof, a), dt, p1)
    np.testing.assert_allclose(rebuilt.p, prof.p, rtol=1e-10)  # (with Δt_out at t_0: 0.6x the virial)


def test_collisions_with_an_impulse_below_round_off_do_not_loop(bin_dir, tmp_path):
    # ε = 1e-300 in a narrow channel: a grazing hit (g_n ≈ 6e-16 at |v| ≈ 16) changes no velocity,
    # and the pair was found "approaching" at contact again and again (the run stopped after 1e8
    # zero-time events). The partner is left out of the re-prediction; the run completes, balances
    # its energy to round-off and has no overlap.
    out = run_md(bin_dir, tmp_path / "grazing.h5", n=300, ly=2, t_end=0.1, eps=1e-300, timing="off")
    with h5py.File(out) as f:
        d = f["diagnostics"]
        ke, w, q = (d[k][:] for k in ("kinetic_energy", "piston_work", "dissipated"))
        assert np.max(np.abs(ke - ke[0] - (w - q))) < 1e-9 * ke[0]
        assert f.attrs["max_overlap"] < 1e-9 * f.attrs["d"]
        assert f.attrs["n_inelastic_collisions"] > 0


def test_inelastic_collapse_stops_promptly_and_names_the_tc_model(bin_dir, tmp_path):
    # u* = 0, ε = 0.8 behind a fast piston in a narrow channel: a chain of touching disks at the bottom
    # wall collapses near t = 0.49 (infinitely many collisions, the time creeping by ulps). The engine
    # stops within 2^22 events (seconds, not the minutes of 1e8 events at one time), with one line
    # naming --tc, and writes nothing; with the TC model the same run completes.
    flags = dict(n=3000, ly=5, ustar=0, eps=0.8, up=55, t_end=1.05, timing="off")
    out = tmp_path / "collapse.h5"
    cmd = [bin_dir / "granular-md", "--progress", "off", "--out", out]
    for k, v in flags.items():
        cmd += ["--" + k.replace("_", "-"), str(v)]
    r = run(cmd)
    lines = r.stderr.strip().splitlines()
    assert r.returncode == 1 and len(lines) == 1 and "--tc" in lines[0] and "stuck at t = 0.49" in lines[0], r.stderr
    assert not out.exists() and not list(tmp_path.glob("*.tmp*"))
    run_md(bin_dir, tmp_path / "tc.h5", tc=1e-5, **flags)

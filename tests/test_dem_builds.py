"""The builds at the smoke scale through the real `yade`: every disc's mass and radius, the columns, the
membrane, the plate, the single loading and the radius expansion."""
import json
import os
import re

import pytest

from tests.conftest import REPO, read_csv, script, write_nominal_config, yade

# every test here runs YADE (make test-fast leaves them out)
pytestmark = pytest.mark.dem


# ----------------------------------------------------------------------------- diagnostics of the build
def quick_build_state(build, packing, config, tmp_path, extra=()):
    """A short smoke build of case D with ``columns.build`` = ``build`` (few settle steps, one drift
    window; ``extra``: more --set values) and its state dump; returns the dump's directory."""
    settings = ["--set", "columns.build=" + build, "--set", "dem.settle_steps=200",
                "--set", "dem.zero_load_drift_max_windows=1"] + sum((["--set", e] for e in extra), [])
    res = yade(script("build"), "--config", config, "--scale", "smoke", "--case", "D", "--packing", packing,
               *settings, "--out", str(tmp_path / "b"))
    assert res.returncode == 0, res.stderr[-3000:]
    res = yade(script("build_state"), "--config", config, "--scale", "smoke", "--case", "D", *settings,
               "--from-built", str(tmp_path / "b" / "built.yade.gz"), "--out", str(tmp_path))
    assert res.returncode == 0, res.stderr[-3000:]
    return str(tmp_path)


def packed_radii_mm(packing):
    """The sorted radii (mm) of a packing file (SpherePack.save: x y z r per line)."""
    return sorted(float(p.split()[3]) * 1000 for p in open(packing)
                  if p.strip() and not p.startswith("#") and len(p.split()) >= 4)


def test_every_disc_of_a_build_weighs_its_own_area(built_D, nominal_config, tmp_path):
    """The mass of every disc is its density times its own area times t (the chain and the
    aggregate: times their inertia scale, their weight kept), also for sand discs shrunk at a
    column's edge; the region table of the ground state is made from the dump."""
    res = yade(script("build_state"), "--config", nominal_config, "--scale", "smoke", "--case", "D", "--from-built", built_D, "--out", str(tmp_path))
    assert res.returncode == 0, res.stderr[-3000:]
    import pandas as pd
    from analysis import ground_state
    discs, contacts, info = ground_state.read_state(str(tmp_path))
    # the default build's membrane runs through sand and aggregate discs: no encasement material
    expected = {"sand", "aggregate"} if info["column_build"] == "encased_membrane" else {"sand", "aggregate", "encasement"}
    assert set(discs["material"]) == expected
    weight, inertia = ground_state.disc_mass_errors(discs, info)
    assert weight < 1e-5 and inertia < 1e-5, "mass off its area by %.3g (weight), %.3g (inertia)" % (weight, inertia)
    table = ground_state.region_table(discs, contacts, info)
    assert list(table["region"]) == list(ground_state.REGIONS)
    assert table["area_fraction"].between(0.3, 0.91).all(), table
    assert (table["sigma_v_kPa"] > 0).all() and isinstance(table, pd.DataFrame)


def test_a_single_loading_goes_up_and_down_through_tenths_of_the_load(built_D, nominal_config, tmp_path):
    ramp = 200
    res = yade(script("single_loading"), "--config", nominal_config, "--scale", "smoke", "--case", "D", "--from-built", built_D,
               "--ramp-steps", str(ramp), "--out", str(tmp_path))
    assert res.returncode == 0, res.stderr[-3000:]
    rows = read_csv(os.path.join(str(tmp_path), "single_loading.csv"))
    assert [r["phase"] for r in rows] == ["start"] + ["loading"] * 10 + ["unloading"] * 10 + ["rest"]
    start, rows = rows[0], rows[1:]
    assert float(start["plate_force_N"]) == 0.0 and float(start["settlement_peak_mm"]) == pytest.approx(0.0, abs=1e-9)
    forces = [float(r["plate_force_N"]) for r in rows]
    # the force engine sets the force of a step from the time at its start: a record after n steps
    # of the ramp reads the force of step n - 1
    assert all(abs(forces[k] - 1500.0 * ((k + 1) * ramp // 10 - 1) / ramp) < 1e-6 for k in range(10)), forces[:10]
    assert forces[-1] < 1e-6
    summary = json.load(open(os.path.join(str(tmp_path), "single_loading.json")))
    assert summary["complete"] and summary["ramp_steps"] == ramp and summary["rest_steps"] == ramp // 5
    assert summary["settlement_peak_mm"] > summary["settlement_at_tenth_mm"] > 0
    assert summary["max_inertial_number"] > 0
    settlements = [float(r["settlement_peak_mm"]) for r in rows]
    assert summary["settlement_max_mm"] == pytest.approx(max(settlements), abs=1e-9)
    assert summary["settlement_recovered_mm"] == pytest.approx(max(settlements) - settlements[-1], abs=1e-9)
    # (a ramp of 200 steps is a blow, not a slow loading: the plate may leave the ground for a moment)
    assert all(int(r["plate_contacts"]) >= 0 for r in rows) and max(int(r["plate_contacts"]) for r in rows) >= 1
    assert summary["plate_contacts_peak"] == int(rows[9]["plate_contacts"])
    # n of the load alone: the head stresses' increments from the start row to the peak
    peak = rows[9]
    d_soil = float(peak["soil_stress_kPa"]) - float(start["soil_stress_kPa"])
    if d_soil > 0:
        assert summary["stress_ratio_increment_peak"] == pytest.approx(
            (float(peak["pile_stress_kPa"]) - float(start["pile_stress_kPa"])) / d_soil, rel=1e-9)
    assert summary["pile_stress_start_kPa"] == pytest.approx(float(start["pile_stress_kPa"]), rel=1e-12)


def test_a_material_swap_column_removes_no_sand(smoke_packing, nominal_config, tmp_path):
    """The reference column: the footprint's sand discs become aggregate; none is erased or shrunk by
    the build of the column, and there is no chain. Compacted at installation
    (`columns.installation_expansion`), the column's discs, and only they, grow by that radial strain
    (the sand's kept radii are the uncompacted build's check too: it skips the growth)."""
    expansion = 0.004
    settings = ["--set", "columns.build=material_swap", "--set", "dem.settle_steps=200",
                "--set", "dem.zero_load_drift_max_windows=1",
                "--set", "columns.installation_expansion=%g" % expansion]
    res = yade(script("build"), "--config", nominal_config, "--scale", "smoke", "--case", "D", "--packing", smoke_packing,
               *settings, "--out", str(tmp_path / "b"))
    assert res.returncode == 0, res.stderr[-3000:]
    res = yade(script("build_state"), "--config", nominal_config, "--scale", "smoke", "--case", "D", *settings,
               "--from-built", str(tmp_path / "b" / "built.yade.gz"), "--out", str(tmp_path))
    assert res.returncode == 0, res.stderr[-3000:]
    from analysis import ground_state
    discs, _, info = ground_state.read_state(str(tmp_path))
    packed = [line.split() for line in open(smoke_packing) if line.strip() and not line.startswith("#")]
    packed = [p for p in packed if len(p) >= 4]
    assert len(discs) == len(packed), "%d discs in the build, %d in the packing" % (len(discs), len(packed))
    assert set(discs["material"]) == {"sand", "aggregate"}
    # every disc keeps its packed radius (state_discs.csv holds them to 1e-6 mm), the column's
    # grown by (1 + expansion); the build appends the packing's discs first, in its order
    import numpy as np
    packed_r = np.array([float(p[3]) * 1000 for p in packed])
    for material, factor in (("sand", 1.0), ("aggregate", 1.0 + expansion)):
        sub = discs[discs["material"] == material]
        r0 = packed_r[sub["id"].to_numpy() - discs["id"].min()]
        assert np.abs(sub["r_mm"].to_numpy() - factor * r0).max() < 1e-5, material
    aggregate = discs[discs["material"] == "aggregate"]
    assert len(aggregate) > 0 and info["column_build"] == "material_swap"
    weight, inertia = ground_state.disc_mass_errors(discs, info)
    assert weight < 1e-5 and inertia < 1e-5


@pytest.mark.parametrize("job, args, named", [
    ("single_loading", ["--ramp-steps", "5"], "--ramp-steps 5"),
    ("creep_test", ["--hold-steps", "10"], "--hold-steps 10"),
    ("load", ["--cycles", "0"], "--cycles 0"),
])
def test_each_job_refuses_a_bad_argument_before_building(job, args, named, smoke_packing, nominal_config, tmp_path):
    out = tmp_path / "out"
    res = yade(script(job), "--config", nominal_config, "--scale", "smoke", "--case", "D", "--packing", smoke_packing,
               "--out", str(out), *args)
    assert res.returncode == 2, res.stderr[-2000:]
    assert named in res.stderr and "must be" in res.stderr, res.stderr[-2000:]
    assert not out.exists(), "a refused job wrote %s" % sorted(os.listdir(out))


def test_a_frictionless_first_deposit_is_better_connected(smoke_packing, nominal_config, tmp_path):
    """packing.deposit: frictionless_first settles the grown packing frictionless under gravity before
    friction holds it, as the biaxial samples are compacted: more contacts than the frictional deposit
    of the same seed (both under the config's contact law), at least as dense."""
    text = open(nominal_config).read()
    old = "  deposit: frictional"
    assert text.count(old) == 1, "config.yaml no longer says '%s'" % old
    config = tmp_path / "config.yaml"
    config.write_text(text.replace(old, "  deposit: frictionless_first"))
    out = str(tmp_path / "seed1.txt")
    res = yade(os.path.join(REPO, "yade_scripts", "packing.py"), "--config", str(config), "--scale", "smoke",
               "--seed", "1", "--out", out)
    assert res.returncode == 0, res.stderr[-3000:]
    frictional, frictionless = json.load(open(smoke_packing + ".json")), json.load(open(out + ".json"))
    assert frictionless["mean_coordination"] > frictional["mean_coordination"] + 0.2, (frictional, frictionless)
    assert frictionless["area_fraction"] >= frictional["area_fraction"] - 0.005


@pytest.mark.parametrize("build", ["encased_in_place"])
def test_a_build_that_resizes_sand_gives_every_disc_its_own_mass(build, smoke_packing, nominal_config, tmp_path):
    """The builds that clear room for the chain shrink (and, in place, move) the sand discs at the
    column's edge: each must weigh its own new area (it kept its old mass once, up to 16 times).
    `encased_in_place` here (its search for the discs is clear_sand's too); `encased` passes it as
    well (`-k resizes` with "encased" added), left out of the suite for its time."""
    from analysis import ground_state
    discs, _, info = ground_state.read_state(quick_build_state(build, smoke_packing, nominal_config, tmp_path))
    assert info["column_build"] == build and set(discs["material"]) == {"sand", "aggregate", "encasement"}
    packed = packed_radii_mm(smoke_packing)
    sand = sorted(discs[discs["material"] != "encasement"]["r_mm"])
    assert sand[0] < packed[0] - 1e-3, "no sand disc was made smaller: the resize is not exercised"
    weight, inertia = ground_state.disc_mass_errors(discs, info)
    assert weight < 1e-5 and inertia < 1e-5, "mass off its area by %.3g (weight), %.3g (inertia)" % (weight, inertia)


def test_the_membrane_moves_resizes_and_re_materials_no_disc(built_D, smoke_packing, nominal_config, tmp_path):
    """encased_membrane (the default) is the material swap's column plus springs: every disc keeps its
    radius and its own material; the springs link every second disc of each column's path, with
    the sheet's J split over two strings, and are not counted as contacts."""
    res = yade(script("build_state"), "--config", nominal_config, "--scale", "smoke", "--case", "D",
               "--from-built", built_D, "--out", str(tmp_path))
    assert res.returncode == 0, res.stderr[-3000:]
    from analysis import ground_state
    discs, contacts, info = ground_state.read_state(str(tmp_path))
    assert info["column_build"] == "encased_membrane"
    assert set(discs["material"]) == {"sand", "aggregate"}
    packed = packed_radii_mm(smoke_packing)
    assert len(discs) == len(packed)
    assert max(abs(a - b) for a, b in zip(sorted(discs["r_mm"]), packed, strict=True)) < 1e-5
    weight, inertia = ground_state.disc_mass_errors(discs, info)
    assert weight < 1e-5 and inertia < 1e-5
    springs = contacts[contacts["kind"] == "spring"]
    # each column's path of n discs carries n - 2 springs (j to j + 2), less the pairs already in
    # contact (built.json's membrane_gaps), each disc in one path
    built = json.load(open(os.path.join(os.path.dirname(built_D), "built.json")))["particles"]
    assert len(springs) > 0 and len(springs) + built["membrane_gaps"] == built["membrane_path"] - 2 * len(info["column_x_mm"])
    # a spring spans two discs that need not touch: as long as two grains at least
    radius = discs.set_index("id")["r_mm"]
    span = (springs["lx_mm"] ** 2 + springs["ly_mm"] ** 2) ** 0.5
    reach = radius.loc[springs["id1"]].to_numpy() + radius.loc[springs["id2"]].to_numpy()
    assert (span > 0.9 * reach).mean() > 0.9
    # the springs are no contacts: the coordination is the one of the same dump without them
    with_springs = ground_state.region_table(discs, contacts.assign(kind="disc"), info)
    without = ground_state.region_table(discs, contacts, info)
    assert (with_springs.set_index("region")["coordination"]["column"]
            > without.set_index("region")["coordination"]["column"])


def test_the_grain_encasement_moves_and_resizes_no_disc(smoke_packing, nominal_config, tmp_path):
    """encased_grains makes its chain of the packing's own discs: every radius kept."""
    from analysis import ground_state
    discs, _, info = ground_state.read_state(quick_build_state("encased_grains", smoke_packing, nominal_config,
                                                               tmp_path))
    assert info["column_build"] == "encased_grains"
    packed = packed_radii_mm(smoke_packing)
    assert len(discs) == len(packed)
    assert max(abs(a - b) for a, b in zip(sorted(discs["r_mm"]), packed, strict=True)) < 1e-5

def test_a_zero_load_hold_continues_the_builds_drift_check(built_D, nominal_config, tmp_path):
    """creep_test.py --zero-load: no force on the plate, its weight alone, for windows of the build's
    drift check; the built D stays within the build's drift limit in every window, and the table of
    validation.zero_load_drift reads it (a loaded hold would settle by tenths of a millimetre)."""
    out = str(tmp_path / "hold")
    res = yade(script("creep_test"), "--config", nominal_config, "--scale", "smoke", "--case", "D",
               "--from-built", built_D, "--steps-per-cycle", "1000", "--zero-load", "--hold-steps", "3000",
               "--out", out)
    assert res.returncode == 0, res.stderr[-3000:]
    info = json.load(open(os.path.join(out, "creep.json")))
    assert info["held_force_N"] == 0.0
    import pandas as pd
    rows = pd.read_csv(os.path.join(out, "creep.csv"))
    assert (rows["plate_force_N"].abs() < 1e-9).all()
    from validation.zero_load_drift import drift_table
    row = drift_table([out], 1000).iloc[0]
    assert row["windows"] == 3
    from gesc.config import load_config
    limit = load_config(nominal_config, "smoke")["dem"]["zero_load_drift_limit_mm"]
    assert abs(row["first_window_mm"]) < limit and abs(row["largest_later_window_mm"]) < limit, row


def test_the_plate_is_placed_on_the_highest_disc_under_it_of_any_kind(smoke_packing, nominal_config, tmp_path):
    """A column that reaches the surface (no cushion, as in Balaam & Booker's cell) and spans nearly
    the whole plate has aggregate discs at the surface: the plate must rest on them, not be set at the
    top of the few sand discs beside them and kick the ground (set there, it kicks this build to 14.7 m/s)."""
    import yaml
    raw = yaml.safe_load(open(nominal_config))
    raw["cases"]["D"].update(column_radius_mm=140.0, column_length_mm=float(raw["model"]["height_mm"]))
    config = str(tmp_path / "config.yaml")
    yaml.safe_dump(raw, open(config, "w"), sort_keys=False)
    sets = ["model.cushion_thickness_mm=0", "columns.count_under_plate=1", "columns.build=material_swap",
            "dem.settle_steps=200", "dem.zero_load_drift_max_windows=1"]
    res = yade(script("build"), "--config", config, "--scale", "smoke", "--case", "D", "--packing", smoke_packing,
               *sum((["--set", s] for s in sets), []), "--out", str(tmp_path / "b"))
    assert res.returncode == 0, res.stderr[-3000:]
    placed = [line for line in res.stderr.splitlines() if "plate placed" in line]
    assert len(placed) == 1, res.stderr[-3000:]
    speed = float(re.search(r"max speed ([0-9.eE+-]+) m/s", placed[0]).group(1))
    assert speed < 0.05, placed[0]


def test_hoop_ties_pull_the_column_in_as_its_sheet_would(tmp_path):
    """membrane.hoop_ties (tests/yade/hoop_tie_check.py): each left-edge disc tied to the right-edge disc
    nearest in height, at zero force when made; the right edge moved out by u is pulled back by
    J t H u / (2 r^2) in all (the radial pressure J u / r^2 of the hoop tension over the edge's
    height H; each tie's share by its inclination), and moved in it is pushed out as much."""
    out = str(tmp_path / "ties.json")
    res = yade(os.path.join(REPO, "tests", "yade", "hoop_tie_check.py"), out)
    assert res.returncode == 0, res.stderr[-3000:]
    r = json.load(open(out))
    left, right = r["left"], r["right"]
    # the middle left disc (y 103 mm) is nearer the lower right one (100.5) than the upper (106)
    assert [tuple(p) for p in r["pairs"]] == [(left[0], right[0]), (left[1], right[0]), (left[2], right[1])]
    # each tie stands for the left edge's height halfway to its neighbours (1.5, 3.75, 2.25 mm of
    # the 7.5); a tie inclined at theta gives the edge's x motion k cos^2(theta)
    ly, ry, w = (0.10, 0.103, 0.1075), (0.1005, 0.106), 2 * r["radius_m"]
    heights = (0.0015, 0.00375, 0.00225)
    assert sum(heights) == pytest.approx(r["left_height_m"])
    k_total = sum(r["J_N_per_m"] * r["thickness_m"] * h / (2 * r["radius_m"] ** 2) * w ** 2 / (w ** 2 + (y - ry[j]) ** 2)
                  for h, y, j in zip(heights, ly, (0, 0, 1), strict=True))
    rest, out_row, in_row = r["rows"]
    assert abs(rest["force_on_right_x_N"]) < 1e-9 * k_total
    assert out_row["force_on_right_x_N"] == pytest.approx(-k_total * out_row["moved_out_m"], rel=1e-6)
    assert in_row["force_on_right_x_N"] == pytest.approx(-k_total * in_row["moved_out_m"], rel=1e-6)


def test_a_build_with_hoop_ties_dumps_them_across_each_column(smoke_packing, nominal_config, tmp_path):
    """`columns.hoop: ties`: the state dump writes the ties as kind ``tie``, each from a membrane disc
    left of its column's centre to one right of it at about its height (most within a grain); they count in no disc's
    coordination, and analysis.bulge reads their radial pressure."""
    import numpy as np
    from analysis import bulge, ground_state
    discs, contacts, info = ground_state.read_state(
        quick_build_state("encased_membrane", smoke_packing, nominal_config, tmp_path, ["columns.hoop=ties"]))
    ties = contacts[contacts["kind"] == "tie"]
    assert len(ties) > 0 and (contacts["kind"] == "spring").any()
    x = discs.set_index("id")["x_mm"]
    xs = np.asarray(info["column_x_mm"])
    x1, x2 = x.loc[ties["id1"]].to_numpy(), x.loc[ties["id2"]].to_numpy()
    centre = xs[np.abs(0.5 * (x1 + x2)[:, None] - xs[None, :]).argmin(axis=1)]
    assert ((x1 - centre) * (x2 - centre) < 0).all(), "a tie that does not cross its column"
    # at about its height: within two of the largest grains (a foot's tie leans to the right edge's lowest disc)
    assert (ties["ly_mm"].abs() < 4 * max(info["sand_radius_mm"])).all()
    assert ties["ly_mm"].abs().median() < max(info["sand_radius_mm"])
    pressure, n, _ = bulge.hoop_tie_pressure(contacts, info)
    assert n == len(ties) and np.isfinite(pressure)
    counted = ground_state.region_table(discs, contacts, info)
    without = ground_state.region_table(discs, contacts[contacts["kind"] != "tie"], info)
    assert counted["coordination"].tolist() == without["coordination"].tolist()


def test_the_radius_expansion_grows_the_sand_to_the_stated_porosity(smoke_packing, tmp_path):
    # PFC2D's generation (packing.deposit: radius_expansion): the radii are multiplied so that the
    # discs cover the stated fraction of the box, grown with friction; the frictional growth jams
    # looser, with fewer contacts, than the default frictionless deposit of the same count
    config = write_nominal_config(tmp_path)
    out = str(tmp_path / "expansion.txt")
    res = yade(os.path.join(REPO, "yade_scripts", "packing.py"), "--config", config, "--scale", "smoke", "--seed", "1",
               "--set", "packing.deposit=radius_expansion", "--set", "packing.expansion_area_fraction=0.80",
               "--out", out)
    assert res.returncode == 0, res.stderr[-3000:]
    stats = json.load(open(out + ".json"))
    dense = json.load(open(smoke_packing + ".json"))
    from gesc.config import area_fraction, load_config
    own = area_fraction(load_config(config, "smoke"))        # the count's own fraction of the box
    assert stats["deposit"] == "radius_expansion"
    assert stats["radius_multiplier"] == pytest.approx((0.80 / own) ** 0.5, rel=1e-9)
    # the discs above the levelled surface are removed: the fraction in place is at most the stated one
    assert 0.76 < stats["area_fraction"] <= 0.80 + 1e-6
    # grown with friction, it jams with fewer contacts than a frictionless deposit's 3.8 (quick:
    # 3.2-3.3 against 3.81, docs/methods.md); the smoke study's own deposit is frictional too
    assert stats["mean_coordination"] < 3.6 and dense["deposit"] == "frictional", (stats, dense)


def test_the_membrane_path_crosses_the_gaps_of_a_loose_line_of_discs(tmp_path):
    """membrane.grain_chain (tests/yade/grain_chain_gap_check.py): discs along a column's U, each
    0.6 radii from the next (nowhere in contact): the path goes through all of them in order, at a
    gap tolerance above 0.5 radii, where a search limited to half a radius finds none."""
    out = str(tmp_path / "chain.json")
    res = yade(os.path.join(REPO, "tests", "yade", "grain_chain_gap_check.py"), out)
    assert res.returncode == 0, res.stderr[-3000:]
    r = json.load(open(out))
    assert r["smallest_gap_radii"] > 0.5
    assert r["path"] == r["ids"] and r["sides"] == ["left", "bottom", "right"]
    assert 0.5 < r["tolerance"] <= 1.5
    assert "no path" in r["tight_search"]

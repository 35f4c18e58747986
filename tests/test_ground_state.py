"""The region table of a built ground (analysis/ground_state.py) on states with known answers."""
import json
import math

import numpy as np
import pandas as pd
import pytest

from analysis import ground_state as gs

R = 2.0          # mm, every disc of the square lattice
SHIFT = 1.0      # mm: no contact point on a region's edge
F = 3.0          # N, the normal force of every vertical contact
H_LATTICE = 10.0  # N, of every horizontal contact


def lattice_state(tmp_path, nx=60, ny=40):
    """A square lattice of touching equal discs filling a 240 x 160 mm box; vertical contacts carry F,
    horizontal ones H_LATTICE, every disc of density 2000 kg/m3 at t = 1 m, one column in the middle."""
    ids, rows = {}, []
    for j in range(ny):
        for i in range(nx):
            k = len(rows)
            ids[i, j] = k
            rows.append({"id": k, "material": "sand", "x_mm": SHIFT + R + 2 * R * i,
                         "y_mm": SHIFT + R + 2 * R * j, "r_mm": R})
    discs = pd.DataFrame(rows)
    mass = 2000 * math.pi * (R * 1e-3) ** 2 * 1.0
    discs["mass_kg"] = mass
    discs["weight_mass_kg"] = mass
    contacts = []
    for (i, j), a in ids.items():
        if (i + 1, j) in ids:
            contacts.append((a, ids[i + 1, j], "disc", SHIFT + 2 * R * i + 2 * R, SHIFT + R + 2 * R * j,
                             H_LATTICE, 0.0, 2 * R, 0.0))
        if (i, j + 1) in ids:
            contacts.append((a, ids[i, j + 1], "disc", SHIFT + R + 2 * R * i, SHIFT + 2 * R * j + 2 * R,
                             0.0, F, 0.0, 2 * R))
    contacts = pd.DataFrame(contacts, columns=["id1", "id2", "kind", "cx_mm", "cy_mm", "fx_N", "fy_N", "lx_mm", "ly_mm"])
    info = {"case": "D", "seed": 1, "scale": "test", "column_build": "material_swap", "width_mm": 2 * R * nx,
            "height_mm": 2 * R * ny, "cushion_thickness_mm": 20.0, "out_of_plane_thickness_mm": 1000.0,
            "plate_width_mm": 120.0, "plate_x_mm": R * nx, "gravity_m_per_s2": 9.81,
            "column_x_mm": [R * nx], "reference_column_x_mm": [R * nx], "column_radius_mm": 10.0,
            "column_length_mm": 100.0, "encasement_radius_mm": 1.0, "sand_radius_mm": [R, R],
            "aggregate_radius_mm": [R, R], "density_kg_m3": {"sand": 2000.0, "aggregate": 2000.0, "encasement": 1000.0},
            "mass_scale": {"sand": 1.0, "aggregate": 4.0, "encasement": 10.0}, "zero_load_drift_mm": 0.0,
            "complete": True}
    discs.to_csv(tmp_path / "state_discs.csv", index=False)
    contacts.to_csv(tmp_path / "state_contacts.csv", index=False)
    (tmp_path / "state.json").write_text(json.dumps(info))
    return gs.read_state(str(tmp_path))


def test_a_square_lattice_has_its_known_density_coordination_and_stresses(tmp_path):
    discs, contacts, info = lattice_state(tmp_path)
    table = gs.region_table(discs, contacts, info).set_index("region")
    # pi r^2 / (2r)^2 = pi/4 in every region whose edges fall between grid lines
    assert np.allclose(table["area_fraction"], math.pi / 4, atol=0.01), table["area_fraction"]
    # interior discs of a lattice have four contacts, none is a rattler
    assert table.loc["column", "coordination"] == pytest.approx(4.0)
    assert table["rattler_fraction"].max() == 0
    # Love-Weber: sigma_yy = F (2R) per contact, one vertical contact per (2R)^2 cell: F / (2R t)
    expected_v = F / (2 * R * 1e-3 * 1.0) / 1e3
    expected_h = H_LATTICE / (2 * R * 1e-3 * 1.0) / 1e3
    for region in ("column", "sand > 4 d"):
        assert table.loc[region, "sigma_v_kPa"] == pytest.approx(expected_v, rel=0.05)
        assert table.loc[region, "sigma_h_kPa"] == pytest.approx(expected_h, rel=0.05)
        assert table.loc[region, "K"] == pytest.approx(H_LATTICE / F, rel=0.07)


def test_rattlers_are_removed_until_none_is_left():
    # a chain 0-1-2 hanging off a well-connected disc 3 (three wall contacts): 0 has one contact and
    # goes first, then 1 has one left and goes, then 2; 3 stays
    discs = pd.DataFrame({"id": [0, 1, 2, 3]})
    contacts = pd.DataFrame({"id1": [0, 1, 2, 3, 3, 3], "id2": [1, 2, 3, 100, 101, 102],
                             "fx_N": [1.0] * 6, "fy_N": [0.0] * 6})
    count, rattler = gs.force_contacts(discs, contacts)
    assert list(rattler) == [True, True, True, False]
    assert count[3] == 3


def test_a_membrane_spring_is_no_contact():
    # the chain above with springs 0-2 and 1-3 (encased_membrane links every second disc of its path):
    # they carry force but hold no disc in place, so 0, 1 and 2 are still rattlers
    discs = pd.DataFrame({"id": [0, 1, 2, 3]})
    contacts = pd.DataFrame({"id1": [0, 1, 2, 3, 3, 3, 0, 1], "id2": [1, 2, 3, 100, 101, 102, 2, 3],
                             "kind": ["disc"] * 3 + ["wall"] * 3 + ["spring"] * 2,
                             "fx_N": [1.0] * 8, "fy_N": [0.0] * 8})
    count, rattler = gs.force_contacts(discs, contacts)
    assert list(rattler) == [True, True, True, False]
    assert count[3] == 3
    count, rattler = gs.force_contacts(discs, contacts.assign(kind="disc"))
    assert not rattler.any()


def test_a_disc_whose_mass_is_not_its_own_area_is_seen(tmp_path):
    discs, contacts, info = lattice_state(tmp_path, nx=10, ny=10)
    assert gs.disc_mass_errors(discs, info) == pytest.approx((0.0, 0.0), abs=1e-12)
    discs.loc[5, "r_mm"] = 0.5 * R            # shrunk, mass of the old radius kept
    weight, inertia = gs.disc_mass_errors(discs, info)
    assert weight == pytest.approx(3.0) and inertia == pytest.approx(3.0)


def test_the_control_reads_the_windows_of_a_reference_column(tmp_path):
    discs, contacts, info = lattice_state(tmp_path, nx=30, ny=30)
    info = dict(info, case="A", column_x_mm=[], column_radius_mm=None, column_length_mm=None)
    with pytest.raises(ValueError, match="reference"):
        gs.region_rectangles(info)
    rects = gs.region_rectangles(info, reference=(10.0, 50.0))
    x0, x1, y0, y1 = rects["column"][0]
    assert (x1 - x0, y1 - y0) == (20.0, 50.0) and 0.5 * (x0 + x1) == info["reference_column_x_mm"][0]
    # the strips sit outside the outer edge r + 2 r_g and are one mean diameter (2R = 4 mm) wide
    left, right = rects["sand 0-1 d"]
    assert left[1] == pytest.approx(0.5 * (x0 + x1) - 12.0) and left[1] - left[0] == pytest.approx(4.0)
    assert right[0] == pytest.approx(0.5 * (x0 + x1) + 12.0)


def test_the_area_fraction_in_place_of_known_discs():
    from gesc import packing_state as ps
    # one disc of radius 1 centred in a 4 x 4 square: pi / 16, to the raster's resolution
    assert ps.area_fraction([2.0], [2.0], [1.0], (0.0, 4.0, 0.0, 4.0), h=0.01) == pytest.approx(math.pi / 16, rel=2e-3)
    # half the disc outside the rectangle counts only its inside half
    assert ps.area_fraction([0.0], [2.0], [1.0], (0.0, 4.0, 0.0, 4.0), h=0.01) == pytest.approx(
        math.pi / 32, rel=5e-3)
    # the coordination of the discs that are not rattlers
    assert ps.coordination(np.array([4, 1, 3]), np.array([False, True, False])) == pytest.approx(3.5)


def test_the_depth_profile_sees_the_top_layer_and_leaves_the_column_out(tmp_path):
    discs, contacts, info = lattice_state(tmp_path)
    layer = 2 * R                                    # one row of the lattice per layer
    table = gs.depth_profile(discs, contacts, info, layer, 40.0)
    assert len(table) == 10
    # the top row has no neighbour above: three contacts; every row below it four
    assert table["coordination"].iloc[0] == pytest.approx(3.0)
    assert np.allclose(table["coordination"].iloc[1:], 4.0)
    # across the plate's 120 mm: 30 discs a row in the cushion, 30 - 6 beside the column below its head
    heads = info["height_mm"] - info["cushion_thickness_mm"]
    beside = table["depth_top_mm"] >= info["height_mm"] - heads
    assert set(table.loc[~beside, "discs"]) == {30}
    assert set(table.loc[beside, "discs"]) == {24}
    expected_v = F / (2 * R * 1e-3 * 1.0) / 1e3
    assert np.allclose(table["sigma_v_kPa"].iloc[1:], expected_v, rtol=0.05)


def test_a_depth_profile_with_no_layer_is_refused(tmp_path, capsys):
    lattice_state(tmp_path)
    assert gs.main([str(tmp_path), "--depth-profile", "0", "40"]) == 2
    assert "LAYER_MM > 0" in capsys.readouterr().err


def test_the_depth_profile_cuts_the_columns_over_their_own_depth_only(tmp_path):
    discs, contacts, info = lattice_state(tmp_path)
    table = gs.depth_profile(discs, contacts, info, 8.0, 200.0).set_index("depth_top_mm")
    # the profile stops at the base: 160 mm of ground in layers of 8 mm
    assert len(table) == 20 and table["depth_bottom_mm"].max() == pytest.approx(info["height_mm"])
    # heads at 140 mm (20 mm down), the column's bottom at 40 mm (120 mm down), rows of discs at y = 3 + 4j
    assert table.loc[16.0, "discs"] == 30 + 24          # straddles the heads: a full row above, a cut one below
    assert table.loc[112.0, "discs"] == 2 * 24          # the column's last 8 mm
    assert table.loc[120.0, "discs"] == 2 * 30          # below the column: the full width again
    # the overburden from the surface (here the box top) to the layer's middle
    top = table.loc[0.0]
    assert top["sigma_v_overburden_kPa"] == pytest.approx(2000 * top["area_fraction"] * 9.81 * 4e-3 / 1e3)
    # the control keeps all its sand
    control = dict(info, case="A", column_radius_mm=None, column_length_mm=None, column_x_mm=[])
    assert set(gs.depth_profile(discs, contacts, control, 8.0, 200.0)["discs"]) == {60}

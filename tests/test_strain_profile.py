"""The ground's stiffness layer by layer (validation/strain_profile.py) on two states of known answer."""
import json

import numpy as np
import pandas as pd
import pytest

from validation import strain_profile as sp

from test_ground_state import F, R, lattice_state

PLATE_FORCE = 2.0     # N on every top disc, before the load


def with_plate(directory, force_per_disc):
    """Put a plate on the lattice's top: state.json's surface_mm at the top discs' tops, and one plate
    contact (kind wall, the force on the disc downward) on each top disc."""
    discs = pd.read_csv(directory / "state_discs.csv")
    contacts = pd.read_csv(directory / "state_contacts.csv")
    info = json.loads((directory / "state.json").read_text())
    top_y = discs["y_mm"].max()
    top = discs[np.isclose(discs["y_mm"], top_y)]
    plate = pd.DataFrame({"id1": 99999, "id2": top["id"], "kind": "wall", "cx_mm": top["x_mm"],
                          "cy_mm": top_y + R, "fx_N": 0.0, "fy_N": -force_per_disc, "lx_mm": 0.0, "ly_mm": 0.0})
    pd.concat([contacts, plate]).to_csv(directory / "state_contacts.csv", index=False)
    info["surface_mm"] = top_y + R
    (directory / "state.json").write_text(json.dumps(info))


def strained_copy(before, after, strain, d_force):
    """``after``: the lattice of ``before`` shortened uniformly by ``strain`` about the base, its
    vertical contacts and the plate's carrying ``d_force`` more, the plate's underside moved with the top."""
    discs = pd.read_csv(before / "state_discs.csv")
    contacts = pd.read_csv(before / "state_contacts.csv")
    info = json.loads((before / "state.json").read_text())
    discs["y_mm"] *= 1 - strain
    contacts["cy_mm"] *= 1 - strain
    vertical = contacts["fy_N"] != 0
    contacts.loc[vertical & (contacts["kind"] == "disc"), "fy_N"] += d_force
    contacts.loc[contacts["kind"] == "wall", "fy_N"] -= d_force
    contacts.loc[vertical, "ly_mm"] *= 1 - strain
    info["surface_mm"] *= 1 - strain
    after.mkdir()
    discs.to_csv(after / "state_discs.csv", index=False)
    contacts.to_csv(after / "state_contacts.csv", index=False)
    (after / "state.json").write_text(json.dumps(info))


def pair(tmp_path, strain, d_force):
    before, after = tmp_path / "before", tmp_path / "after"
    before.mkdir()
    lattice_state(before)
    with_plate(before, PLATE_FORCE)
    strained_copy(before, after, strain, d_force)
    return str(before), str(after)


@pytest.mark.parametrize("strain", [1e-3, 2e-2])
def test_a_uniformly_strained_lattice_has_its_known_modulus_in_every_layer(tmp_path, strain):
    before, after = pair(tmp_path, strain, 2.0)
    table = sp.modulus_profile(before, after, [0, 21, 61, 121], x_range_mm=(20, 220))  # depths between contact rows
    assert list(table["top_mm"]) == [0, 21, 61] and list(table["bottom_mm"]) == [21, 61, 121]
    assert np.allclose(table["vertical_strain"], strain, rtol=1e-6)
    # Love-Weber: d sigma_v = dF (2R (1 - eps)) / ((2R)^2 (1 - eps) t) = dF / (2R t), in every layer's
    # box as it is in each state; at the surface the plate's pressure increment, the same dF / (2R t)
    d_sigma = 2.0 / (2 * R * 1e-3 * 1.0) / 1e3
    assert np.allclose(table["d_sigma_v_kPa"], d_sigma, rtol=0.03)
    assert np.allclose(table["modulus_MPa"], d_sigma / strain / 1e3, rtol=0.03)
    below = table.iloc[1:]
    # the horizontal contacts keep their forces in a layer now shorter by (1 - eps)
    sigma_h = 10.0 / (2 * R * 1e-3 * 1.0) / 1e3
    assert np.allclose(below["d_sigma_h_kPa"], sigma_h * strain / (1 - strain), rtol=0.03)
    assert np.allclose(below["sigma_v_before_kPa"], F / (2 * R * 1e-3) / 1e3, rtol=0.03)
    # the layer at the surface: no Love-Weber stress given (its box misses the plate's contacts)
    assert np.isnan(table["sigma_v_before_kPa"].iloc[0]) and np.isnan(table["mobilised_friction_deg"].iloc[0])


def test_the_plates_pressure_is_its_contact_forces_over_the_range():
    contacts = pd.DataFrame({"kind": ["wall", "wall", "wall", "disc"], "cx_mm": [10.0, 30.0, 30.0, 30.0],
                             "cy_mm": [100.0, 100.0, 0.0, 100.0], "fy_N": [-5.0, -3.0, 50.0, -7.0]})
    info = {"surface_mm": 100.0, "sand_radius_mm": [1.0, 2.0], "out_of_plane_thickness_mm": 1000.0}
    # the two plate contacts (the base's and the disc's left out) over 40 mm x 1 m
    assert sp.plate_traction_kPa(contacts, info, (0.0, 40.0)) == pytest.approx(8.0 / 0.04 / 1e3)
    assert sp.plate_traction_kPa(contacts, info, (20.0, 40.0)) == pytest.approx(3.0 / 0.02 / 1e3)


def test_the_top_layers_strain_holds_the_plates_own_settlement(tmp_path):
    before, after = pair(tmp_path, 0.0, 1.0)
    info = json.loads((tmp_path / "after" / "state.json").read_text())
    info["surface_mm"] -= 0.05      # the plate sinks 0.05 mm into an unmoved ground
    (tmp_path / "after" / "state.json").write_text(json.dumps(info))
    table = sp.modulus_profile(before, after, [0, 10, 40], x_range_mm=(20, 220))
    assert table["vertical_strain"].iloc[0] == pytest.approx(0.05 / 10)
    assert table["vertical_strain"].iloc[1] == pytest.approx(0.0, abs=1e-12)
    assert np.isnan(table["modulus_MPa"].iloc[1])          # no strain: no secant modulus


def test_two_states_of_different_models_are_refused(tmp_path):
    before, after = pair(tmp_path, 1e-3, 1.0)
    info = json.loads((tmp_path / "after" / "state.json").read_text())
    info["case"] = "A"
    (tmp_path / "after" / "state.json").write_text(json.dumps(info))
    with pytest.raises(ValueError, match="not two states of one model"):
        sp.modulus_profile(before, after, [0, 20])
    other = tmp_path / "other"
    other.mkdir()
    lattice_state(other, nx=50)
    with pytest.raises(ValueError, match="not two states of one model"):
        sp.modulus_profile(before, str(other), [10, 20])


@pytest.mark.parametrize("layers, x_range, named", [
    ([0, 20, 20, 60], None, "--layers"), ([0], None, "--layers"), ([0, 200], None, "--layers"),
    ([0, 2], None, "--layers"), ([0, 20], (100, 50), "--x-range"), ([0, 20], (0, 1000), "--x-range")])
def test_bad_layers_or_ranges_are_refused_naming_the_option(tmp_path, layers, x_range, named):
    before, after = pair(tmp_path, 1e-3, 1.0)
    with pytest.raises(ValueError, match=named):
        sp.modulus_profile(before, after, layers, x_range)


def test_a_layer_at_the_surface_needs_the_plates_position(tmp_path):
    before, after = pair(tmp_path, 1e-3, 1.0)
    info = json.loads((tmp_path / "before" / "state.json").read_text())
    del info["surface_mm"]
    (tmp_path / "before" / "state.json").write_text(json.dumps(info))
    with pytest.raises(ValueError, match="surface_mm"):
        sp.modulus_profile(before, after, [0, 20])


def test_the_boundary_displacement_is_read_from_the_discs_near_it():
    y = np.array([0.0, 1.0, 2.0, 3.0, 10.0])
    dy = -0.01 * y
    assert sp.boundary_displacement(y, dy, 1.5, 2.0) == pytest.approx(-0.015)
    assert np.isnan(sp.boundary_displacement(y, dy, 6.5, 1.0))       # no disc within 1 mm of 6.5
    assert sp.layer_strain(-0.02, -0.01, 10.0) == pytest.approx(0.001)


def test_the_mobilised_friction_is_that_of_the_principal_stresses():
    # sigma_1 = 3 sigma_3: sin phi = 2/4, phi = 30 deg, whichever is vertical
    assert sp.mobilised_friction_deg(3.0, 1.0) == pytest.approx(30.0)
    assert sp.mobilised_friction_deg(1.0, 3.0) == pytest.approx(30.0)
    assert sp.mobilised_friction_deg(2.0, 2.0) == pytest.approx(0.0)
    assert np.isnan(sp.mobilised_friction_deg(1.0, 0.0))


def test_the_lattices_stresses_after_give_its_mobilised_friction(tmp_path):
    before, after = pair(tmp_path, 1e-3, 7.0)          # vertical contacts F + 7 = 10 N = H_LATTICE
    table = sp.modulus_profile(before, after, [21, 61, 101], x_range_mm=(20, 220))
    assert np.allclose(table["sigma_v_after_kPa"], table["sigma_h_after_kPa"], rtol=0.05)
    assert np.allclose(table["mobilised_friction_deg"], 0.0, atol=2.0)

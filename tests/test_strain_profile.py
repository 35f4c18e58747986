"""The ground's stiffness layer by layer (analysis/strain_profile.py) on two states of known answer."""
import json

import numpy as np
import pandas as pd
import pytest

from analysis import strain_profile as sp

from test_ground_state import F, R, lattice_state


def strained_copy(before, after, strain, d_force):
    """``after``: the lattice of ``before`` shortened uniformly by ``strain`` about the base, its
    vertical contacts carrying ``d_force`` more, the plate's underside moved with the top."""
    discs = pd.read_csv(before / "state_discs.csv")
    contacts = pd.read_csv(before / "state_contacts.csv")
    info = json.loads((before / "state.json").read_text())
    discs["y_mm"] *= 1 - strain
    contacts["cy_mm"] *= 1 - strain
    vertical = contacts["fy_N"] != 0
    contacts.loc[vertical, "fy_N"] += d_force
    contacts.loc[vertical, "ly_mm"] *= 1 - strain
    info["surface_mm"] = info["height_mm"] * (1 - strain)
    after.mkdir()
    discs.to_csv(after / "state_discs.csv", index=False)
    contacts.to_csv(after / "state_contacts.csv", index=False)
    (after / "state.json").write_text(json.dumps(info))


def test_a_uniformly_strained_lattice_has_its_known_modulus_in_every_layer(tmp_path):
    before, after = tmp_path / "before", tmp_path / "after"
    before.mkdir()
    lattice_state(before)
    info = json.loads((before / "state.json").read_text())
    info["surface_mm"] = info["height_mm"]
    (before / "state.json").write_text(json.dumps(info))
    strain, d_force = 1e-3, 2.0
    strained_copy(before, after, strain, d_force)
    table = sp.modulus_profile(str(before), str(after), [0, 20, 60, 120], x_range_mm=(20, 220))
    assert list(table["top_mm"]) == [0, 20, 60] and list(table["bottom_mm"]) == [20, 60, 120]
    assert np.allclose(table["vertical_strain"], strain, rtol=1e-6)
    # Love-Weber: d sigma_v = dF (2R (1 - eps)) / ((2R)^2 (1 - eps) t) = dF / (2R t)
    d_sigma = d_force / (2 * R * 1e-3 * 1.0) / 1e3
    assert np.allclose(table["d_sigma_v_kPa"], d_sigma, rtol=0.05)
    assert np.allclose(table["modulus_MPa"], d_sigma / strain / 1e3, rtol=0.05)
    assert np.allclose(table["d_sigma_h_kPa"], 0.0, atol=1e-9)
    assert np.allclose(table["sigma_v_before_kPa"], F / (2 * R * 1e-3) / 1e3, rtol=0.05)


def test_the_top_layers_strain_holds_the_plates_own_settlement(tmp_path):
    before, after = tmp_path / "before", tmp_path / "after"
    before.mkdir()
    lattice_state(before)
    info = json.loads((before / "state.json").read_text())
    info["surface_mm"] = info["height_mm"]
    (before / "state.json").write_text(json.dumps(info))
    strained_copy(before, after, 0.0, 1.0)
    info = json.loads((after / "state.json").read_text())
    info["surface_mm"] = info["height_mm"] - 0.05      # the plate sinks 0.05 mm into an unmoved ground
    (after / "state.json").write_text(json.dumps(info))
    table = sp.modulus_profile(str(before), str(after), [0, 10, 40], x_range_mm=(20, 220))
    assert table["vertical_strain"].iloc[0] == pytest.approx(0.05 / 10)
    assert table["vertical_strain"].iloc[1] == pytest.approx(0.0, abs=1e-12)
    assert np.isnan(table["modulus_MPa"].iloc[1])          # no strain: no secant modulus


def test_two_states_of_different_models_are_refused(tmp_path):
    before, after = tmp_path / "before", tmp_path / "after"
    before.mkdir()
    after.mkdir()
    lattice_state(before)
    lattice_state(after, nx=50)
    with pytest.raises(ValueError, match="same discs"):
        sp.modulus_profile(str(before), str(after), [0, 20])


def test_the_boundary_displacement_is_read_from_the_discs_near_it():
    y = np.array([0.0, 1.0, 2.0, 3.0, 10.0])
    dy = -0.01 * y
    assert sp.boundary_displacement(y, dy, 1.5, 2.0) == pytest.approx(-0.015)
    assert np.isnan(sp.boundary_displacement(y, dy, 6.5, 1.0))       # no disc within 1 mm of 6.5
    assert sp.layer_strain(-0.02, -0.01, 10.0) == pytest.approx(0.001)

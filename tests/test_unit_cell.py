"""The unit cell's config (gesc.unit_cell) and its comparison with Balaam & Booker (analysis.unit_cell)."""
import math

import pytest

from gesc.config import load_config, validate_config
from gesc.unit_cell import unit_cell_config


@pytest.mark.parametrize("scale", ["smoke", "quick", "paper"])
def test_the_cell_is_the_model_cut_to_one_spacing(scale):
    eff = load_config(scale=scale)
    cell = unit_cell_config(eff)
    cell_eff = validate_config(cell)            # a config the entry scripts accept
    s = eff["columns"]["spacing_mm"]
    assert cell_eff["model"]["width_mm"] == s and cell_eff["columns"]["count_under_plate"] == 1
    assert cell_eff["model"]["side_wall_friction_deg"] == 0.0
    # the plate spans the cell but for less than the smallest grain, at the study's pressure
    gap = s - cell_eff["plate"]["width_mm"]
    assert 0 < gap <= 2 * eff["packing"]["sand_radius_min_mm"]
    pressure = lambda c: c["load"]["peak_load_N"] / c["plate"]["width_mm"]
    assert pressure(cell_eff) == pytest.approx(pressure(eff), rel=1e-12)
    # the same density of discs: the count scaled by the width
    assert cell_eff["packing"]["particle_count"] == round(eff["packing"]["particle_count"] * s / eff["model"]["width_mm"])
    # and nothing else changed
    for section in ("materials", "dem", "calibration", "cases"):
        assert cell_eff[section] == eff[section]
    assert cell_eff["model"]["height_mm"] == eff["model"]["height_mm"]


def test_the_comparison_reads_n_and_the_settlement_ratio():
    from analysis.unit_cell import comparison, youngs_from_constrained
    from analysis.elastic_twin import oedometric_modulus
    from theory.design_methods import balaam_booker_plane_cell
    cell = validate_config(unit_cell_config(load_config(scale="quick")))
    control = {"settlement_peak_mm": 0.10, "settlement_recovered_mm": 0.09, "stress_ratio_peak": 1.0}
    column = {"settlement_peak_mm": 0.08, "settlement_recovered_mm": 0.07, "stress_ratio_peak": 2.0}
    row = comparison(cell, control, column, "D").iloc[0]
    a = 25.0 / cell["model"]["width_mm"]
    # the config's E, nu are a biaxial test's 2D values: their plane-strain equivalents enter the cell
    ratio, n = balaam_booker_plane_cell(30.0 * (1 - 0.2 ** 2), 0.2, 10.0 * (1 - (0.3 / 1.3) ** 2), 0.3 / 1.3, a)
    assert row["a"] == pytest.approx(a) and row["bb_n"] == pytest.approx(n) and row["bb_settlement_ratio"] == pytest.approx(ratio)
    assert row["dem_settlement_ratio"] == pytest.approx(0.8) and row["n_error_pct"] == pytest.approx(100 * (2.0 / n - 1))
    assert youngs_from_constrained(oedometric_modulus(10.0, 0.3), 0.3) == pytest.approx(10.0)
    # the moduli in place: the oedometric M of each filled cell comes back as M in the row
    table = comparison(cell, control, column, "D", in_place={"in place": (9.0, 16.0), "unloading": (12.0, 30.0)})
    row = table.iloc[-2]
    assert row["moduli"] == "in place"
    assert row["M_s_MPa"] == pytest.approx(9.0) and row["M_a_MPa"] == pytest.approx(16.0)
    assert math.isfinite(row["M_s_MPa"])
    # a stiffer column in the same cell: Balaam & Booker's n rises with M_a / M_s
    assert table.iloc[-1]["moduli"] == "unloading" and table.iloc[-1]["bb_n"] > row["bb_n"]

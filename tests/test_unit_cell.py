"""The unit cell's config (gesc.unit_cell) and its comparison with Balaam & Booker (validation.unit_cell)."""
import math

import pandas as pd
import pytest

from gesc.config import load_config, validate_config
from gesc.unit_cell import unit_cell_config


def test_the_increment_stress_ratio_of_scalars_and_of_a_soil_change_that_is_not_positive():
    from gesc.stress_ratio import increment_stress_ratio
    assert increment_stress_ratio(7.0, 4.0, 1.0, 1.0) == pytest.approx(2.0)
    assert isinstance(increment_stress_ratio(7.0, 4.0, 1.0, 1.0), float)
    assert math.isnan(increment_stress_ratio(7.0, 1.0, 1.0, 1.0)) and math.isnan(increment_stress_ratio(7.0, 0.5, 1.0, 1.0))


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
    def pressure(c):
        return c["load"]["peak_load_N"] / c["plate"]["width_mm"]
    assert pressure(cell_eff) == pytest.approx(pressure(eff), rel=1e-12)
    # the same density of discs: the count scaled by the width
    assert cell_eff["packing"]["particle_count"] == round(eff["packing"]["particle_count"] * s / eff["model"]["width_mm"])
    # and nothing else changed
    for section in ("materials", "dem", "calibration", "cases"):
        assert cell_eff[section] == eff[section]
    assert cell_eff["model"]["height_mm"] == eff["model"]["height_mm"]


def test_the_comparison_reads_n_and_the_settlement_ratio():
    from validation.unit_cell import comparison, youngs_from_constrained
    from continuum.materials import oedometric_modulus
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
    # without the load's increments recorded (an older single loading) the load's n is NaN, not a number
    assert math.isnan(row["dem_n_load"]) and math.isnan(row["n_load_vs_twin_pct"])
    # the moduli in place: the oedometric M of each filled cell comes back as M in the row
    table = comparison(cell, control, column, "D", in_place={"in place": (9.0, 16.0), "unloading": (12.0, 30.0)})
    row = table.iloc[-2]
    assert row["moduli"] == "in place"
    assert row["M_s_MPa"] == pytest.approx(9.0) and row["M_a_MPa"] == pytest.approx(16.0)
    assert math.isfinite(row["M_s_MPa"])
    # a stiffer column in the same cell: Balaam & Booker's n rises with M_a / M_s
    assert table.iloc[-1]["moduli"] == "unloading" and table.iloc[-1]["bb_n"] > row["bb_n"]


def test_the_cell_twin_is_balaam_and_booker_for_their_cell():
    """Without a cushion and with the column on the base, the elastic twin of the cell is Balaam &
    Booker's cell: the same settlement ratio and, read in the bare column, the same n; the cell's
    own cushion lowers the twin's n. The comparison's load-alone n is read against both."""
    from validation.unit_cell import cell_twin, comparison
    from theory.design_methods import balaam_booker_plane_cell
    raw = unit_cell_config(load_config(scale="quick"))
    cell = validate_config(raw)
    sand, aggregate = (9.0, 0.23), (27.0, 0.2)
    a = 25.0 / cell["model"]["width_mm"]
    bb_ratio, bb_n = balaam_booker_plane_cell(aggregate[0], aggregate[1], sand[0], sand[1], a)
    bare = validate_config(dict(raw, model=dict(raw["model"], cushion_thickness_mm=0.0, underlying_layer_thickness_mm=0.0),
                                cases={"A": raw["cases"]["A"], "D": dict(raw["cases"]["D"], column_length_mm=raw["model"]["height_mm"])},
                                packing=dict(raw["packing"], encasement_radius_mm=1e-6)))
    ratio, n = cell_twin(bare, "D", sand, aggregate)
    assert ratio == pytest.approx(bb_ratio, rel=0.01) and n == pytest.approx(bb_n, rel=0.02)
    ratio_c, n_c = cell_twin(cell, "D", sand, aggregate)
    assert n_c < 0.85 * bb_n and ratio_c > bb_ratio
    control = {"settlement_peak_mm": 0.10, "stress_ratio_peak": 1.0, "stress_ratio_increment_peak": 1.1}
    column = {"settlement_peak_mm": 0.08, "stress_ratio_peak": 1.4, "stress_ratio_increment_peak": 1.6}
    row = comparison(cell, control, column, "D").iloc[0]
    assert row["dem_n_load"] == 1.6 and row["control_n_load"] == 1.1
    assert row["n_load_vs_twin_pct"] == pytest.approx(100 * (1.6 / row["twin_n"] - 1))
    assert row["n_load_vs_bb_pct"] == pytest.approx(100 * (1.6 / row["bb_n"] - 1))


@pytest.mark.parametrize("scale", ["smoke", "quick", "paper"])
def test_balaam_and_bookers_cell_has_no_cushion_and_columns_on_the_base(scale):
    eff = load_config(scale=scale)
    study, bb = (validate_config(unit_cell_config(eff, g)) for g in ("study", "balaam_booker"))
    assert bb["model"]["cushion_thickness_mm"] == 0.0 and bb["model"]["underlying_layer_thickness_mm"] == 0.0
    for name, case in bb["cases"].items():
        if case["column_radius_mm"] is None:
            assert case["column_length_mm"] is None
        else:
            assert case["column_length_mm"] == bb["model"]["height_mm"]
            assert case["column_radius_mm"] == study["cases"][name]["column_radius_mm"]
    # the rest of the cell is the study's cut
    for section in ("plate", "load", "packing", "materials", "dem"):
        assert bb[section] == study[section]
    with pytest.raises(ValueError, match="geometry"):
        unit_cell_config(eff, "axisymmetric")


def test_n_of_the_load_at_every_tenth_is_read_from_the_rest_row(tmp_path):
    from validation.unit_cell import load_stress_ratio_by_tenth
    path = tmp_path / "single_loading.csv"
    rows = ["phase,load_fraction,pile_stress_kPa,soil_stress_kPa,plate_contacts", "start,0.0,1.0,0.5,4"]
    rows += ["loading,%.1f,%g,%g,%d" % (k / 10, 1.0 + 3.0 * k, 0.5 + 1.0 * k, 5 + k) for k in range(1, 11)]
    rows += ["unloading,0.9,9.0,9.0,9", "rest,0.0,1.2,0.6,4"]
    path.write_text("\n".join(rows) + "\n")
    t = load_stress_ratio_by_tenth(pd.read_csv(path))
    assert list(t["load_fraction"]) == pytest.approx([k / 10 for k in range(1, 11)])
    assert list(t["n_load"]) == pytest.approx([3.0] * 10) and list(t["plate_contacts"]) == list(range(6, 16))
    from validation.unit_cell import unload_stress_ratio_by_tenth
    down = unload_stress_ratio_by_tenth(pd.read_csv(path))      # the peak (31, 10.5) to (9, 9): 22 / 1.5
    assert list(down["load_fraction"]) == [0.9] and down["n_unload"].iloc[0] == pytest.approx(22.0 / 1.5)
    path.write_text("\n".join(rows[:1] + rows[2:]) + "\n")     # no row at rest: an older loading
    with pytest.raises(ValueError, match="rerun"):
        load_stress_ratio_by_tenth(pd.read_csv(path))

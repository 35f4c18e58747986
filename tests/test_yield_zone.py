"""The yield zone of the elastic twin (continuum/yield_zone.py): closed forms, then the twin's own field.

Stress states with known answers, the geostatic state alone (within the strength for K0 = 1 - sin
phi, phi_mob = 0 for K0 = 1), equilibrium of the twin's stress per newton, growth of the zone
with the force, and the command line. Coarse meshes (5-10 mm); the file runs in a few seconds.
"""
import csv
import math

import numpy as np
import pytest

from continuum import strength as st
from continuum import yield_zone as yz
from continuum import elastic_twin as et
from gesc.config import load_config
from gesc.units import MM

COARSE = 10.0 * MM
GAMMA = 0.83 * 2650.0 * 9.81


@pytest.fixture(scope="module")
def cfg():
    return load_config(scale="quick")


@pytest.fixture(scope="module")
def fields(cfg):
    return {case: yz.case_stress_field(cfg, case, COARSE) for case in ("A", "D")}


def test_mobilised_friction_of_known_states():
    # sigma_1 = 3, sigma_3 = 1: sin phi = 2/4, phi = 30 deg; isotropic: 0; sigma_3 = 0: 90
    phi = st.mobilised_friction_angle([3.0, 5.0, 2.0, 1.0, 0.0], [1.0, 5.0, 0.0, -0.5, 0.0])
    assert phi == pytest.approx([30.0, 0.0, 90.0, 90.0, 90.0], abs=1e-12)
    # a rotated state: pure shear tau on a mean stress p gives sin phi = tau / p
    s1, s3 = st.in_plane_principal_stresses(2.0, 2.0, 1.0)
    assert (s1, s3) == pytest.approx((3.0, 1.0), abs=1e-12)
    s1, s3 = st.in_plane_principal_stresses(1.0, 4.0, 2.0)
    assert s1 + s3 == pytest.approx(5.0) and s1 - s3 == pytest.approx(5.0)
    assert st.mobilised_friction_angle(s1, s3) == pytest.approx(90.0)       # sigma_3 = 0


def test_mohr_coulomb_excess_is_positive_exactly_beyond_phi():
    rng = np.random.default_rng(1)
    sxx, syy, sxy = rng.uniform(-1, 5, 1000), rng.uniform(-1, 5, 1000), rng.uniform(-2, 2, 1000)
    s1, s3 = st.in_plane_principal_stresses(sxx, syy, sxy)
    beyond = st.mohr_coulomb_excess(s1, s3, 36.6) > 0
    assert np.array_equal(beyond, st.mobilised_friction_angle(s1, s3) > 36.6)
    assert beyond[s3 < 0].all()


def test_onset_force_reads_the_share_of_the_area():
    onset = np.array([3.0, 1.0, np.inf, 2.0])
    area = np.array([1.0, 1.0, 1.0, 2.0])
    everywhere = np.ones(4, dtype=bool)
    assert yz.onset_force(onset, area, everywhere, 0.2) == 1.0      # the first element: 1/5 of the area
    assert yz.onset_force(onset, area, everywhere, 0.5) == 2.0      # 1 + 2 of 5
    assert yz.onset_force(onset, area, everywhere, 0.7) == 3.0
    assert yz.onset_force(onset, area, everywhere, 0.9) == np.inf   # the last never yields
    assert yz.onset_force(onset, area, onset > 1.5, 0.5) == 2.0
    with pytest.raises(ValueError):
        yz.onset_force(onset, area, everywhere, 0.0)


def test_unit_weight_and_jaky():
    assert st.unit_weight(0.83, 2650.0, 9.81) == pytest.approx(21577.0, abs=1.0)
    assert st.jaky_k0(30.0) == pytest.approx(0.5, rel=1e-12)
    for bad in ((0.0, 2650.0, 9.81), (1.2, 2650.0, 9.81), (0.8, -1.0, 9.81)):
        with pytest.raises(ValueError):
            st.unit_weight(*bad)
    with pytest.raises(ValueError):
        st.jaky_k0(90.0)
    with pytest.raises(ValueError):
        st.geostatic_stress([-0.1], GAMMA, 0.5)


@pytest.mark.parametrize("phi_s", [30.0, 36.6])
def test_geostatic_state_alone_is_within_the_strength(fields, phi_s):
    # no plate force: sin phi_mob = (1 - K0)/(1 + K0) = sin phi / (2 - sin phi) < sin phi for Jaky's K0
    f = fields["D"]
    k0 = yz.element_k0(f, "jaky", phi_s, 35.4)
    state = yz.ground_state(f, 0.0, GAMMA, k0)
    phi = np.where(f.aggregate, 35.4, phi_s)
    sin = np.sin(np.radians(phi))
    assert state.phi_mob_deg == pytest.approx(np.degrees(np.arcsin(sin / (2.0 - sin))), abs=1e-9)
    assert (state.phi_mob_deg < phi).all()
    assert state.sigma_yy == pytest.approx(GAMMA * f.depth, rel=1e-12)
    iso = yz.ground_state(f, 0.0, GAMMA, yz.element_k0(f, 1.0, phi_s, 35.4))
    assert iso.phi_mob_deg == pytest.approx(0.0, abs=1e-6)
    summary = yz.yield_summary(f, 1500.0, phi_s, 35.4, "jaky", GAMMA, load_fractions=(0.0,))
    assert all(r["yield_area_mm2"] == 0.0 for r in summary)


def test_stress_per_newton_carries_the_plate_force(fields, cfg):
    # vertical equilibrium of the block above any horizontal section (smooth walls: no shear on
    # them): the integral of sigma_yy over the width is -P/t, here per newton -1/t
    f = fields["D"]
    for depth in (0.1, 0.2, 0.3):
        row = np.abs(f.depth - depth) == np.abs(f.depth - depth).min()
        dx = f.area[row] / (f.area[row].sum() / 0.6)        # the row's widths: area / (row area / W)
        total = float((f.syy[row] * dx).sum())
        assert total == pytest.approx(-1.0, rel=0.02), "depth %.2f m: integral of sigma_yy per N = %.4f" % (
            depth, total)
    # the twin's own settlement at 1500 N on the same mesh (the same moduli: the biaxial values'
    # plane-strain equivalents)
    for case in ("A", "D"):
        assert 1500.0 * fields[case].settlement_per_newton / MM == pytest.approx(
            et.case_result(cfg, case, COARSE)["w_mm"], rel=1e-9)


def test_regions_are_below_the_plate(fields):
    f = fields["A"]
    reg = yz.regions(f)
    assert f.area[reg["zone"]].sum() == pytest.approx(2 * 0.29 * 0.29, rel=0.04)
    assert f.area[reg["under_plate"]].sum() == pytest.approx(0.29 * 0.29, rel=0.04)
    assert (reg["under_plate"] <= reg["zone"]).all()


def test_yield_zone_grows_with_the_force(fields):
    f = fields["A"]
    fractions = (0.1, 0.3, 1.0, 3.0, 30.0)
    rows = yz.yield_summary(f, 1500.0, 36.6, 35.4, "jaky", GAMMA, load_fractions=fractions)
    zone = [r["fraction_of_zone"] for r in rows]
    assert all(a < b for a, b in zip(zone[:-1], zone[1:], strict=True)), zone
    assert zone[-1] > 3.0 * zone[2], zone             # a very large force: far more ground beyond Mohr-Coulomb
    # the onset of each element is where it goes beyond: elements with onset <= F are those yielded at F
    k0 = yz.element_k0(f, "jaky", 36.6, 35.4)
    onset = yz.yield_onset(f, GAMMA, k0, 36.6, 150000.0)
    for force in (150.0, 1500.0, 15000.0):
        beyond = yz.ground_state(f, force, GAMMA, k0).phi_mob_deg > 36.6
        assert np.array_equal(beyond, onset <= force)
    # the 1 % onset lies between the first yield and the force at which the zone holds more than 1 %
    r = rows[0]
    assert r["first_yield_load_fraction"] <= r["onset_load_fraction"]
    assert r["onset_load_fraction"] <= 0.1 or r["fraction_of_zone"] < 0.01


def test_column_case_reports_both_materials(fields):
    rows = yz.yield_summary(fields["D"], 1500.0, 36.6, 35.4, 1.0, GAMMA, load_fractions=(1.0,))
    assert [r["material"] for r in rows] == ["sand", "aggregate"]
    sand, agg = rows
    assert agg["phi_deg"] == 35.4 and sand["phi_deg"] == 36.6 and sand["k0_sand"] == agg["k0_aggregate"] == 1.0
    # the aggregate is 3 x 2r x l of the box, all of it in the zone (l + l1 < D)
    assert agg["fraction_of_zone"] * (2 * 0.29 * 0.29) == pytest.approx(
        agg["fraction_of_material_in_zone"] * 3 * 0.025 * 0.25, rel=0.05)


def test_first_yield_falls_with_the_element_size_but_the_zone_converges(cfg, fields):
    # the rigid plate's edges: an elastic singularity, where a cohesionless ground yields at any force
    fine = yz.case_stress_field(cfg, "A", 5.0 * MM)
    coarse_row, fine_row = (yz.yield_summary(f, 1500.0, 36.6, 35.4, "jaky", GAMMA, load_fractions=(1.0,))[0]
                            for f in (fields["A"], fine))
    assert fine_row["first_yield_load_fraction"] < 0.6 * coarse_row["first_yield_load_fraction"]
    assert fine_row["fraction_of_zone"] == pytest.approx(coarse_row["fraction_of_zone"], rel=0.1)


def test_command_line_writes_every_row(tmp_path, capsys):
    out = tmp_path / "yield_zone.csv"
    yz.main(["--scale", "smoke", "--case", "A", "D", "--out", str(out), "--h-mm", "10"])
    with open(out) as fh:
        rows = list(csv.DictReader(fh))
    assert tuple(rows[0]) == yz.CSV_COLUMNS
    # 2 phi_s x 2 K0 x 4 load fractions, one material in A and two in D
    assert len(rows) == 2 * 2 * 4 * (1 + 2)
    assert {r["k0"] for r in rows} == {"jaky", "1.0"}
    for r in rows:
        assert 0.0 <= float(r["fraction_of_zone"]) <= 1.0 and math.isfinite(float(r["w_peak_mm"]))
    assert "| A | 36.6 |" in capsys.readouterr().out
    with pytest.raises(SystemExit):
        yz.main(["--case", "Z", "--out", str(out), "--h-mm", "10"])

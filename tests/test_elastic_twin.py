"""The elastic twin (continuum/elastic_twin.py): closed forms first, then the study's own cases.

Limiting cases with exact answers (the FE reproduces a linear displacement field exactly), the
reference numbers of an independent model of the same kind, and mesh convergence. Coarse meshes
(5-10 mm) except in the convergence test; the file runs in well under a minute.
"""
import csv
import math
from dataclasses import replace

import pytest

from continuum import elastic_twin as et
from continuum import materials as cm
from continuum import twin as tw
from gesc.config import load_config
from gesc.units import MM, MPA

COARSE = 5.0 * MM
# An independent plane-strain Q1 model of exactly this box (converged to 1 % against 5 mm
# elements): plate settlement under 1500 N on t = 1 m, and n over the bare column widths. The
# numbers came with the twin's first commit (8b0e14a, 2026-12-18); the independent model's script
# is not in the repository, so they are a fixed reference, not a regenerable one.
REFERENCE_W_MM = {"A": 0.091, "B": 0.081, "C": 0.079, "D": 0.076, "E": 0.082, "F": 0.079}
REFERENCE_N_RANGE = (1.89, 2.00)


@pytest.fixture(scope="module")
def cfg():
    return load_config(scale="quick")


@pytest.fixture(scope="module")
def coarse_study(cfg):
    # the reference model takes E_s = 10, E_a = 30 MPa as the continuum's own moduli
    return {fp: {r["case"]: r for r in et.study(cfg, COARSE, fp, "plane_strain")} for fp in tw.FOOTPRINTS}


def uniform_box(width=0.6, height=0.33, modulus=10.0 * MPA, poisson=0.3):
    """A box of one material, the plate over the whole top, no column: the oedometer."""
    return tw.TwinModel(width=width, height=height, plate_width=width, cushion_thickness=0.03, thickness=1.0,
                        sand_modulus=modulus, sand_poisson=poisson, aggregate_modulus=modulus,
                        aggregate_poisson=poisson, column_centres=())


def test_lame_parameters_and_oedometric_modulus():
    lam, mu = cm.lame_parameters_plane_strain(10.0 * MPA, 0.3)
    assert lam == pytest.approx(10e6 * 0.3 / (1.3 * 0.4), rel=1e-12)
    assert mu == pytest.approx(10e6 / 2.6, rel=1e-12)
    assert cm.oedometric_modulus(10.0 * MPA, 0.3) == pytest.approx(10e6 * 0.7 / (1.3 * 0.4), rel=1e-12)
    for bad in ((0.0, 0.3), (10e6, 0.5), (10e6, -0.1)):
        with pytest.raises(ValueError):
            cm.lame_parameters_plane_strain(*bad)


@pytest.mark.parametrize("poisson", [0.0, 0.3, 0.45])
def test_uniform_pressure_on_the_whole_top_is_oedometric_compression(poisson):
    # smooth walls, fixed base, the whole top pushed down uniformly: u_x = 0, u_y linear in y,
    # sigma_yy = q everywhere: w = q H (1+nu)(1-2nu) / (E (1-nu)), exactly (Q1 holds a linear field)
    box = uniform_box(poisson=poisson)
    sol = tw.solve_unit_settlement(box, 10.0 * MM)
    force = 1500.0
    w = cm.plate_settlement(force, box.thickness, sol.force_per_unit_settlement)
    expected = cm.oedometric_settlement(force / (box.width * box.thickness), box.height, box.sand_modulus, poisson)
    assert w == pytest.approx(expected, rel=1e-8), "oedometer nu = %g: expected w = %.9g m, FE %.9g m" % (
        poisson, expected, w)


def test_the_strip_profile_of_full_height_columns_is_the_modulus_ratio():
    # nu = 0, columns from base to plate: one vertical strain, so sigma_yy is E eps in each strip
    # and n = E_a / E_s = 3 in every layer, whatever its depth
    r, H, W = 12.5 * MM, 0.33, 0.6
    model = tw.TwinModel(width=W, height=H, plate_width=W, cushion_thickness=0.0, thickness=1.0,
                         sand_modulus=10.0 * MPA, sand_poisson=0.0, aggregate_modulus=30.0 * MPA,
                         aggregate_poisson=0.0, column_centres=(0.3,), column_radius=r, column_length=H)
    rows = tw.strip_stress_ratios(model, [0, 50, 200], (290.0, 310.0), (350.0, 450.0), 5.0 * MM)
    assert [(t, b) for t, b, _ in rows] == [(0.0, 50.0), (50.0, 200.0)]
    assert [n for _, _, n in rows] == pytest.approx([3.0, 3.0], rel=1e-6)
    with pytest.raises(ValueError, match="no element in a strip"):
        tw.strip_stress_ratios(model, [0, 50], (290.0, 290.1), (350.0, 450.0), 5.0 * MM)


def test_soft_surface_layers_add_their_own_oedometric_compression_in_series():
    # the oedometer with the top 7 mm at a tenth of the modulus and the next 16 mm at a half (depths
    # off the 10 mm grid: the layers' own mesh lines are needed): the stress is q in every layer, so
    # each compresses as its own oedometer, w = q sum(h_i / M_i)
    box = replace(uniform_box(poisson=0.3), surface_layers=((0.007, 0.1), (0.023, 0.5)))
    sol = tw.solve_unit_settlement(box, 10.0 * MM)
    force = 1500.0
    q = force / (box.width * box.thickness)
    w = cm.plate_settlement(force, box.thickness, sol.force_per_unit_settlement)
    E, nu = box.sand_modulus, 0.3
    expected = (cm.oedometric_settlement(q, 0.007, 0.1 * E, nu) + cm.oedometric_settlement(q, 0.016, 0.5 * E, nu)
                + cm.oedometric_settlement(q, box.height - 0.023, E, nu))
    assert w == pytest.approx(expected, rel=1e-8)
    for bad in (((0.03, 0.5), (0.03, 0.1)), ((0.5, 0.5),), ((0.01, 0.0),)):
        with pytest.raises(ValueError, match="surface layers"):
            tw.solve_unit_settlement(replace(uniform_box(), surface_layers=bad), 10.0 * MM)


def test_a_surface_layer_softens_a_column_that_reaches_it_too():
    # full-height columns (no cushion): in a layer at a factor of 1 the aggregate takes the sand's
    # modulus, as the grains under the plate are as soft under either law
    E_s, E_a, r, H, W = 10.0 * MPA, 30.0 * MPA, 12.5 * MM, 0.33, 0.6
    model = tw.TwinModel(width=W, height=H, plate_width=W, cushion_thickness=0.0, thickness=1.0,
                         sand_modulus=E_s, sand_poisson=0.0, aggregate_modulus=E_a, aggregate_poisson=0.0,
                         column_centres=(0.3,), column_radius=r, column_length=H)
    plain = tw.solve_unit_settlement(model, 10.0 * MM).force_per_unit_settlement
    layered = tw.solve_unit_settlement(replace(model, surface_layers=((0.02, 1.0),)), 10.0 * MM)
    # nu = 0: without the layer, column and sand in parallel, exactly; with it, softer than that but
    # stiffer than the strips each on their own (the column's top 20 mm at E_s in series with the rest,
    # in parallel with the sand: the lower bound, the layer's shear coupling the strips)
    k_col = 1.0 / (0.02 / E_s + (H - 0.02) / E_a) * 2 * r
    k_sand = E_s / H * (W - 2 * r)
    assert plain == pytest.approx((E_a * 2 * r + E_s * (W - 2 * r)) / H, rel=1e-6)
    k = layered.force_per_unit_settlement
    assert k_col + k_sand <= k < plain * (1 - 0.005), (k_col + k_sand, k, plain)


def test_full_height_columns_without_poisson_effect_carry_the_modulus_ratio():
    # columns from base to top under a full-width plate, nu = 0 in both materials: no lateral
    # stress, each material in uniaxial compression eps = w/H, sigma = E eps exactly: n = E_a/E_s
    # and the plate force is the area-weighted sum (Voigt)
    E_s, E_a, r, H, W = 10.0 * MPA, 30.0 * MPA, 12.5 * MM, 0.33, 0.6
    centres = (0.3 - 0.09667, 0.3, 0.3 + 0.09667)
    model = replace(uniform_box(width=W, height=H, poisson=0.0), aggregate_modulus=E_a, cushion_thickness=0.0,
                    column_centres=centres, column_radius=r, column_length=H, footprint_centres=centres,
                    footprint_half_width=r, stress_band=25.0 * MM)
    sol = tw.solve_unit_settlement(model, 10.0 * MM)
    n = cm.stress_concentration_ratio(sol.sigma_column, sol.sigma_soil)
    assert n == pytest.approx(E_a / E_s, rel=1e-8), "expected n = %.6g, FE %.9g" % (E_a / E_s, n)
    a = len(centres) * 2 * r
    k = (E_a * a + E_s * (W - a)) / H
    assert sol.force_per_unit_settlement == pytest.approx(k, rel=1e-8), "expected k = %.9g Pa, FE %.9g Pa" % (
        k, sol.force_per_unit_settlement)


def test_column_centres_and_footprints_follow_the_dem(cfg):
    s, xm = 96.67 * MM, 0.3
    assert tw.column_centres(cfg) == pytest.approx((xm - s, xm, xm + s), abs=1e-12)
    rg = cfg["packing"]["encasement_radius_mm"] * MM
    centres, half = tw.stress_footprints(cfg, cfg["cases"]["C"])
    assert half == pytest.approx(10.0 * MM + 2 * rg)
    # the control reads the widest column's footprints (12.5 mm), in plain sand
    centres_a, half_a = tw.stress_footprints(cfg, cfg["cases"]["A"])
    assert centres_a == centres and half_a == pytest.approx(12.5 * MM + 2 * rg)
    assert tw.stress_footprints(cfg, cfg["cases"]["A"], "column")[1] == pytest.approx(12.5 * MM)
    with pytest.raises(ValueError):
        tw.stress_footprints(cfg, cfg["cases"]["C"], "circle")


def test_mesh_lines_fall_on_every_boundary(cfg):
    model = tw.twin_model(cfg, "E")
    h = 2.5 * MM
    mesh = tw.twin_mesh(model, h)
    xs, ys = tw.mesh_breaks(model)
    lines_x, lines_y = sorted(set(mesh.p[0].round(12))), sorted(set(mesh.p[1].round(12)))
    for b in xs:
        assert min(abs(b - x) for x in lines_x) < 1e-9, "no mesh line at x = %.6g m" % b
    for b in ys:
        assert min(abs(b - y) for y in lines_y) < 1e-9, "no mesh line at y = %.6g m" % b
    assert max(max(a - b for a, b in zip(ls[1:], ls[:-1], strict=True)) for ls in (lines_x, lines_y)) <= h + 1e-12
    # the aggregate is exactly the columns' area
    cells = mesh.p[:, mesh.t]
    dx = cells[0].max(axis=0) - cells[0].min(axis=0)
    dy = cells[1].max(axis=0) - cells[1].min(axis=0)
    col = tw.column_elements(mesh, model)
    assert (dx[col] * dy[col]).sum() == pytest.approx(3 * 2 * model.column_radius * model.column_length, rel=1e-9)


def test_settlements_match_the_reference_model(coarse_study):
    for case, ref in REFERENCE_W_MM.items():
        w = coarse_study["dem"][case]["w_mm"]
        assert w == pytest.approx(ref, rel=0.02), "case %s: reference w = %.3f mm, twin %.4f mm" % (case, ref, w)
        # w does not depend on where n is read
        assert coarse_study["column"][case]["w_mm"] == pytest.approx(w, rel=2e-3)
    w = {c: r["w_mm"] for c, r in coarse_study["dem"].items()}
    assert w["A"] > max(v for c, v in w.items() if c != "A"), w      # columns stiffen the ground
    assert w["B"] > w["C"] > w["D"] and w["E"] > w["F"] > w["D"], w   # wider and longer: stiffer


def test_stress_ratio_matches_the_reference_over_the_bare_columns(coarse_study):
    lo, hi = REFERENCE_N_RANGE
    for case in ("B", "C", "D", "E", "F"):
        n_col, n_dem = coarse_study["column"][case]["n"], coarse_study["dem"][case]["n"]
        assert lo * 0.99 <= n_col <= hi * 1.01, "case %s: reference n in [%g, %g], twin %.3f" % (case, lo, hi, n_col)
        # the DEM's footprint (r + 2 r_g) adds soil to the column's: a lower mean stress there
        assert 1.0 < n_dem < n_col, "case %s: n over r + 2 r_g = %.3f, over r = %.3f" % (case, n_dem, n_col)
    for fp in tw.FOOTPRINTS:
        n_a = coarse_study[fp]["A"]["n"]
        assert n_a == pytest.approx(1.0, abs=0.01), "control in plain sand (%s footprints): n = %.4f" % (fp, n_a)


def test_mesh_convergence(cfg, coarse_study):
    for case in ("A", "D"):
        fine = et.case_result(cfg, case, 2.5 * MM, "dem", "plane_strain")
        coarse = coarse_study["dem"][case]
        assert fine["w_mm"] == pytest.approx(coarse["w_mm"], rel=0.01), "case %s: w = %.5f mm (5 mm), %.5f (2.5 mm)" % (
            case, coarse["w_mm"], fine["w_mm"])
        assert fine["n"] == pytest.approx(coarse["n"], rel=0.02), "case %s: n = %.4f (5 mm), %.4f (2.5 mm)" % (
            case, coarse["n"], fine["n"])


def test_command_line_writes_one_row_per_case(tmp_path):
    out = tmp_path / "elastic_twin.csv"
    et.main(["--scale", "smoke", "--out", str(out), "--h-mm", "10"])
    with open(out) as fh:
        rows = list(csv.DictReader(fh))
    assert tuple(rows[0]) == et.CSV_COLUMNS
    cfg = load_config(scale="smoke")
    assert [r["case"] for r in rows] == list(cfg["cases"])
    by_case = {r["case"]: r for r in rows}
    assert by_case["A"]["column_radius_mm"] == "" and float(by_case["A"]["w_over_control"]) == 1.0
    assert float(by_case["D"]["column_radius_mm"]) == 12.5
    for r in rows:
        assert math.isfinite(float(r["w_mm"])) and float(r["w_mm"]) > 0
        assert 0 < float(r["w_over_control"]) <= 1.0


def test_the_biaxial_moduli_enter_the_continuum_as_their_plane_strain_equivalents(cfg):
    # E' = 10 MPa, nu' = 0.3 of a biaxial test: nu = 0.3/1.3, E = 10 (1 - nu^2)
    E, nu = cm.continuum_moduli({"youngs_modulus_MPa": 10.0, "poisson_ratio": 0.3})
    assert nu == pytest.approx(0.3 / 1.3) and E == pytest.approx(10e6 * (1 - (0.3 / 1.3) ** 2))
    # its in-plane (biaxial) response is the one measured: E' = E/(1 - nu^2), nu' = nu/(1 - nu)
    assert E / (1 - nu ** 2) == pytest.approx(10e6) and nu / (1 - nu) == pytest.approx(0.3)
    assert cm.continuum_moduli({"youngs_modulus_MPa": 10.0, "poisson_ratio": 0.3}, "plane_strain") == (10e6, 0.3)
    with pytest.raises(ValueError):
        cm.continuum_moduli({"youngs_modulus_MPa": 10.0, "poisson_ratio": 0.3}, "guess")
    a = tw.twin_model(cfg, "D")
    assert a.sand_modulus == pytest.approx(E) and a.sand_poisson == pytest.approx(nu)

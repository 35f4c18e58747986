"""theory/: each equation against a limiting case with a known answer, then the routes."""
import csv
import json
import math
import os

import numpy as np
import pytest
from scipy import integrate

from theory import (balaam_booker_plane_cell, balaam_booker_unit_cell, bulging_length, cyclic_ratio_fit, equivalent_radius,
                    priebe_improvement_factor, solve_compatibility, stress_split)
from theory.closed_form import (_zone, coefficient_A, coefficient_B, decay_rho,
                                soil_compression_gradient_zeta,
                                soil_compression_n1)
from theory.kernels import (disc_force_settlement, uniform_disc_settlement)
from theory.pile import friction_from_axial_stress_gradient
from theory.problem import PileSoilUnit
from tests.conftest import DEBIAN_PYTHON, REPO, run

E_S, NU_S, E_A, NU_A, PHI_A = 10e6, 0.3, 30e6, 0.25, math.radians(35)


def unit(**kw):
    base = dict(radius=0.0125, equivalent_radius=0.0148, length=0.25, pile_top_force=33.0, soil_pressure=7.3e3,
                plate_half_width=0.145, soil_modulus=E_S, soil_poisson=NU_S, column_modulus=E_A,
                column_poisson=NU_A, column_friction_angle=PHI_A)
    base.update(kw)
    return PileSoilUnit(**base)


def test_brauns_bulging_length():
    assert bulging_length(0.0125, PHI_A) == pytest.approx(2 * 0.0125 * 1.920982, rel=1e-6)
    with pytest.raises(ValueError, match="radius"):
        bulging_length(-1.0, PHI_A)


def test_equivalent_radius_of_zero_and_uniform_bulge():
    x = np.linspace(0, 0.05, 51)
    assert equivalent_radius(0.01, x, np.zeros_like(x), 0.05) == pytest.approx(0.01, abs=1e-15)
    # a uniform total widening y0 raises the mean radius by y0/2
    assert equivalent_radius(0.01, x, np.full_like(x, 0.002), 0.05) == pytest.approx(0.011, rel=1e-12)


def test_rigid_disc_kernel_is_the_rigid_punch_solution():
    F, a = 100.0, 0.02
    assert disc_force_settlement(F, a, 0.0, E_S, NU_S) == pytest.approx(F * (1 - NU_S ** 2) / (2 * E_S * a), rel=1e-12)
    far = disc_force_settlement(F, a, 100 * a, E_S, NU_S)
    # far field: Boussinesq point load on the axis, F (1+nu) 2(1-nu) / (2 pi E z) + F(1+nu)/(2 pi E z)
    z = 100 * a
    assert far == pytest.approx(F * (1 + NU_S) * (3 - 2 * NU_S) / (2 * math.pi * E_S * z), rel=2e-3)


def _boussinesq_disc_by_quadrature(q, a, z, E, nu):
    # point-load settlement at depth z, radial offset rho: P(1+nu)/(2 pi E R) [2(1-nu) + z^2/R^2]
    def f(rho):
        return 2 * math.pi * rho * q * (1 + nu) / (2 * math.pi * E * math.hypot(rho, z)) * \
            (2 * (1 - nu) + z ** 2 / (rho ** 2 + z ** 2))
    return integrate.quad(f, 0, a, limit=200)[0]


@pytest.mark.parametrize("depth", [0.0, 0.01, 0.1, 0.3])
def test_uniform_disc_matches_boussinesq_integrated(depth):
    q, a = 20e3, 0.145
    expected = _boussinesq_disc_by_quadrature(q, a, depth, E_S, NU_S)
    assert uniform_disc_settlement(q, a, depth, E_S, NU_S) == pytest.approx(expected, rel=1e-8)
    if depth == 0.0:
        assert expected == pytest.approx(2 * q * a * (1 - NU_S ** 2) / E_S, rel=1e-8)


def test_doubling_the_soil_modulus_halves_soil_settlement():
    assert uniform_disc_settlement(1e4, 0.1, 0.05, 2 * E_S, NU_S) == pytest.approx(
        0.5 * uniform_disc_settlement(1e4, 0.1, 0.05, E_S, NU_S), rel=1e-14)
    a = solve_compatibility(unit(), 60).head_settlement
    b = solve_compatibility(unit(soil_modulus=2 * E_S, column_modulus=2 * E_A), 60).head_settlement
    assert b == pytest.approx(a / 2, rel=1e-10)


def test_priebe_check_value():
    assert priebe_improvement_factor(math.radians(35), 1 / 3, 0.1) == pytest.approx(1.402, abs=5e-4)


@pytest.mark.parametrize("cell", [balaam_booker_unit_cell, balaam_booker_plane_cell])
def test_balaam_booker_limits(cell):
    # axisymmetric and plane alike: equal materials change nothing; with nu = 0 the strains
    # decouple and the settlement ratio is 1 / (1 + a (E_c/E_s - 1)), n = E_c/E_s
    ratio, n = cell(E_S, NU_S, E_S, NU_S, 0.2)
    assert ratio == pytest.approx(1.0, abs=1e-12) and n == pytest.approx(1.0, abs=1e-12)
    for a in (0.05, 0.25, 0.5):
        ratio, n = cell(40e6, 0.0, 10e6, 0.0, a)
        assert ratio == pytest.approx(1 / (1 + a * (4 - 1)), rel=1e-12)
        assert n == pytest.approx(4.0, rel=1e-12)
    ratio, n = cell(30e6, 0.25, 10e6, 0.3, 0.25)
    assert 0 < ratio < 1 and n > 1


def test_balaam_booker_plane_cell_solves_its_equations():
    # against the plane-strain equations solved here directly: unknowns eps_x in column and soil,
    # one sigma_x, the walls fixed, one vertical strain
    Ec, nuc, Es, nus, a = 30e6, 0.25, 10e6, 0.3, 0.26
    def lam(E, nu):
        return E * nu / ((1 + nu) * (1 - 2 * nu))

    def G(E, nu):
        return E / (2 * (1 + nu))
    lc, gc, ls, gs = lam(Ec, nuc), G(Ec, nuc), lam(Es, nus), G(Es, nus)
    ey = -1e-3
    A = np.array([[lc + 2 * gc, -(ls + 2 * gs)], [a, 1 - a]])
    exc, exs = np.linalg.solve(A, [(ls - lc) * ey, 0.0])
    syc, sys_ = lc * exc + (lc + 2 * gc) * ey, ls * exs + (ls + 2 * gs) * ey
    ratio, n = balaam_booker_plane_cell(Ec, nuc, Es, nus, a)
    assert n == pytest.approx(syc / sys_, rel=1e-12)
    assert ratio == pytest.approx((ls + 2 * gs) * ey / (a * syc + (1 - a) * sys_), rel=1e-12)
    assert 1 < n < Ec / Es


def test_stress_split_keeps_equilibrium():
    sc, ss = stress_split(22.7e3, 0.26, 9.2)
    assert 0.26 * sc + 0.74 * ss == pytest.approx(22.7e3, rel=1e-12)
    assert sc / ss == pytest.approx(9.2)


def test_cyclic_ratio_fit_recovers_a_known_m():
    w1 = np.array([1e-4, 2e-4, 1.5e-4])
    rest = np.array([1e-5, 2e-5, 0.0])
    assert cyclic_ratio_fit(w1, rest, 42.0 * w1 + rest) == pytest.approx(42.0, rel=1e-12)


def test_closed_form_readings_satisfy_equilibrium():
    """tau of Eq 33 (with the readings) must be -(r/2) d sigma/dy of Eq 28, zone by zone."""
    u = unit()
    y = np.linspace(0.002, u.l0 - 0.002, 50)
    h = 1e-7
    s_plus, _ = _zone(u, 0.0, u.l0, u.equivalent_radius, u.pile_top_force, y + h)
    s_minus, _ = _zone(u, 0.0, u.l0, u.equivalent_radius, u.pile_top_force, y - h)
    _, tau = _zone(u, 0.0, u.l0, u.equivalent_radius, u.pile_top_force, y)
    expected = friction_from_axial_stress_gradient(u.equivalent_radius, (s_plus - s_minus) / (2 * h))   # Eq 24
    assert np.allclose(tau, expected, rtol=1e-5, atol=1e-6)


def test_zeta_is_minus_the_gradient_of_n1_and_kappa_meets_theta():
    y = np.linspace(0.0, 0.3, 31)
    h = 1e-7
    dn1 = (soil_compression_n1(y + h, 0.145, NU_S) - soil_compression_n1(y - h, 0.145, NU_S)) / (2 * h)
    assert np.allclose(soil_compression_gradient_zeta(y, 0.145, NU_S), -dn1, atol=1e-6)
    A, B = coefficient_A(0.0148, NU_A, PHI_A), coefficient_B(0.0148, E_A, E_S, NU_S)
    assert decay_rho(0.0, A, B) == 1.0


def test_numeric_solution_equilibrium_and_convergence():
    u = unit()
    sols = {n: solve_compatibility(u, n) for n in (200, 400)}
    s = sols[200]
    carried = np.sum(2 * math.pi * s.radius * np.diff(s.depth_edges) * s.friction) + s.base_force
    assert carried == pytest.approx(u.pile_top_force, rel=1e-10)
    change = abs(sols[400].head_settlement / s.head_settlement - 1)
    assert change < 1e-3, "top settlement changed %.3g %% from N=200 to N=400" % (100 * change)
    # compatibility at the head (not a collocation point) holds to the discretisation error
    assert s.soil_head_settlement == pytest.approx(s.head_settlement, rel=5e-3)


def test_numeric_limit_rigid_column_carries_its_load_by_a_uniform_settlement():
    """A very stiff column settles as a rigid body: compression vanishes, w11 = w12 everywhere."""
    s = solve_compatibility(unit(column_modulus=1e6 * E_A), 100)
    assert s.head_settlement > 0
    assert s.soil_head_settlement == pytest.approx(s.head_settlement, rel=1e-2)


def _read_csv(path):
    with open(path) as fh:
        return list(csv.DictReader(fh))


COLUMNS = ("case,r_mm,re_mm,l_mm,n,w_paper_mm,w_numeric_mm,w_closed_mm,err_numeric_pct,err_closed_pct,"
           "w_as_printed_mm,err_as_printed_pct,w_constant_mm,err_constant_pct").split(",")


@pytest.fixture(scope="module")
def paper_cli(tmp_path_factory):
    """`python -m theory paper` in the venv: (its result, its output directory)."""
    import sys
    out = tmp_path_factory.mktemp("theory_paper")
    return run([sys.executable, "-m", "theory", "paper", "--out", str(out)], cwd=REPO), out


def test_cli_paper_table3_end_to_end(paper_cli):
    res, out = paper_cli
    assert res.returncode == 0, res.stderr
    rows = _read_csv(out / "paper_table3.csv")
    assert list(rows[0].keys()) == COLUMNS
    assert [r["case"] for r in rows] == ["B", "C", "E", "F", "D"]
    summary = json.loads((out / "paper_table3.json").read_text())
    for route in ("numeric", "closed", "as_printed"):
        assert summary["m"][route] > 0
    for route in ("numeric", "closed", "as_printed", "constant"):
        errs = [float(r["err_%s_pct" % route]) for r in rows]
        assert summary["max_abs_err_pct"][route] == pytest.approx(max(map(abs, errs)), abs=1e-4)
    # the comparison table names both readings and the constant predictor
    for word in ("consistent  numeric", "consistent  closed", "as_printed  closed", "constant"):
        assert word in res.stdout, res.stdout


@pytest.mark.subprocess
def test_theory_runs_on_debian_numpy_too(paper_cli, tmp_path):
    """The same CLI under Debian's Python (numpy 1.24, the YADE side) gives the same table."""
    assert os.path.exists(DEBIAN_PYTHON), "Debian's python3 is missing (installed by make)"
    a, b = paper_cli[1], tmp_path / "debian"
    assert paper_cli[0].returncode == 0
    res = run([DEBIAN_PYTHON, "-c", "import numpy; assert numpy.__version__.startswith('1.'), numpy.__version__"])
    assert res.returncode == 0, res.stderr
    res = run([DEBIAN_PYTHON, "-m", "theory", "paper", "--out", str(b)], cwd=REPO)
    assert res.returncode == 0, res.stderr
    for ra, rb in zip(_read_csv(a / "paper_table3.csv"), _read_csv(b / "paper_table3.csv"), strict=True):
        for k in COLUMNS[1:]:
            assert float(ra[k]) == pytest.approx(float(rb[k]), rel=1e-6, abs=1e-6)

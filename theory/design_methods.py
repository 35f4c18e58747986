"""Two established design methods beside the paper's model: Priebe (1995), Balaam & Booker (1981)."""
import math


def priebe_active_earth_pressure(column_friction_angle):
    """K_ac = tan^2(45 deg - phi_c / 2) (-), phi_c in rad."""
    return math.tan(math.pi / 4 - column_friction_angle / 2) ** 2


def priebe_f(soil_poisson, replacement):
    """f = (1 - nu_s)(1 - a) / (1 - 2 nu_s + a) (-), Priebe (1995)."""
    return (1.0 - soil_poisson) * (1.0 - replacement) / (1.0 - 2.0 * soil_poisson + replacement)


def priebe_stress_ratio(column_friction_angle, soil_poisson, replacement):
    """Priebe's stress concentration ratio sigma_c / sigma_s = (1/2 + f) / (K_ac f) (-)."""
    f = priebe_f(soil_poisson, replacement)
    return (0.5 + f) / (priebe_active_earth_pressure(column_friction_angle) * f)


def priebe_improvement_factor(column_friction_angle, soil_poisson, replacement):
    """Priebe's basic improvement factor n0 = 1 + a [(1/2 + f)/(K_ac f) - 1] (-).

    Assumptions: rigid, incompressible column material at its active limit, unit cell, no
    overburden. Check: nu_s = 1/3, phi_c = 35 deg, a = 0.1 gives n0 = 1.402.
    A settlement comes from it as w = w_unreinforced / n0.
    """
    if not 0 < replacement < 1:
        raise ValueError("replacement ratio a must be in (0, 1), got %r" % replacement)
    return 1.0 + replacement * (priebe_stress_ratio(column_friction_angle, soil_poisson, replacement) - 1.0)


def _lame(youngs_modulus, poisson_ratio):
    lam = youngs_modulus * poisson_ratio / ((1 + poisson_ratio) * (1 - 2 * poisson_ratio))
    shear = youngs_modulus / (2 * (1 + poisson_ratio))
    return lam, shear


def balaam_booker_unit_cell(column_modulus, column_poisson, soil_modulus, soil_poisson, replacement):
    """Balaam & Booker (1981) elastic unit cell under a rigid raft (equal vertical strain).

    A column (radius a) in a soil annulus (outer radius b, a^2/b^2 = replacement), both
    linear elastic; the cell's outer wall is radially fixed; column and soil share one vertical
    strain; the radial stress and displacement are continuous at the interface (Lame solution
    u = C1 r + C2 / r in the annulus, uniform radial strain in the column).

    Returns (settlement_ratio, stress_ratio): the settlement of the reinforced cell over that of
    the soil alone (oedometric, modulus lambda_s + 2 G_s), and sigma_c / sigma_s.
    Checks: equal materials give (1, 1); nu = 0 gives 1 / (1 + a (E_c/E_s - 1)).
    """
    if not 0 < replacement < 1:
        raise ValueError("replacement ratio must be in (0, 1), got %r" % replacement)
    lc, gc = _lame(column_modulus, column_poisson)
    ls, gs = _lame(soil_modulus, soil_poisson)
    a = 1.0
    b = a / math.sqrt(replacement)
    ez = -1.0                                   # unit vertical shortening (compression < 0)
    # radial displacement u_a at the interface, linear: column sigma_r = soil sigma_r
    # column: sigma_r = lc (2 u/a + ez) + 2 gc u/a
    # soil:   C1 = u a / (a^2 - b^2); sigma_r(a) = ls (2 C1 + ez) + 2 gs C1 (1 + b^2/a^2)
    c1_per_u = a / (a ** 2 - b ** 2)
    lhs = (2 * lc + 2 * gc) / a - (2 * ls * c1_per_u + 2 * gs * c1_per_u * (1 + b ** 2 / a ** 2))
    rhs = (ls - lc) * ez
    u = rhs / lhs
    c1 = c1_per_u * u
    sigma_c = lc * (2 * u / a + ez) + 2 * gc * ez
    sigma_s = ls * (2 * c1 + ez) + 2 * gs * ez
    mean = replacement * sigma_c + (1 - replacement) * sigma_s
    oedometric = (ls + 2 * gs) * ez
    return oedometric / mean, sigma_c / sigma_s


def balaam_booker_plane_cell(column_modulus, column_poisson, soil_modulus, soil_poisson, replacement):
    """Balaam & Booker's (1981) unit cell in plane strain: a column strip beside a soil strip.

    The plane reading of :func:`balaam_booker_unit_cell` for the plane model: a column of width 2r
    in a cell of width s between smooth, laterally fixed walls, both materials linear elastic in
    plane strain (no out-of-plane strain), under a rigid plate (one vertical strain for both).
    Lateral equilibrium: one horizontal stress sigma_x in the column and in the soil; the walls
    fixed: a eps_x,c + (1 - a) eps_x,s = 0, a = 2r/s the plane replacement ratio. With
    M = lambda + 2G each material's sigma_x = M eps_x + lambda eps_y, sigma_y = lambda eps_x + M eps_y.

    Returns (settlement_ratio, stress_ratio): the settlement of the reinforced cell over that of
    the soil alone (oedometric, M_s), and sigma_y,c / sigma_y,s. Any consistent stress unit.
    Checks: equal materials give (1, 1); nu = 0 gives n = E_c/E_s and 1 / (1 + a (E_c/E_s - 1)).
    """
    if not 0 < replacement < 1:
        raise ValueError("replacement ratio must be in (0, 1), got %r" % replacement)
    lc, gc = _lame(column_modulus, column_poisson)
    ls, gs = _lame(soil_modulus, soil_poisson)
    mc, ms = lc + 2 * gc, ls + 2 * gs
    ey = -1.0                                   # unit vertical shortening (compression < 0)
    a = replacement
    ex_c = (ls - lc) * ey / (mc + ms * a / (1 - a))
    ex_s = -a / (1 - a) * ex_c
    sigma_c = lc * ex_c + mc * ey
    sigma_s = ls * ex_s + ms * ey
    mean = a * sigma_c + (1 - a) * sigma_s
    return ms * ey / mean, sigma_c / sigma_s

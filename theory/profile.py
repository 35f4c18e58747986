"""Settlement of soil (Eq 17) and column (Eq 22) for a given friction and axial-stress profile.

Used to turn the closed-form stresses (Eqs 28-47) into settlements; the numerical solution
(theory/numeric.py) builds the same terms as matrices.
"""
from dataclasses import dataclass

import numpy as np

from .kernels import base_reaction_settlement, friction_ring_settlement, soil_load_settlement
from .pile import axial_strain


@dataclass
class StressProfile:
    """Axial stress and skin friction along the column, and the base reaction.

    depth : y below the column head (m), quadrature nodes; weight : quadrature weights (m);
    radius : column radius at each node (m); axial_stress : sigma_y (Pa); skin_friction : tau_y (Pa);
    base_force : P_R (N).
    """
    depth: np.ndarray
    weight: np.ndarray
    radius: np.ndarray
    axial_stress: np.ndarray
    skin_friction: np.ndarray
    base_force: float


def gauss_nodes(a, b, n):
    """Gauss-Legendre nodes and weights on [a, b]."""
    x, w = np.polynomial.legendre.leggauss(n)
    return 0.5 * (b - a) * x + 0.5 * (a + b), 0.5 * (b - a) * w


def friction_settlement_at(unit, prof, y, correction):
    """Settlement (m) at depth y caused by the skin friction of ``prof`` (Eqs 12 / 19)."""
    return float(np.sum(friction_ring_settlement(prof.skin_friction, prof.radius, prof.weight, y - prof.depth,
                                                 unit.soil_modulus, unit.soil_poisson, correction)))


def soil_settlement(unit, prof, y):
    """w11 at depth y (m), Eq 17: w_PR + w_uu + w_tt + w_Ps, all with beta_R."""
    w_base = base_reaction_settlement(prof.base_force, unit.radius, unit.length - y,
                                      unit.soil_modulus, unit.soil_poisson, unit.beta_R)
    w_fric = friction_settlement_at(unit, prof, y, unit.beta_R)
    w_load = soil_load_settlement(unit.soil_pressure, unit.plate_half_width, y,
                                  unit.soil_modulus, unit.soil_poisson, unit.beta_R)
    return float(w_base) + w_fric + float(w_load)


def column_base_settlement(unit, prof):
    """Settlement of the soil under the column base (m): w_PRa + w_uua + w_tta of Eq 22, with xi_R.

    Reading of Eq 22: the surface soil load also settles the soil under the base (xi_R w_Ps(l));
    without it w11 = w12 cannot hold at the base, where column and soil touch.
    """
    w = base_reaction_settlement(prof.base_force, unit.radius, 0.0, unit.soil_modulus, unit.soil_poisson, unit.xi_R)
    w += friction_settlement_at(unit, prof, unit.length, unit.xi_R)
    w += soil_load_settlement(unit.soil_pressure, unit.plate_half_width, unit.length,
                              unit.soil_modulus, unit.soil_poisson, unit.xi_R)
    return float(w)


def column_compression(unit, prof, y_from=0.0):
    """w_ua + w_ta of Eq 21 from depth ``y_from`` to the base (m)."""
    eps = axial_strain(prof.axial_stress, prof.skin_friction, unit.column_modulus,
                       unit.column_poisson, unit.column_friction_angle)
    below = prof.depth >= y_from
    return float(np.sum(eps[below] * prof.weight[below]))


def column_settlement(unit, prof, y=0.0):
    """w12 at depth y (m), Eq 22: base settlement plus the compression below y."""
    return column_base_settlement(unit, prof) + column_compression(unit, prof, y)

"""The column itself: axial equilibrium (Eqs 23-26) and compression (Eq 21)."""
import math

import numpy as np


def axial_strain(axial_stress, skin_friction, column_modulus, column_poisson, column_friction_angle):
    """Vertical strain of the column (-), integrand of Eq 21.

    .. math:: \\varepsilon = \\frac{1}{E_a}\\left[\\sigma_y - 2\\mu_a \\frac{\\tau_y}{\\tan\\varphi_a}\\right]

    axial_stress sigma_y (Pa, compression > 0); skin_friction tau_y (Pa, > 0 when the soil
    holds the column up); column_modulus E_a (Pa). The second term is the paper's lateral
    stress tau/tan(phi_a) on the column's side turned into a vertical strain by Poisson's effect.
    """
    return (np.asarray(axial_stress, float)
            - 2.0 * column_poisson * np.asarray(skin_friction, float) / math.tan(column_friction_angle)) / column_modulus


def friction_from_axial_stress_gradient(radius, dsigma_dy):
    """Equilibrium of a column slice, Eq 24: tau = -(r/2) d(sigma)/dy (Pa)."""
    return -0.5 * radius * np.asarray(dsigma_dy, float)


def head_stress(pile_top_force, radius):
    """Eq 25: sigma at the column head, P / (pi r^2) (Pa)."""
    return pile_top_force / (math.pi * radius ** 2)

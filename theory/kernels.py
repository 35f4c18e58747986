"""Elastic half-space settlement kernels of the soil (paper Eqs 5-20).

One influence function serves every load on the soil: the on-axis settlement of a rigid disc
(radius a, total force F) in an elastic half-space at vertical distance d from the disc
(Eqs 6-8):

.. math:: w(d) = \\frac{F (1+\\mu_s)}{2\\pi E_s a}\\,\\alpha(d, a), \\quad
          \\alpha = 2(1-\\mu_s)\\left(\\frac{\\pi}{2} - \\arctan\\frac{d}{a}\\right) + \\frac{d a}{d^2 + a^2}

At d = 0 this is the exact rigid-punch settlement F (1 - mu^2) / (2 E a).

Readings (see theory/README.md, table of readings):
- Eq 5 prints f = 2 P_R / (pi r^2); the kernel above uses the mean pressure f = P_R/(pi r^2),
  for which Eq 6 is the exact rigid-disc solution. Eqs 9 and 18 then carry a factor 1/2
  against their print.
- Eqs 9, 13 and 20 leave the depth dependence unstated (Eq 9 has none): the kernel is
  evaluated at the vertical distance |y - s| between the point (depth y) and the load (depth s).
- Eqs 12/19: a ring of skin friction tau ds at radius rho is the disc force 2 pi rho tau ds,
  which gives tau ds (1 + mu)/E * alpha, twice the print's 1/(2E): the same force must settle
  the soil by the same amount whether it is the base reaction or friction.
- Eq 14: the soil load P_s is a pressure q_s on a disc of radius a = D/2 (D the plate width);
  eta + chi (Eqs 15-16) is exactly the Boussinesq on-axis bracket, whose prefactor is
  q a (1 + mu)/E. The printed factor 4/pi is dropped.

These are the kernels of the reading ``consistent``; the printed ones (Eqs 9, 12, 13b, 14 as
printed, reading ``as_printed``) are switches of theory/closed_form.head_soil_settlement.
"""
import math

import numpy as np


def rigid_disc_influence(distance, radius, poisson_ratio):
    """alpha of Eqs 8, 13, 20 (-): on-axis influence of a rigid disc at vertical distance d.

    distance : |d| (m), >= 0; radius : a (m), > 0; poisson_ratio : mu_s (-).
    """
    d = np.abs(np.asarray(distance, float))
    delta = 2.0 * (1.0 - poisson_ratio)          # Eq 7
    return delta * (math.pi / 2 - np.arctan(d / radius)) + d * radius / (d ** 2 + radius ** 2)


def disc_force_settlement(force, radius, distance, youngs_modulus, poisson_ratio):
    """Settlement (m) at vertical distance d from a disc of radius a carrying ``force`` (N), Eq 6.

    With f = force / (pi a^2) (mean pressure, reading of Eq 5):
    w = (1 + mu) f a / (2 E) * alpha = force (1 + mu) / (2 pi E a) * alpha.
    """
    return force * (1.0 + poisson_ratio) / (2.0 * math.pi * youngs_modulus * radius) * \
        rigid_disc_influence(distance, radius, poisson_ratio)


def base_reaction_settlement(base_force, radius, distance, youngs_modulus, poisson_ratio, correction):
    """w_PR (Eq 9, soil side, correction beta_R) or w_PRa (Eq 18, pile side, xi_R), in m.

    The settlement at vertical distance ``distance`` from the pile base caused by the base
    reaction P_R (N) on a disc of the base radius. At distance 0:
    correction * P_R (1 - mu^2) / (2 E r) (print: without the 1/2, see module docstring).
    """
    return correction * disc_force_settlement(base_force, radius, distance, youngs_modulus, poisson_ratio)


def friction_ring_settlement(friction, ring_radius, ds, distance, youngs_modulus, poisson_ratio, correction):
    """Settlement (m) caused by skin friction tau (Pa) on a ring of height ds (m), Eqs 12-13, 19-20.

    The ring carries 2 pi rho tau ds (N) and acts as a disc of radius rho at its depth.
    """
    force = 2.0 * math.pi * ring_radius * friction * ds
    return correction * disc_force_settlement(force, ring_radius, distance, youngs_modulus, poisson_ratio)


def boussinesq_bracket(depth, radius, poisson_ratio):
    """eta + chi of Eqs 15-16 (-): Boussinesq on-axis bracket of a uniformly loaded disc.

    .. math:: \\eta + \\chi = 2(1-\\mu)(\\sqrt{1+s^2} - s) + s\\,(1 - s/\\sqrt{1+s^2}), \\quad s = y/a
    """
    s = np.asarray(depth, float) / radius
    root = np.sqrt(1.0 + s ** 2)
    return 2.0 * (1.0 - poisson_ratio) * (root - s) + s * (1.0 - s / root)


def uniform_disc_settlement(pressure, radius, depth, youngs_modulus, poisson_ratio):
    """On-axis settlement (m) at depth y under a uniform pressure q (Pa) on a disc of radius a.

    Boussinesq: w = q a (1 + mu) / E * (eta + chi); at y = 0, 2 q a (1 - mu^2) / E.
    """
    return pressure * radius * (1.0 + poisson_ratio) / youngs_modulus * \
        boussinesq_bracket(depth, radius, poisson_ratio)


def soil_load_settlement(soil_pressure, plate_half_width, depth, youngs_modulus, poisson_ratio, correction):
    """w_Ps of Eq 14 (m): soil pressure q_s = P_s on a disc of radius D/2, with beta_R."""
    return correction * uniform_disc_settlement(soil_pressure, plate_half_width, depth,
                                                youngs_modulus, poisson_ratio)

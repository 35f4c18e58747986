"""Bulging of the encased column: Brauns' bulging length and the equivalent radius (Eqs 2-4)."""
import math

import numpy as np


def bulging_length(radius, friction_angle):
    """Brauns (1978) depth of the bulging zone, paper Eq 2.

    .. math:: l_0 = 2 r \\tan(45^\\circ + \\varphi_a / 2)

    radius : r, initial column radius (m), > 0
    friction_angle : phi_a, internal friction angle of the aggregate (rad), in (0, pi/2)
    returns l_0 (m)
    """
    if radius <= 0:
        raise ValueError("radius must be > 0 m, got %r" % radius)
    if not 0 < friction_angle < math.pi / 2:
        raise ValueError("friction_angle must be in (0, pi/2) rad, got %r" % friction_angle)
    return 2.0 * radius * math.tan(math.pi / 4 + friction_angle / 2)


def _integral(y, x):
    # trapezoid rule written out: np.trapz is gone in numpy 2, np.trapezoid absent in 1.24
    y, x = np.asarray(y, float), np.asarray(x, float)
    return float(np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(x)))


def equivalent_radius(radius, depth, widening, l0):
    """Equivalent radius r_e of the bulging zone from a bulge profile, paper Eqs 3-4.

    .. math:: S_1 = S_0 + \\int_0^{l_0} y(x)\\,dx, \\quad S_0 = 2 r l_0, \\quad r_e = r S_1 / S_0

    Reading: the paper's S_0 = 2 r l_0 is the column's longitudinal section (width 2r times
    l_0), so S_1 is the bulged section only if y(x) is the *total width increase* over both
    sides at depth x; then r_e = r + \\int_0^{l_0} y dx / (2 l_0) is the mean radius over
    the bulging zone. Pass the sum of both sides' outward displacements as ``widening``.
    (Eq 4 as printed, r_e = r S_1/S_0, gives r + r \\int y dx/(2 r l_0): the same thing.)

    radius : r (m); depth : x, depths below the column top (m), increasing;
    widening : y(x), total width increase (m); l0 : bulging length (m), > 0.
    returns r_e (m)
    """
    depth = np.asarray(depth, float)
    widening = np.asarray(widening, float)
    if depth.shape != widening.shape or depth.size < 2:
        raise ValueError("depth and widening must be arrays of equal length >= 2")
    if l0 <= 0:
        raise ValueError("l0 must be > 0 m, got %r" % l0)
    inside = depth <= l0
    x = depth[inside]
    y = widening[inside]
    if x.size < 2:
        raise ValueError("the profile needs at least two points within 0..l0 = %g m" % l0)
    s0 = 2.0 * radius * l0
    s1 = s0 + _integral(y, x)
    return radius * s1 / s0

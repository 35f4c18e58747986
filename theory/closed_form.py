"""The paper's closed-form stresses (Eqs 28-48), in the reading documented in theory/README.md.

Structure found by differentiating the printed forms (it fixes the readings):
- rho(y) = ((A y + B)/B)^(B/A^2) exp(-y/A) (Eq 29) solves (A y + B) rho' = -y rho, so that
  tau = -(r/2) d(sigma)/dy (Eq 24) gives the rho*v term of Eq 33 exactly (v = y/(Ay+B), Eq 34).
- kappa_1 (Eq 30) is rho evaluated from the zone's bottom: kappa_1(y) = rho(l0 - y + r_e). The
  printed exponent '- D' with D = (l0 - y - r_e)/A (Eq 31) is read as -(l0 - y + r_e)/A: only
  then is kappa_1(l0) = theta_1 (Eq 39); the printed sign makes kappa_1 e^(2 r_e/A) ~ 270x larger
  (d(kappa_1)/dy = kappa_1 psi_1, Eq 35, holds for both: a constant factor). Same for kappa_2 (Eq 43).
- Equilibrium then gives the kappa term of tau with a minus sign (Eqs 33, 44 print plus).
- n_1 (Eq 32) = a [(eta+chi)(0) - (eta+chi)(y)] with a = D/2: the compression of the soil
  between the head and depth y under the soil load (Eqs 14-16); zeta (Eq 36) = -dn_1/dy when
  (1 - 2 mu_s) multiplies only its first term (the bracket of Eq 36).
- The P_s terms are not inside the P/(pi r^2) bracket (Eqs 28, 42, 44): with P_s a pressure
  they are stresses only outside it, and zeta then matches -(r/2) d/dy of the n_1 term exactly.
- Eq 38 prints f for P: P_R of the bulging zone is pi r_e^2 sigma(l0) (Eq 26), which also keeps
  the rho(l0) term that Eq 38 drops; equilibrium makes Eq 41's P_1 the same number.
- Non-bulging zone (Eqs 42-47): A, B at r (Eq 48's 'r e' read as r_e in the bulging zone, r
  below it); rho in the zone's own depth y - l0; n_1 as n_1(y) - n_1(l0) so that sigma(l0+) =
  P_1/(pi r^2) to leading order; n_3 (Eq 46, never defined) = n_1(l) - n_1(l0), as n_2 = n_1(l0).

The paragraphs above are the reading ``consistent``. Each place where they depart from the print
is a switch of theory/readings.py; the reading ``as_printed`` keeps the print wherever it is
dimensionally consistent (table of switches in theory/README.md). Every function below takes
``reading`` (default ``consistent``) and branches only at its switches.
"""
import math

import numpy as np

from .kernels import (base_reaction_settlement, boussinesq_bracket, friction_ring_settlement, rigid_disc_influence,
                      soil_load_settlement)
from .pile import head_stress
from .profile import StressProfile, gauss_nodes, soil_settlement
from .readings import CONSISTENT, get_reading


def coefficient_A(radius, column_poisson, column_friction_angle):
    """A of Eq 48 (m): mu_a r / tan(phi_a)."""
    return column_poisson * radius / math.tan(column_friction_angle)


def coefficient_B(radius, column_modulus, soil_modulus, soil_poisson):
    """B of Eq 48 (m^2): 3 pi E_a r^2 (1 - mu_s) / (16 E_s)."""
    return 3.0 * math.pi * column_modulus * radius ** 2 * (1.0 - soil_poisson) / (16.0 * soil_modulus)


def decay_rho(y, A, B):
    """rho of Eq 29 (-), written with log1p for large B/A^2."""
    y = np.asarray(y, float)
    return np.exp((B / A ** 2) * np.log1p(A * y / B) - y / A)


def decay_rate_v(y, A, B):
    """v of Eq 34 / psi of Eqs 35, 45 (1/m): -d(ln rho)/dy = y / (A y + B)."""
    y = np.asarray(y, float)
    return y / (A * y + B)


def soil_compression_n1(y, plate_half_width, soil_poisson):
    """n_1 of Eq 32 (m): a [(eta+chi)(0) - (eta+chi)(y)], a = D/2."""
    a = plate_half_width
    return a * (boussinesq_bracket(0.0, a, soil_poisson) - boussinesq_bracket(y, a, soil_poisson))


def soil_compression_gradient_zeta(y, plate_half_width, soil_poisson, printed=False):
    """zeta of Eq 36 (-), q = sqrt(y^2 + a^2).

    Default (switch ``zeta`` = 'derivative'): (1 - 2 mu)(y/q - 1) - y a^2 / q^3, which is -dn_1/dy.
    ``printed``: (1 - 2 mu)((y/q - 1) - y a^2 / q^3), Eq 36 as printed; not the derivative of n_1.
    """
    y = np.asarray(y, float)
    a = plate_half_width
    q = np.sqrt(y ** 2 + a ** 2)
    if printed:
        return (1.0 - 2.0 * soil_poisson) * ((y / q - 1.0) - y * a ** 2 / q ** 3)
    return (1.0 - 2.0 * soil_poisson) * (y / q - 1.0) - y * a ** 2 / q ** 3


def reflected_decay_kappa(u, A, B, radius, printed=False):
    """kappa of Eqs 30, 43 (-) at u = (zone bottom) - y + radius.

    Default (switch ``kappa_exponent`` = 'reflected'): rho(u), exponent -u/A.
    ``printed``: exponent -(bottom - y - radius)/A = -(u - 2 radius)/A, i.e. rho(u) e^(2 radius/A).
    Both have d(ln kappa)/dy = psi (Eqs 35, 45): a constant factor leaves the log-derivative alone.
    Only Eq 39 (theta_1 = kappa_1(l0)) tells them apart, and the size: e^(2 r/A) =
    e^(2 tan(phi_a)/mu_a) = 270 for phi_a = 35 deg, mu_a = 0.25, whatever the radius.
    """
    kappa = decay_rho(u, A, B)
    if printed:
        return kappa * math.exp(2.0 * radius / A)
    return kappa


def _coefficients(unit, radius, reading):
    """A, B of Eq 48 for a zone of radius ``radius`` (switch ``coefficient_radius``)."""
    r = radius if reading.coefficient_radius == "zone" else unit.equivalent_radius
    return (coefficient_A(r, unit.column_poisson, unit.column_friction_angle),
            coefficient_B(r, unit.column_modulus, unit.soil_modulus, unit.soil_poisson))


def _soil_load_stress_coefficient(unit, radius):
    """4 beta_R P_s (1 + mu) / (pi r (1 - mu^2)) (Pa/m): the n_1 factor of Eqs 28, 42, outside P/(pi r^2)."""
    mu = unit.soil_poisson
    return 4.0 * unit.beta_R * unit.soil_pressure * (1.0 + mu) / (math.pi * radius * (1.0 - mu ** 2))


def _zone(unit, top, bottom, radius, head_force, y, reading=CONSISTENT):
    """sigma and tau (Pa) in one zone [top, bottom] of radius ``radius`` with head force N (N)."""
    reading = get_reading(reading)
    A, B = _coefficients(unit, radius, reading)
    ratio = unit.beta_R / unit.xi_R
    mu = unit.soil_poisson
    t = y - top if reading.lower_zone_depth == "zone" else y      # depth in rho, v (top = 0 above l0)
    u = bottom - y + radius                       # reflected coordinate of kappa
    rho = decay_rho(t, A, B)
    kappa = reflected_decay_kappa(u, A, B, radius, printed=reading.kappa_exponent == "printed")
    c_load = _soil_load_stress_coefficient(unit, radius)
    n1 = soil_compression_n1(y, unit.plate_half_width, mu)
    if reading.lower_zone_n1 == "relative":
        n1 = n1 - soil_compression_n1(top, unit.plate_half_width, mu)
    zeta = soil_compression_gradient_zeta(y, unit.plate_half_width, mu, printed=reading.zeta == "printed")
    sign = -1.0 if reading.kappa_friction_sign == "equilibrium" else 1.0
    head = head_stress(head_force, radius)                                   # Eq 25
    sigma = head * (rho + ratio * kappa) + c_load * n1                       # Eqs 28 / 42
    tau = head_force / (2.0 * math.pi * radius) * (rho * decay_rate_v(t, A, B)
                                                   + sign * ratio * kappa * decay_rate_v(u, A, B)) \
        + 0.5 * radius * c_load * zeta                                       # Eqs 33 / 44
    return sigma, tau


def zone_base_force(unit, top, bottom, radius, head_force, reading=CONSISTENT):
    """P_R of a zone (N), switch ``zone_forces``.

    'equilibrium': pi r^2 sigma(bottom) (Eq 26).
    'printed': Eqs 38 / 46, f of Eq 38 read as the zone's head force (a force is needed there):
    N (beta_R/xi_R) theta + 4 beta_R P_s r (1 + mu)/(1 - mu^2) n, theta = rho(r) (Eqs 39, 47),
    n = n_1(bottom) (n_2, Eq 40), or n_1(bottom) - n_1(top) when ``lower_zone_n1`` = 'relative'.
    The print drops the rho(bottom) term that pi r^2 sigma(bottom) carries.
    """
    reading = get_reading(reading)
    if reading.zone_forces == "equilibrium":
        sigma, _ = _zone(unit, top, bottom, radius, head_force, np.array([bottom]), reading)
        return math.pi * radius ** 2 * float(sigma[0])
    A, B = _coefficients(unit, radius, reading)
    mu = unit.soil_poisson
    theta = float(decay_rho(radius, A, B))
    n = float(soil_compression_n1(bottom, unit.plate_half_width, mu))
    if reading.lower_zone_n1 == "relative":
        n -= float(soil_compression_n1(top, unit.plate_half_width, mu))
    return head_force * unit.beta_R / unit.xi_R * theta + \
        4.0 * unit.beta_R * unit.soil_pressure * radius * (1.0 + mu) / (1.0 - mu ** 2) * n


def closed_form_profile(unit, nodes_per_zone=200, reading=CONSISTENT):
    """Stress profile of the closed form over the whole column (bulging zone, then the rest).

    Returns (profile, P_1): P_1 is the head force of the non-bulging zone, pi r_e^2 sigma(l0)
    ('equilibrium') or Eq 41, P - integral of 2 pi r_e tau over the bulging zone ('printed',
    F of Eq 41 read as P, the only head load there is). The two agree when tau obeys
    equilibrium (kappa_friction_sign = 'equilibrium'), not with the printed + sign.
    """
    reading = get_reading(reading)
    l0, l = unit.l0, unit.length
    parts = []
    y, w = gauss_nodes(0.0, l0, nodes_per_zone)
    s, t = _zone(unit, 0.0, l0, unit.equivalent_radius, unit.pile_top_force, y, reading)
    parts.append((y, w, np.full_like(y, unit.equivalent_radius), s, t))
    if reading.zone_forces == "equilibrium":
        p1 = zone_base_force(unit, 0.0, l0, unit.equivalent_radius, unit.pile_top_force, reading)   # Eqs 38, 41
    else:
        p1 = unit.pile_top_force - float(np.sum(2.0 * math.pi * unit.equivalent_radius * t * w))      # Eq 41
    base = p1 if reading.zone_forces == "equilibrium" else \
        zone_base_force(unit, 0.0, l0, unit.equivalent_radius, unit.pile_top_force, reading)       # Eq 38
    if l > l0 * (1 + 1e-12):
        y, w = gauss_nodes(l0, l, nodes_per_zone)
        s, t = _zone(unit, l0, l, unit.radius, p1, y, reading)
        parts.append((y, w, np.full_like(y, unit.radius), s, t))
        base = zone_base_force(unit, l0, l, unit.radius, p1, reading)                            # Eq 46
    cat = [np.concatenate([p[k] for p in parts]) for k in range(5)]
    return StressProfile(depth=cat[0], weight=cat[1], radius=cat[2], axial_stress=cat[3],
                         skin_friction=cat[4], base_force=base), p1


def head_soil_settlement(unit, prof, reading=CONSISTENT):
    """w11 at the head (m), Eq 17 = w_PR + w_uu + w_tt + w_Ps at y = 0, kernels by switch.

    All 'disc'/'point'/'boussinesq' (reading ``consistent``) is theory.profile.soil_settlement
    at y = 0. The printed kernels:
    - ``base_kernel`` 'printed', Eq 9: beta_R (1 - mu^2) P_R / (E_s r), no depth (Eq 6 at zero
      distance with f = 2 P_R/(pi r^2) of Eq 5); 'disc': the kernel at distance l, mean pressure;
    - ``friction_kernel`` 'printed', Eq 12: beta_R tau (1 + mu)/(2 E_s) alpha dy; 'disc': twice it;
    - ``friction_distance`` 'printed', Eq 13b: alpha_3 at y - l0 below l0 (alpha_2 at y above,
      Eq 13a); 'point': at the distance y from the head in both zones;
    - ``soil_load_kernel`` 'printed', Eq 14: the factor 4/pi kept; 'boussinesq': dropped.
    """
    reading = get_reading(reading)
    if (reading.base_kernel, reading.friction_kernel, reading.friction_distance, reading.soil_load_kernel) == \
            ("disc", "disc", "point", "boussinesq"):
        return soil_settlement(unit, prof, 0.0)
    E, mu, beta = unit.soil_modulus, unit.soil_poisson, unit.beta_R
    if reading.base_kernel == "printed":
        w_base = beta * (1.0 - mu ** 2) * prof.base_force / (E * unit.radius)                     # Eq 9
    else:
        w_base = float(base_reaction_settlement(prof.base_force, unit.radius, unit.length, E, mu, beta))
    distance = prof.depth.copy()
    if reading.friction_distance == "printed":
        below = prof.depth > unit.l0
        distance[below] = prof.depth[below] - unit.l0                                            # Eq 13b
    if reading.friction_kernel == "printed":
        w_fric = float(np.sum(beta * prof.skin_friction * (1.0 + mu) / (2.0 * E) *
                              rigid_disc_influence(distance, prof.radius, mu) * prof.weight))    # Eq 12
    else:
        w_fric = float(np.sum(friction_ring_settlement(prof.skin_friction, prof.radius, prof.weight, distance,
                                                       E, mu, beta)))
    w_load = float(soil_load_settlement(unit.soil_pressure, unit.plate_half_width, 0.0, E, mu, beta))
    if reading.soil_load_kernel == "printed":
        w_load *= 4.0 / math.pi                                                                  # Eq 14
    return float(w_base) + w_fric + w_load


def head_stress_mismatch(unit, reading=CONSISTENT):
    """sigma(0) pi r_e^2 / P - 1 (-): how far the closed form misses Eq 25 at the head."""
    if unit.pile_top_force == 0:
        return 0.0
    s, _ = _zone(unit, 0.0, unit.l0, unit.equivalent_radius, unit.pile_top_force, np.array([0.0]), reading)
    return float(s[0]) * math.pi * unit.equivalent_radius ** 2 / unit.pile_top_force - 1.0

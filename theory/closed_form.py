"""The paper's closed-form stresses (Eqs 28-48), in the reading documented in theory/README.md.

Structure found by differentiating the printed forms (it fixes the readings):
- rho(y) = ((A y + B)/B)^(B/A^2) exp(-y/A) (Eq 29) solves (A y + B) rho' = -y rho, so that
  tau = -(r/2) d(sigma)/dy (Eq 24) gives the rho*v term of Eq 33 exactly (v = y/(Ay+B), Eq 34).
- kappa_1 (Eq 30) is rho evaluated from the zone's bottom: kappa_1(y) = rho(l0 - y + r_e). The
  printed exponent '- D' with D = (l0 - y - r_e)/A (Eq 31) is read as -(l0 - y + r_e)/A: only
  then is kappa_1(l0) = theta_1 (Eq 39) and d(kappa_1)/dy = kappa_1 psi_1 (Eq 35); the printed
  sign makes kappa_1 ~ e^(2 r_e/A) ~ 100x larger and contradicts both. Same for kappa_2 (Eq 43).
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
"""
import math

import numpy as np

from .kernels import boussinesq_bracket
from .pile import head_stress
from .profile import StressProfile, gauss_nodes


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


def soil_compression_gradient_zeta(y, plate_half_width, soil_poisson):
    """zeta of Eq 36 (-): (1 - 2 mu)(y/q - 1) - y a^2 / q^3, q = sqrt(y^2 + a^2); equals -dn_1/dy."""
    y = np.asarray(y, float)
    a = plate_half_width
    q = np.sqrt(y ** 2 + a ** 2)
    return (1.0 - 2.0 * soil_poisson) * (y / q - 1.0) - y * a ** 2 / q ** 3


def _zone(unit, top, bottom, radius, head_force, y):
    """sigma and tau (Pa) in one zone [top, bottom] of radius ``radius`` with head force N (N)."""
    A = coefficient_A(radius, unit.column_poisson, unit.column_friction_angle)
    B = coefficient_B(radius, unit.column_modulus, unit.soil_modulus, unit.soil_poisson)
    ratio = unit.beta_R / unit.xi_R
    mu = unit.soil_poisson
    t = y - top                                   # depth within the zone
    u = bottom - y + radius                       # reflected coordinate of kappa
    rho, kappa = decay_rho(t, A, B), decay_rho(u, A, B)
    c_load = 4.0 * unit.beta_R * unit.soil_pressure * (1.0 + mu) / (math.pi * radius * (1.0 - mu ** 2))
    n1 = soil_compression_n1(y, unit.plate_half_width, mu) - soil_compression_n1(top, unit.plate_half_width, mu)
    zeta = soil_compression_gradient_zeta(y, unit.plate_half_width, mu)
    head = head_stress(head_force, radius)                                   # Eq 25
    sigma = head * (rho + ratio * kappa) + c_load * n1                       # Eqs 28 / 42
    tau = head_force / (2.0 * math.pi * radius) * (rho * decay_rate_v(t, A, B)
                                                   - ratio * kappa * decay_rate_v(u, A, B)) \
        + 0.5 * radius * c_load * zeta                                       # Eqs 33 / 44
    return sigma, tau


def zone_base_force(unit, top, bottom, radius, head_force):
    """P_R of a zone (N): pi r^2 sigma(bottom), Eqs 38 / 46 in the reading above."""
    sigma, _ = _zone(unit, top, bottom, radius, head_force, np.array([bottom]))
    return math.pi * radius ** 2 * float(sigma[0])


def closed_form_profile(unit, nodes_per_zone=200):
    """Stress profile of the closed form over the whole column (bulging zone, then the rest)."""
    l0, l = unit.l0, unit.length
    parts = []
    y, w = gauss_nodes(0.0, l0, nodes_per_zone)
    s, t = _zone(unit, 0.0, l0, unit.equivalent_radius, unit.pile_top_force, y)
    parts.append((y, w, np.full_like(y, unit.equivalent_radius), s, t))
    p1 = zone_base_force(unit, 0.0, l0, unit.equivalent_radius, unit.pile_top_force)   # Eqs 38, 41
    base = p1
    if l > l0 * (1 + 1e-12):
        y, w = gauss_nodes(l0, l, nodes_per_zone)
        s, t = _zone(unit, l0, l, unit.radius, p1, y)
        parts.append((y, w, np.full_like(y, unit.radius), s, t))
        base = zone_base_force(unit, l0, l, unit.radius, p1)                            # Eq 46
    cat = [np.concatenate([p[k] for p in parts]) for k in range(5)]
    return StressProfile(depth=cat[0], weight=cat[1], radius=cat[2], axial_stress=cat[3],
                         skin_friction=cat[4], base_force=base), p1


def head_stress_mismatch(unit):
    """sigma(0) pi r_e^2 / P - 1 (-): how far the closed form misses Eq 25 at the head."""
    if unit.pile_top_force == 0:
        return 0.0
    s, _ = _zone(unit, 0.0, unit.l0, unit.equivalent_radius, unit.pile_top_force, np.array([0.0]))
    return float(s[0]) * math.pi * unit.equivalent_radius ** 2 / unit.pile_top_force - 1.0

"""The ground's own stresses and strength: the geostatic state and Mohr-Coulomb without cohesion (SI: Pa, m).

The laws :mod:`continuum.yield_zone` applies to the elastic twin's stresses: the unit weight of a disc
ground, Jaky's K0, the geostatic stresses, the total in-plane stress, its principal stresses, the
mobilised friction angle and the excess over a Mohr-Coulomb strength (compression positive).
"""
import math

import numpy as np

def unit_weight(area_fraction, grain_density, gravity):
    """Unit weight gamma (N/m^3) of a granular ground: gamma = phi_A rho_g g.

    phi_A: the solid (area) fraction of the plane packing (-, in (0, 1]); rho_g: the grain
    density (kg/m^3); g: gravity (m/s^2). Dry ground, no pore fluid.
    """
    if not 0.0 < area_fraction <= 1.0:
        raise ValueError("area fraction = %r: must lie in (0, 1]" % area_fraction)
    if not grain_density > 0 or not gravity > 0:
        raise ValueError("grain density %r kg/m^3 and gravity %r m/s^2: both must be positive"
                         % (grain_density, gravity))
    return area_fraction * grain_density * gravity


def jaky_k0(friction_angle_deg):
    """Earth pressure coefficient at rest K0 = 1 - sin(phi) (-), Jaky's, of a normally consolidated ground.

    phi in degrees, in (0, 90).
    """
    if not 0.0 < friction_angle_deg < 90.0:
        raise ValueError("friction angle phi = %r deg: must lie in (0, 90)" % friction_angle_deg)
    return 1.0 - math.sin(math.radians(friction_angle_deg))


def geostatic_stress(depth, gamma, k0):
    """(sigma_h0, sigma_v0) in Pa, compression positive: the at-rest state at depth z (m) below a free top.

    .. math:: \\sigma_{v0} = \\gamma z, \\qquad \\sigma_{h0} = K_0 \\sigma_{v0}

    gamma: unit weight (N/m^3); K0 (-, >= 0; a scalar or one per point). No shear on horizontal
    and vertical planes (a level ground, smooth walls).
    """
    depth = np.asarray(depth, dtype=float)
    if np.any(depth < 0):
        raise ValueError("depth below the top must be >= 0")
    if np.any(np.asarray(k0) < 0):
        raise ValueError("K0 = %r: must be >= 0" % (k0,))
    sigma_v = gamma * depth
    return k0 * sigma_v, sigma_v


def total_stress(sigma_h0, sigma_v0, elastic_xx, elastic_yy, elastic_xy):
    """(sigma_xx, sigma_yy, sigma_xy) in Pa, compression positive: the geostatic state plus the elastic increment.

    sigma_h0, sigma_v0: the geostatic stresses (Pa, compression positive, x horizontal, y up);
    elastic_*: the increment from the plate load (Pa, tension positive, as the FE solution gives
    it), hence subtracted. Superposition: both are states of the same linear-elastic body.
    """
    return sigma_h0 - elastic_xx, sigma_v0 - elastic_yy, -np.asarray(elastic_xy)


def in_plane_principal_stresses(sigma_xx, sigma_yy, sigma_xy):
    """(sigma_1, sigma_3) in Pa: the major and minor principal stresses of a stress state in the x-y plane.

    .. math:: \\sigma_{1,3} = \\frac{\\sigma_{xx}+\\sigma_{yy}}{2}
              \\pm \\sqrt{\\left(\\frac{\\sigma_{xx}-\\sigma_{yy}}{2}\\right)^2 + \\sigma_{xy}^2}

    Any sign convention (compression positive here); sigma_zz of plane strain left out.
    """
    centre = 0.5 * (np.asarray(sigma_xx) + np.asarray(sigma_yy))
    radius = np.hypot(0.5 * (np.asarray(sigma_xx) - np.asarray(sigma_yy)), sigma_xy)
    return centre + radius, centre - radius


def mobilised_friction_angle(sigma_1, sigma_3):
    """phi_mob (deg): the friction angle a cohesionless ground mobilises under (sigma_1, sigma_3).

    .. math:: \\sin\\varphi_{mob} = \\frac{\\sigma_1 - \\sigma_3}{\\sigma_1 + \\sigma_3}

    Compression positive, sigma_1 >= sigma_3 (Pa). 90 deg where sigma_3 < 0 (tension: beyond any
    cohesionless strength) and where both vanish; 0 for an isotropic state.
    """
    s1, s3 = np.asarray(sigma_1, dtype=float), np.asarray(sigma_3, dtype=float)
    total = s1 + s3
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(total > 0, (s1 - s3) / np.where(total > 0, total, 1.0), 1.0)
    ratio = np.where(s3 < 0, 1.0, np.clip(ratio, 0.0, 1.0))
    return np.degrees(np.arcsin(ratio))


def mohr_coulomb_excess(sigma_1, sigma_3, friction_angle_deg):
    """f (Pa): the Mohr-Coulomb yield function without cohesion, > 0 beyond the strength.

    .. math:: f = (\\sigma_1 - \\sigma_3) - (\\sigma_1 + \\sigma_3) \\sin\\varphi

    Compression positive (Pa); phi in deg (a scalar or one per point). f > 0 exactly where
    phi_mob > phi, and wherever sigma_3 < 0.
    """
    return (sigma_1 - sigma_3) - (sigma_1 + sigma_3) * np.sin(np.radians(friction_angle_deg))

"""The continuum's material laws: plane-strain elasticity of the sand and the aggregate (SI: Pa, m).

The laws the elastic twin (:mod:`continuum.twin`) and the unit cell (validation/unit_cell.py) share:
the Lamé constants in plane strain, the oedometric (constrained) modulus and settlement, the plate's
settlement from the force per unit settlement, the stress concentration ratio n, and how the
config's biaxial E and nu become the plane-strain continuum's (:func:`continuum_moduli`).
"""
from gesc.biaxial import plane_strain_equivalent
from gesc.units import MPA

# ----------------------------------------------------------------------------- material laws
def lame_parameters_plane_strain(youngs_modulus, poisson_ratio):
    """Lamé constants (lambda, mu) in Pa of an isotropic linear-elastic solid, used in plane strain.

    .. math:: \\lambda = \\frac{E \\nu}{(1+\\nu)(1-2\\nu)}, \\qquad \\mu = \\frac{E}{2(1+\\nu)}

    E: Young's modulus (Pa, > 0); nu: Poisson's ratio (-, in [0, 0.5)). In plane strain
    (eps_zz = 0) the 2D stiffness is sigma = lambda tr(eps) I + 2 mu eps with these 3D constants.
    """
    if not youngs_modulus > 0:
        raise ValueError("Young's modulus E = %r Pa: must be positive" % youngs_modulus)
    if not 0.0 <= poisson_ratio < 0.5:
        raise ValueError("Poisson's ratio nu = %r: must lie in [0, 0.5)" % poisson_ratio)
    lam = youngs_modulus * poisson_ratio / ((1.0 + poisson_ratio) * (1.0 - 2.0 * poisson_ratio))
    mu = youngs_modulus / (2.0 * (1.0 + poisson_ratio))
    return lam, mu


def oedometric_modulus(youngs_modulus, poisson_ratio):
    """Constrained (oedometric) modulus M = lambda + 2 mu (Pa): sigma_yy / eps_yy with no lateral strain.

    .. math:: M = \\frac{E (1-\\nu)}{(1+\\nu)(1-2\\nu)}

    E in Pa, nu in [0, 0.5).
    """
    lam, mu = lame_parameters_plane_strain(youngs_modulus, poisson_ratio)
    return lam + 2.0 * mu


def oedometric_settlement(pressure, height, youngs_modulus, poisson_ratio):
    """Settlement w (m) of a layer of height H (m) under a uniform pressure q (Pa), no lateral strain.

    .. math:: w = \\frac{q H (1+\\nu)(1-2\\nu)}{E (1-\\nu)}

    The closed form of a box with smooth side walls and a fixed base loaded over its whole top
    (1D compression; plane strain or 3D alike), without self-weight.
    """
    if not height > 0:
        raise ValueError("layer height H = %r m: must be positive" % height)
    return pressure * height / oedometric_modulus(youngs_modulus, poisson_ratio)


def plate_settlement(plate_force, thickness, force_per_unit_settlement):
    """Settlement w (m) of the plate under the force P (N) on the out-of-plane thickness t (m).

    .. math:: w = \\frac{P / t}{k}

    k: the plate force per unit thickness and unit settlement of the plane model (N/m per m, Pa),
    the reaction of a solve at unit w (linear elasticity: w scales with the force).
    """
    if not thickness > 0 or not force_per_unit_settlement > 0:
        raise ValueError("thickness t = %r m and plate stiffness k = %r Pa: both must be positive"
                         % (thickness, force_per_unit_settlement))
    return plate_force / thickness / force_per_unit_settlement


def stress_concentration_ratio(sigma_column, sigma_soil):
    """n = sigma_c / sigma_s (-): mean vertical stress on the column footprints over that on the soil.

    Both stresses in Pa with the same sign convention (compression here is negative, as in the
    FE solution; the ratio does not depend on it).
    """
    if sigma_soil == 0:
        raise ValueError("the soil stress is zero: no stress concentration ratio")
    return sigma_column / sigma_soil


MODULI = ("biaxial", "plane_strain")


def continuum_moduli(material, moduli="biaxial"):
    """(E in Pa, nu) of a material (a ``materials.<name>`` dict) for the plane-strain continuum.

    ``biaxial`` (the default): the config's E and nu are what a biaxial test of the disc assembly
    measures (its in-plane E', nu', as PFC2D calibrations report them, and the targets of the
    material calibration); a plane-strain continuum has the same in-plane response with
    nu = nu'/(1 + nu'), E = E'(1 - nu^2) (gesc.biaxial.plane_strain_equivalent).
    ``plane_strain``: the config's values taken as the continuum's own.
    """
    E, nu = material["youngs_modulus_MPa"], material["poisson_ratio"]
    if moduli == "biaxial":
        E, nu = plane_strain_equivalent(E, nu)
    elif moduli != "plane_strain":
        raise ValueError("moduli %r: must be one of %s" % (moduli, MODULI))
    return E * MPA, nu

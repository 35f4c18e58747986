"""The single pile-soil unit of the paper's settlement model (assumptions 1-4 of §3.1)."""
import math
from dataclasses import dataclass, replace

from .bulging import bulging_length


@dataclass(frozen=True)
class PileSoilUnit:
    """Inputs of the settlement model, SI units.

    radius : r, initial column radius (m)
    equivalent_radius : r_e, radius of the bulging zone (m), Eqs 3-4
    length : l, column length (m)
    pile_top_force : P, load on the column head (N)
    soil_pressure : P_s read as a pressure q_s on the soil around the column (Pa), Eq 14
    plate_half_width : a = D/2, radius of the loaded disc of Eq 14 (m)
    soil_modulus, soil_poisson : E_s (Pa), mu_s (-)
    column_modulus, column_poisson, column_friction_angle : E_a (Pa), mu_a (-), phi_a (rad)
    beta_R, xi_R : correction factors of soil and pile settlement (-), paper: 0.65
    bulging_length : l_0 (m); None takes Brauns' value (Eq 2), capped at the column length
    """
    radius: float
    equivalent_radius: float
    length: float
    pile_top_force: float
    soil_pressure: float
    plate_half_width: float
    soil_modulus: float
    soil_poisson: float
    column_modulus: float
    column_poisson: float
    column_friction_angle: float
    beta_R: float = 0.65
    xi_R: float = 0.65
    bulging_length: float = None

    def __post_init__(self):
        checks = [
            ("radius", self.radius > 0, "> 0 m"),
            ("equivalent_radius", self.equivalent_radius > 0, "> 0 m"),
            ("length", self.length > 0, "> 0 m"),
            ("pile_top_force", self.pile_top_force >= 0, ">= 0 N"),
            ("soil_pressure", self.soil_pressure >= 0, ">= 0 Pa"),
            ("plate_half_width", self.plate_half_width > 0, "> 0 m"),
            ("soil_modulus", self.soil_modulus > 0, "> 0 Pa"),
            ("soil_poisson", 0 <= self.soil_poisson < 0.5, "in [0, 0.5)"),
            ("column_modulus", self.column_modulus > 0, "> 0 Pa"),
            ("column_poisson", 0 <= self.column_poisson < 0.5, "in [0, 0.5)"),
            ("column_friction_angle", 0 < self.column_friction_angle < math.pi / 2, "in (0, pi/2) rad"),
            ("beta_R", self.beta_R > 0, "> 0"),
            ("xi_R", self.xi_R > 0, "> 0"),
        ]
        bad = ["%s = %r: must be %s" % (n, getattr(self, n), allowed) for n, ok, allowed in checks if not ok]
        if bad:
            raise ValueError("PileSoilUnit: " + "; ".join(bad))
        if self.bulging_length is None:
            l0 = bulging_length(self.radius, self.column_friction_angle)
            object.__setattr__(self, "bulging_length", min(l0, self.length))
        elif not 0 < self.bulging_length <= self.length:
            raise ValueError("PileSoilUnit: bulging_length = %r: must be in (0, length = %r] m"
                             % (self.bulging_length, self.length))

    @property
    def l0(self):
        return self.bulging_length

    def radius_at(self, depth):
        """Column radius at a depth below its head: r_e in the bulging zone, r below (m)."""
        return self.equivalent_radius if depth < self.l0 else self.radius

    def scaled(self, **changes):
        return replace(self, **changes)

"""The two readings of the printed equations: ``consistent`` and ``as_printed``.

A reading is one value per switch; each switch is one place where the print is ambiguous,
self-contradictory, or silent. theory/README.md lists every switch with the printed form, both
readings' values and the derivation that decides between them.

- ``consistent``: equilibrium and one kernel (the readings this package always used).
- ``as_printed``: the reading closest to the printed equations that is dimensionally
  consistent. It departs from the print only where the print has no dimensionally consistent
  form (those readings are shared with ``consistent``, they are not switches, see the README)
  and at one switch, ``kappa_exponent``, where the printed exponent contradicts Eq 39 and makes
  the base stress about 270 times the head stress.

Switch values named ``printed`` are the print itself. Every switch value of ``consistent``
reproduces the closed form of before the switches existed (tests/test_theory.py checks it).
"""
from dataclasses import dataclass, fields, replace

SWITCHES = {
    # name: (allowed values, the first being the print or the print's nearest reading)
    "plate_shape": ("disc", "strip"),
    "coefficient_radius": ("equivalent", "zone"),
    "kappa_exponent": ("printed", "reflected"),
    "zeta": ("printed", "derivative"),
    "kappa_friction_sign": ("printed", "equilibrium"),
    "zone_forces": ("printed", "equilibrium"),
    "lower_zone_depth": ("printed", "zone"),
    "lower_zone_n1": ("absolute", "relative"),
    "head_settlement": ("soil", "pile"),
    "base_kernel": ("printed", "disc"),
    "friction_kernel": ("printed", "disc"),
    "friction_distance": ("printed", "point"),
    "soil_load_kernel": ("printed", "boussinesq"),
}


@dataclass(frozen=True)
class Reading:
    """One value per switch (see SWITCHES and theory/README.md, table of switches).

    plate_shape : how the plate force becomes q and the replacement ratio a (load_model.py)
    coefficient_radius : radius in A, B of Eq 48 below l0 (r_e as printed, or the zone's r)
    kappa_exponent : exponent of kappa_1, kappa_2 (Eqs 30-31, 43)
    zeta : zeta of Eq 36, (1 - 2 mu) on both terms as printed or on the first (= -dn1/dy)
    kappa_friction_sign : sign of the kappa term of tau (Eqs 33, 44)
    zone_forces : P_1 and P_R (Eqs 38, 41, 46 as printed, or pi r^2 sigma at the zone's bottom)
    lower_zone_depth : depth in rho and v below l0 (Eqs 42, 44: y as printed, or y - l0)
    lower_zone_n1 : n_1 below l0 and n_3 (Eqs 42, 46: n_1(y) and n_1(l), or relative to l0)
    head_settlement : w1 from the soil (w11, Eq 17) or the column (w12, Eq 22), Eq 49
    base_kernel : w_PR at the head (Eq 9 as printed, or the disc kernel at distance l)
    friction_kernel : prefactor of Eqs 12 (1/(2E) as printed, or 1/E: the ring's disc force)
    friction_distance : distance in alpha_3 (Eq 13b: y - l0 as printed, or from the point)
    soil_load_kernel : prefactor of Eq 14 (4/pi as printed, or 1: the Boussinesq disc)
    """
    name: str
    plate_shape: str
    coefficient_radius: str
    kappa_exponent: str
    zeta: str
    kappa_friction_sign: str
    zone_forces: str
    lower_zone_depth: str
    lower_zone_n1: str
    head_settlement: str
    base_kernel: str
    friction_kernel: str
    friction_distance: str
    soil_load_kernel: str

    def __post_init__(self):
        bad = ["%s = %r: must be one of %s" % (f.name, getattr(self, f.name), SWITCHES[f.name])
               for f in fields(self) if f.name != "name" and getattr(self, f.name) not in SWITCHES[f.name]]
        if bad:
            raise ValueError("Reading %r: %s" % (self.name, "; ".join(bad)))

    def flipped(self, switch):
        """The same reading with ``switch`` set to its other value (named '<name>~<switch>')."""
        other = [v for v in SWITCHES[switch] if v != getattr(self, switch)][0]
        return replace(self, name="%s~%s" % (self.name, switch), **{switch: other})

    def switches(self):
        return {name: getattr(self, name) for name in SWITCHES}


CONSISTENT = Reading(
    name="consistent", plate_shape="strip", coefficient_radius="zone", kappa_exponent="reflected",
    zeta="derivative", kappa_friction_sign="equilibrium", zone_forces="equilibrium", lower_zone_depth="zone",
    lower_zone_n1="relative", head_settlement="pile", base_kernel="disc", friction_kernel="disc",
    friction_distance="point", soil_load_kernel="boussinesq")

AS_PRINTED = Reading(
    name="as_printed", plate_shape="disc", coefficient_radius="equivalent", kappa_exponent="reflected",
    zeta="printed", kappa_friction_sign="printed", zone_forces="printed", lower_zone_depth="printed",
    lower_zone_n1="absolute", head_settlement="soil", base_kernel="printed", friction_kernel="printed",
    friction_distance="printed", soil_load_kernel="printed")

READINGS = {r.name: r for r in (CONSISTENT, AS_PRINTED)}


def get_reading(reading):
    """A :class:`Reading` from itself or its name ('consistent', 'as_printed')."""
    if isinstance(reading, Reading):
        return reading
    try:
        return READINGS[reading]
    except KeyError:
        raise ValueError("reading must be one of %s, got %r" % (sorted(READINGS), reading)) from None

"""Macro properties from 2D biaxial test records: E, nu, phi, c, psi (paper §2.2).

Pure functions on numpy arrays; they run under the venv's numpy 2 and under the numpy 1.24 of
Debian's Python that YADE uses (yade_scripts/biaxial.py calls them during the calibration).

Conventions: compression and contraction positive; eps_1 axial, eps_3 lateral, eps_v = the
relative area decrease (2D); plane stresses (force per platen length and per out-of-plane
thickness t). The definitions, with their reasons, are in :data:`METHOD`.
"""
import math

import numpy as np

METHOD = {
    "youngs_modulus": "secant modulus E50 = (q(eps50) - q0) / eps50 at half the peak deviator q = sigma1 - sigma3, "
                      "read at the reference confining stress. Secant rather than initial tangent: the plate loads "
                      "the ground to a fraction of its strength, and the first records of a DEM test are dominated "
                      "by contact seating noise.",
    "poisson_ratio": "nu = -eps3(eps50) / eps50, the lateral-to-axial strain ratio over the same range (secant). "
                     "This is the plane (2D) Poisson ratio of the disc assembly, the value PFC2D biaxial "
                     "calibrations report. Read as a plane-strain continuum it corresponds to nu = nu_2D / "
                     "(1 + nu_2D) and E = E_2D (1 - nu^2), reported as 'plane_strain_equivalent'.",
    "friction_angle": "peak friction angle of the Mohr-Coulomb envelope t = c cos(phi) + s sin(phi), with "
                      "s = (sigma1 + sigma3)/2 and t = (sigma1 - sigma3)/2 at the peak deviator of each test, "
                      "least squares over the confining stresses (c free, reported)",
    "dilatancy_angle": "sin(psi) = -(d eps_v / d eps_1) / (2 - d eps_v / d eps_1) (plane strain), the slope "
                       "fitted by least squares over eps_1 in [0.75, 1.25] x eps_peak at the reference confinement",
    "reference_confinement": "E, nu and psi are read at calibration.reference_confining_kPa; every test's values "
                             "are listed under per_test",
}

COLUMNS = ("axial_strain", "lateral_strain", "volumetric_strain", "axial_stress_kPa", "lateral_stress_kPa",
           "deviator_kPa", "platen_imbalance", "inertial_number")


def inertial_number(strain_rate, grain_diameter, grain_density, pressure):
    """I = eps_dot d sqrt(rho_p / p) (-), the quasi-static criterion of granular flow (GDR MiDi 2004).

    Not an equation of the paper. SI units: strain rate 1/s, d m, rho_p kg/m3, p Pa. Below about
    1e-4 the calibrated materials here are rate-independent (README, biaxial rate study).
    """
    return strain_rate * grain_diameter * math.sqrt(grain_density / pressure)


def strain_rate_at_inertial_number(inertial, grain_diameter, grain_density, pressure):
    """The strain rate (1/s) at which :func:`inertial_number` equals ``inertial``."""
    return inertial / (grain_diameter * math.sqrt(grain_density / pressure))


def as_arrays(rows):
    """A list of record dicts -> dict of float arrays (one per column)."""
    return {k: np.array([float(r[k]) for r in rows]) for k in COLUMNS if k in rows[0]}


def peak_deviator(eps1, q):
    """(q_peak, eps1 at the peak, index) of a deviator record (any stress unit)."""
    k = int(np.argmax(q))
    return float(q[k]), float(eps1[k]), k


def _crossing(x, y, level, upto):
    """The first x at which y reaches ``level`` (linear interpolation), searching indices <= upto."""
    for k in range(1, upto + 1):
        if y[k] >= level:
            y0, y1 = y[k - 1], y[k]
            f = 0.0 if y1 == y0 else (level - y0) / (y1 - y0)
            return x[k - 1] + f * (x[k] - x[k - 1]), k
    return float(x[upto]), upto


def secant_modulus_50(eps1, q):
    """E50 (units of q): the secant modulus at half the peak deviator, from the start of shearing.

    For a linear record q = q0 + E eps the crossing is found exactly, so E is recovered exactly.
    """
    eps1 = np.asarray(eps1, dtype=float)
    q = np.asarray(q, dtype=float)
    q_peak, _, k_peak = peak_deviator(eps1, q)
    if k_peak == 0:
        raise ValueError("the deviator never rises above its start: no modulus can be read")
    level = q[0] + 0.5 * (q_peak - q[0])
    e50, _ = _crossing(eps1, q, level, k_peak)
    return (level - q[0]) / (e50 - eps1[0]), e50


def poisson_ratio_secant(eps1, eps3, e50):
    """nu = -(eps3(e50) - eps3_0) / (e50 - eps1_0): the plane (2D) lateral/axial strain ratio."""
    eps1 = np.asarray(eps1, dtype=float)
    eps3 = np.asarray(eps3, dtype=float)
    e3 = float(np.interp(e50, eps1, eps3))
    return -(e3 - eps3[0]) / (e50 - eps1[0])


def plane_strain_equivalent(E_2d, nu_2d):
    """(E, nu) of a plane-strain continuum whose in-plane response is (E_2d, nu_2d).

    In plane strain the in-plane stiffness is E' = E / (1 - nu^2) and nu' = nu / (1 - nu), so
    nu = nu' / (1 + nu') and E = E' (1 - nu^2).
    """
    nu = nu_2d / (1.0 + nu_2d)
    return E_2d * (1.0 - nu * nu), nu


def dilatancy_angle(eps1, eps_v, eps_peak, window=0.25):
    """psi (deg) from the slope of eps_v against eps_1 around the peak (plane strain relation)."""
    eps1 = np.asarray(eps1, dtype=float)
    eps_v = np.asarray(eps_v, dtype=float)
    sel = (eps1 >= (1 - window) * eps_peak) & (eps1 <= (1 + window) * eps_peak)
    if sel.sum() < 3:
        k = int(np.argmin(abs(eps1 - eps_peak)))
        sel = np.zeros_like(eps1, dtype=bool)
        sel[max(0, k - 2):k + 3] = True
    slope = float(np.polyfit(eps1[sel], eps_v[sel], 1)[0])
    return math.degrees(math.asin(max(-1.0, min(1.0, -slope / (2.0 - slope)))))


def mohr_coulomb_envelope(sigma1, sigma3):
    """(phi_deg, c) of the least-squares line t = c cos(phi) + s sin(phi) through the peak states.

    sigma1 and sigma3 are the peak axial and the lateral stresses of each test (same unit; c in it).
    With one test the envelope goes through the origin (c = 0).
    """
    s1 = np.asarray(sigma1, dtype=float)
    s3 = np.asarray(sigma3, dtype=float)
    s, t = 0.5 * (s1 + s3), 0.5 * (s1 - s3)
    if len(s) == 1:
        return math.degrees(math.asin(t[0] / s[0])), 0.0
    slope, intercept = np.polyfit(s, t, 1)
    slope = max(-1.0, min(1.0, float(slope)))
    phi = math.asin(slope)
    return math.degrees(phi), float(intercept) / math.cos(phi)


def test_properties(rec):
    """Every macro value of one test record (stresses in kPa -> MPa where named so)."""
    eps1, q = rec["axial_strain"], rec["deviator_kPa"]
    q_peak, e_peak, k_peak = peak_deviator(eps1, q)
    E50, e50 = secant_modulus_50(eps1, q)
    nu = poisson_ratio_secant(eps1, rec["lateral_strain"], e50)
    s1p, s3p = float(rec["axial_stress_kPa"][k_peak]), float(rec["lateral_stress_kPa"][k_peak])
    hard = slice(1, k_peak + 1)
    E_ps, nu_ps = plane_strain_equivalent(E50 / 1000.0, nu)
    return {
        "confining_kPa": float(np.median(rec["lateral_stress_kPa"])),
        "youngs_modulus_MPa": E50 / 1000.0, "poisson_ratio": nu, "strain_at_half_peak": e50,
        "peak_deviator_kPa": q_peak, "strain_at_peak": e_peak,
        "peak_axial_stress_kPa": s1p, "peak_lateral_stress_kPa": s3p,
        "peak_friction_angle_deg": math.degrees(math.asin((s1p - s3p) / (s1p + s3p))),
        "dilatancy_angle_deg": dilatancy_angle(eps1, rec["volumetric_strain"], e_peak),
        "platen_imbalance_median": float(np.median(rec["platen_imbalance"][hard])) if k_peak > 0 else float("nan"),
        "inertial_number_max": float(np.max(rec["inertial_number"])) if "inertial_number" in rec else float("nan"),
        "plane_strain_equivalent": {"youngs_modulus_MPa": E_ps, "poisson_ratio": nu_ps},
    }


def macro_properties(records, reference_kpa):
    """Macro values of a calibration iteration: {confining kPa: record arrays} -> dict.

    E, nu, psi come from the test at the reference confining stress (the nearest one), phi and
    c from the envelope over all tests.
    """
    per = {float(k): test_properties(v) for k, v in records.items()}
    keys = sorted(per)
    ref = min(keys, key=lambda k: abs(k - reference_kpa))
    phi, c = mohr_coulomb_envelope([per[k]["peak_axial_stress_kPa"] for k in keys],
                                   [per[k]["peak_lateral_stress_kPa"] for k in keys])
    r = per[ref]
    return {
        "youngs_modulus_MPa": r["youngs_modulus_MPa"], "poisson_ratio": r["poisson_ratio"],
        "friction_angle_deg": phi, "cohesion_kPa": c, "dilatancy_angle_deg": r["dilatancy_angle_deg"],
        "reference_confining_kPa": ref, "plane_strain_equivalent": r["plane_strain_equivalent"],
        "platen_imbalance_median": max(per[k]["platen_imbalance_median"] for k in keys),
        "per_test": [dict(per[k], confining_set_kPa=k) for k in keys],
    }


def relative_errors(macro, goal):
    """(measured - target) / target for every targeted macro value."""
    return {k: (macro[k] - v) / v for k, v in goal.items()}


# ----------------------------------------------------------------------------- search
# How each targeted macro value is steered, and the first-guess sensitivity used until two
# iterations give a secant: E is proportional to kn (linear contacts, fixed ratio and friction);
# nu falls with ks/kn (about -0.13 per e-fold: Voigt estimate nu = (1 - r)/(3 + r) near r = 0.3);
# phi rises with the contact friction (about 0.5 deg per deg).
STEERING = {
    "youngs_modulus_MPa": ("kn_N_per_m", "log-log", 1.0),
    "poisson_ratio": ("ks_ratio", "lin-log", -0.13),
    "friction_angle_deg": ("friction_deg", "lin-lin", 0.5),
}


def _secant(x0, y0, x1, y1, default, sign):
    """A secant slope dy/dx, kept to the expected sign and to a factor 4 of the first guess."""
    if x1 == x0:
        return default
    slope = (y1 - y0) / (x1 - x0)
    if slope * sign <= 0:
        return default
    return math.copysign(min(max(abs(slope), abs(default) / 4.0), 4.0 * abs(default)), sign)


def next_micro(history, goal, bounds):
    """The next micro-parameters from the iterations so far: [(micro dict, macro dict), ...].

    Each targeted macro value moves its own micro-parameter (:data:`STEERING`): a Newton step on
    the last two iterations' secant (first guess before that), in log space where the relation
    is multiplicative, clipped to ``bounds`` ({name: [lo, hi]}).
    """
    micro, macro = history[-1]
    new = dict(micro)
    for key, target in goal.items():
        name, space, default = STEERING[key]
        fx = (lambda v: math.log(v)) if space in ("log-log", "lin-log") else (lambda v: v)
        fy = (lambda v: math.log(v)) if space == "log-log" else (lambda v: v)
        x1, y1 = fx(micro[name]), fy(macro[key])
        slope = default
        if len(history) >= 2:
            m0, M0 = history[-2]
            slope = _secant(fx(m0[name]), fy(M0[key]), x1, y1, default, math.copysign(1.0, default))
        x_new = x1 + (fy(target) - y1) / slope
        value = math.exp(x_new) if space in ("log-log", "lin-log") else x_new
        lo, hi = bounds[name]
        new[name] = min(max(value, lo), hi)
    return new

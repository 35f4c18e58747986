"""The biaxial calibration's results as the rest of the study uses them.

``results/<scale>/materials/<material>.json`` (written by yade_scripts/biaxial.py) holds the
micro-parameters found and the macro values measured. The foundation runs take the micro
values (:func:`with_micro_parameters`); the theory may take the measured macro values instead
of the nominal ones (:func:`with_measured_macro`, ``theory.material_properties: calibrated``).
Standard library only: used under Debian's Python (YADE) and in the venv.
"""
import copy
import json
import os

from gesc.config import ConfigError

GRANULAR = ("sand", "aggregate")

# calibration JSON key -> config key of materials.<name>
MICRO_KEYS = {"kn_N_per_m": "contact_normal_stiffness_N_per_m", "ks_ratio": "contact_stiffness_ratio",
              "friction_deg": "contact_friction_deg"}
MACRO_KEYS = {"youngs_modulus_MPa": "youngs_modulus_MPa", "poisson_ratio": "poisson_ratio",
              "friction_angle_deg": "friction_angle_deg"}


def calibration_start(cfg, material):
    """Start of the calibration search for one material: {kn_N_per_m, ks_ratio, friction_deg}.

    ``materials.<name>.calibration_start`` where given (a warm start, e.g. the result of an
    earlier calibration), else the material's own contact values.
    """
    m = cfg["materials"][material]
    given = m.get("calibration_start") or {}
    return {k: float(given.get(k, m[key])) for k, key in MICRO_KEYS.items()}


def calibration_path(directory, material):
    return os.path.join(directory, "%s.json" % material)


def read_calibration(directory, material):
    path = calibration_path(directory, material)
    if not os.path.exists(path):
        raise ConfigError(["calibration file %s is missing: run the biaxial calibration first (yade_scripts/"
                           "biaxial.py --material %s), or set `calibration.micro_parameters: config`"
                           % (path, material)])
    with open(path) as fh:
        data = json.load(fh)
    if data.get("material") != material or "micro" not in data or "macro" not in data:
        raise ConfigError(["calibration file %s: not a calibration of %s (keys material, micro, macro)"
                           % (path, material)])
    return data


def with_micro_parameters(cfg, directory, materials=GRANULAR):
    """(cfg with the calibrated contact parameters, {material: source}) for ``calibration.micro_parameters``.

    With ``config`` the config's own contact values are kept and reported as such.
    """
    out = copy.deepcopy(cfg)
    source = {}
    if cfg["calibration"]["micro_parameters"] != "calibrated":
        return out, {m: "config" for m in materials}
    for m in materials:
        data = read_calibration(directory, m)
        for k, key in MICRO_KEYS.items():
            out["materials"][m][key] = float(data["micro"][k])
        source[m] = {"file": calibration_path(directory, m), "converged": bool(data.get("converged")),
                     "micro": data["micro"]}
    return out, source


def with_measured_macro(cfg, directory, materials=GRANULAR):
    """cfg with E, nu (and phi_a) of the materials replaced by the values the biaxial tests measured."""
    out = copy.deepcopy(cfg)
    for m in materials:
        data = read_calibration(directory, m)
        for k, key in MACRO_KEYS.items():
            if key in out["materials"][m]:
                out["materials"][m][key] = float(data["macro"][k])
    return out

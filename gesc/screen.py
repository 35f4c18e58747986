"""The screen of the paper's unstated choices (configs/regime_screen.yaml): its levels, checked.

A *level* is a *ground* (how the sand deposit is made: ``packing`` settings, and the sand's
contact law it is made and loaded with: ``materials``) plus the settings of the build and the
loading (``set``, as ``--set KEY=VALUE`` takes them). :func:`load_screen` reads the file and
refuses a bad one before any job starts, every problem named with what is allowed;
:func:`level_settings` gives the ``--set`` list of one level's jobs and :func:`fingerprint` the
identity of one run (what a committed record of it must match to stand for it).
"""
import hashlib
import json

import yaml

from gesc.config import ConfigError, load_config

LEVEL_KEYS = {"ground", "set", "cases", "control_from"}
GROUND_KEYS = {"packing", "materials"}
MATERIAL_KEYS = {"sand_contact_friction_deg", "settings", "search"}
TOP_KEYS = {"seeds", "cases", "single_loading_ramp_s", "rate_band_ramp_s", "cycles", "cycle_model_time_s",
            "cycles_when_control_over_twin", "materials", "grounds", "levels", "no_rolling_resistance"}
CALIBRATED = "calibrated"


def _positive(problems, where, value, integer=False):
    kind = int if integer else (int, float)
    if isinstance(value, bool) or not isinstance(value, kind) or value <= 0:
        problems.append("`%s` = %r: must be a positive %s" % (where, value, "integer" if integer else "number"))


def _settings(problems, where, values):
    if not isinstance(values, list) or not all(isinstance(v, str) and "=" in v for v in values):
        problems.append("`%s` = %r: must be a list of KEY=VALUE strings (config keys, as --set takes them)"
                        % (where, values))
        return []
    return values


def screen_errors(screen, study_cases):
    """Every problem of a screen spec (a list of strings; empty when it is sound). ``study_cases``:
    the study's ``cases`` (name -> case dict), of which the control is the one without a column."""
    problems = []
    if not isinstance(screen, dict):
        return ["the screen file must be a mapping of %s" % ", ".join(sorted(TOP_KEYS))]
    for key in sorted(set(screen) - TOP_KEYS):
        problems.append("`%s`: unknown key (allowed: %s)" % (key, ", ".join(sorted(TOP_KEYS))))
    for key in sorted(TOP_KEYS - {"no_rolling_resistance"} - set(screen)):
        problems.append("`%s`: missing" % key)
    if problems:
        return problems
    seeds = screen["seeds"]
    if not isinstance(seeds, list) or not seeds:
        problems.append("`seeds` = %r: must be a non-empty list of positive integers" % (seeds,))
    else:
        for s in seeds:
            _positive(problems, "seeds", s, integer=True)
    for key in ("single_loading_ramp_s", "rate_band_ramp_s", "cycle_model_time_s", "cycles_when_control_over_twin"):
        _positive(problems, key, screen[key])
    _positive(problems, "cycles", screen["cycles"], integer=True)
    controls = [n for n, c in study_cases.items() if c["column_radius_mm"] is None]
    for c in screen["cases"]:
        if c not in study_cases:
            problems.append("`cases`: %r is not a case of config.yaml (%s)" % (c, ", ".join(study_cases)))
    if not any(c in controls for c in screen["cases"]):
        problems.append("`cases` = %r: must hold the control case (%s)" % (screen["cases"], ", ".join(controls)))
    for name, m in (screen["materials"] or {}).items():
        m = m or {}
        for key in sorted(set(m) - MATERIAL_KEYS):
            problems.append("`materials.%s.%s`: unknown key (allowed: %s)" % (name, key, ", ".join(MATERIAL_KEYS)))
        if "settings" in m:
            _settings(problems, "materials.%s.settings" % name, m["settings"])
        if "search" in m and not isinstance(m["search"], bool):
            problems.append("`materials.%s.search` = %r: must be true or false" % (name, m["search"]))
        if m.get("search") and "sand_contact_friction_deg" in m:
            problems.append("`materials.%s`: give sand_contact_friction_deg (the calibration's kn kept) or"
                            " search: true (a new search), not both" % name)
        f = m.get("sand_contact_friction_deg")
        if f is not None and not (isinstance(f, (int, float)) and 0 < f < 90):
            problems.append("`materials.%s.sand_contact_friction_deg` = %r: must be in (0, 90) degrees" % (name, f))
    if CALIBRATED not in (screen["materials"] or {}):
        problems.append("`materials`: must hold `%s` (the default calibration)" % CALIBRATED)
    for name, g in screen["grounds"].items():
        for key in sorted(set(g) - GROUND_KEYS):
            problems.append("`grounds.%s.%s`: unknown key (allowed: %s)" % (name, key, ", ".join(sorted(GROUND_KEYS))))
        _settings(problems, "grounds.%s.packing" % name, g.get("packing", []))
        if g.get("materials", CALIBRATED) not in (screen["materials"] or {}):
            problems.append("`grounds.%s.materials` = %r: not one of `materials` (%s)"
                            % (name, g.get("materials"), ", ".join(screen["materials"] or {})))
    for name, lv in screen["levels"].items():
        lv = lv or {}
        for key in sorted(set(lv) - LEVEL_KEYS):
            problems.append("`levels.%s.%s`: unknown key (allowed: %s)" % (name, key, ", ".join(sorted(LEVEL_KEYS))))
        if lv.get("ground") not in screen["grounds"]:
            problems.append("`levels.%s.ground` = %r: not one of `grounds` (%s)"
                            % (name, lv.get("ground"), ", ".join(screen["grounds"])))
        _settings(problems, "levels.%s.set" % name, lv.get("set", []))
        for c in lv.get("cases", []):
            if c not in study_cases:
                problems.append("`levels.%s.cases`: %r is not a case of config.yaml" % (name, c))
        runs_control = any(c in controls for c in lv.get("cases", screen["cases"]))
        other = lv.get("control_from")
        if other is not None:
            if other not in screen["levels"] or other == name:
                problems.append("`levels.%s.control_from` = %r: must be another level" % (name, other))
            elif (screen["levels"][other] or {}).get("control_from") is not None:
                problems.append("`levels.%s.control_from` = %r: that level reads its control from another" % (name, other))
        elif not runs_control:
            problems.append("`levels.%s`: runs no control case and names no `control_from`" % name)
    return problems


def load_screen(path, study_cases):
    """The screen spec of ``path``, checked (:func:`screen_errors`); ConfigError lists every problem."""
    with open(path) as fh:
        screen = yaml.safe_load(fh)
    problems = screen_errors(screen, study_cases)
    if problems:
        raise ConfigError(["%s: %s" % (path, p) for p in problems])
    for lv in screen["levels"].values():
        lv.setdefault("set", [])
        lv.setdefault("cases", list(screen["cases"]))
    for g in screen["grounds"].values():
        g.setdefault("packing", [])
        g.setdefault("materials", CALIBRATED)
    screen["materials"] = {k: v or {} for k, v in screen["materials"].items()}
    return screen


def ground_of(screen, level):
    """The name of a level's ground."""
    return screen["levels"][level]["ground"]


def grounds_materials(screen):
    """The names of the materials the grounds are made with."""
    return sorted({g["materials"] for g in screen["grounds"].values()})


def materials_of(screen, level):
    """The name of the sand's contact law of a level's ground (a key of ``materials``)."""
    return screen["grounds"][ground_of(screen, level)]["materials"]


def level_settings(screen, level):
    """The ``--set`` strings of a level's build and loading: its ground's packing settings (the
    build reads the packing section too) and its own."""
    return list(screen["grounds"][ground_of(screen, level)]["packing"]) + list(screen["levels"][level]["set"])


def control_level(screen, level):
    """The level whose control run a level's column cases are compared with (itself, or ``control_from``)."""
    return screen["levels"][level].get("control_from") or level


def check_level_configs(screen, config_path, scale):
    """Load the effective config of every level and of every material searched afresh (the file, the
    scale, its settings), so that a bad setting is refused before any job; ConfigError names it."""
    problems = []
    for name in screen["levels"]:
        try:
            load_config(config_path, scale, settings=level_settings(screen, name))
        except ConfigError as err:
            problems += ["level %s: %s" % (name, p) for p in err.problems]
    for name, m in screen["materials"].items():
        try:
            load_config(config_path, scale, settings=m.get("settings", []))
        except ConfigError as err:
            problems += ["materials %s: %s" % (name, p) for p in err.problems]
    if problems:
        raise ConfigError(problems)


def fingerprint(*parts):
    """A short hash of JSON-serialisable parts: the identity of one run of the screen."""
    text = json.dumps(parts, sort_keys=True, default=str)
    return hashlib.sha1(text.encode()).hexdigest()[:16]

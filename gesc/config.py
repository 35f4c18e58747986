"""Loading and validating config.yaml: one loader for Snakemake, the analysis and YADE.

Runs under Debian's Python (YADE side: PyYAML 6.0, jsonschema 4.10, numpy 1.24) and in the
venv (numpy 2.x); it imports neither numpy nor anything else outside the standard library,
PyYAML and jsonschema.

The effective configuration of a run is the base config with the chosen scale's override
merged in (``scales.<name>`` sets only the keys it must). Checks run in two layers:

1. the JSON Schema ``schemas/config.schema.yaml`` (types and ranges), the same file that the
   Snakefile hands to ``snakemake.utils.validate``;
2. :func:`cross_field_errors`, which checks what a schema cannot express (a column must fit in
   the model, the scale must exist, the particle count must fit the box at the gradation).

Every error names the key, the value and what is allowed, and all errors are reported at once.
"""
import copy
import math
import os
import sys

import yaml

REPO_ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_CONFIG = os.path.join(REPO_ROOT, "config.yaml")
SCHEMA_PATH = os.path.join(REPO_ROOT, "schemas", "config.schema.yaml")

# The densest random packing of polydisperse discs: a gradation whose discs would cover more
# of the box than this cannot be placed without overlap.
MAX_DISC_AREA_FRACTION = 0.9069


class ConfigError(ValueError):
    """A configuration value is out of its allowed range; the message lists every problem."""

    def __init__(self, problems):
        self.problems = list(problems)
        lines = "\n".join("  - " + p for p in self.problems)
        super().__init__("invalid configuration (%d problem%s):\n%s" % (
            len(self.problems), "" if len(self.problems) == 1 else "s", lines))


def exit_on_config_error(main, *args):
    """Run an entry script's ``main(*args)``; a :class:`ConfigError` goes to stderr with exit status 2
    (before any job has started: bad input never leaves a half-written result)."""
    try:
        return main(*args)
    except ConfigError as err:
        sys.stderr.write(str(err) + "\n")
        raise SystemExit(2) from None


# libyaml's loader where PyYAML has it (ten times the pure-Python one's speed; the same documents)
_YAML_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def read_yaml(path):
    with open(path) as fh:
        return yaml.load(fh, Loader=_YAML_LOADER)


_SCHEMA = {}


def load_schema():
    """The config's schema (schemas/config.schema.yaml), read once per process; a copy each call."""
    if SCHEMA_PATH not in _SCHEMA:
        _SCHEMA[SCHEMA_PATH] = read_yaml(SCHEMA_PATH)
    return copy.deepcopy(_SCHEMA[SCHEMA_PATH])


def deep_merge(base, override):
    """Return a copy of ``base`` with ``override`` merged in, dictionaries recursively."""
    out = copy.deepcopy(base)
    for key, value in (override or {}).items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = deep_merge(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def _key(path):
    return ".".join(str(p) for p in path) if path else "<top level>"


# A stage's config file may leave out the sections the stage does not depend on (the DEM's
# leaves out `theory`, so that a theory change does not touch the DEM's input).
OPTIONAL_FOR_STAGES = ("theory",)

# The column builds that put the aggregate in the footprint as discs of its own material, which can be
# consolidated, expanded at installation and (encased_membrane) tied across
SWAPPED_BUILDS = ("material_swap", "encased_membrane")


def schema_errors(config, stage_optional=()):
    """Schema violations of ``config`` as 'key = value: reason' strings."""
    import jsonschema

    schema = load_schema()
    if stage_optional:
        schema = dict(schema, required=[k for k in schema["required"] if k not in stage_optional])
    validator = jsonschema.validators.validator_for(schema)(schema)
    problems = []
    for err in sorted(validator.iter_errors(config), key=lambda e: list(map(str, e.absolute_path))):
        leaf = _best_leaf(err)
        problems.append("config key `%s` = %r: %s" % (
            _key(leaf.absolute_path), leaf.instance, leaf.message))
    return problems


def _best_leaf(err):
    # allOf/oneOf wrap the useful message one level down
    while err.context:
        err = sorted(err.context, key=lambda e: len(e.absolute_path))[-1]
    return err


def scale_names(config):
    return sorted((config.get("scales") or {}).keys())


def effective_config(config, scale=None):
    """The base config with the override of ``scale`` (default ``config['scale']``) merged in.

    The result has no ``scales`` key; ``scale`` holds the name used. A scale's optional
    ``cases`` list restricts the cases run at that scale.
    """
    scale = scale or config.get("scale")
    scales = config.get("scales") or {}
    if scale not in scales:
        raise ConfigError(["config key `scale` = %r: must be one of %s" % (scale, scale_names(config))])
    override = copy.deepcopy(scales[scale])
    only = override.pop("cases", None)
    eff = deep_merge({k: v for k, v in config.items() if k != "scales"}, override)
    eff["scale"] = scale
    if only is not None:
        eff["cases"] = {name: eff["cases"][name] for name in only if name in eff["cases"]}
    return eff


# What the sand packing reads (yade_scripts/packing.py): the box, the sand's gradation and count,
# and its contact properties (None: the whole section). The packing script sees only these
# (packing_inputs), so a key it reads outside them fails at once, and the workflow's packing
# fingerprint is the same selection: a build setting never packs the sand again.
PACKING_READS = {
    "scale": None,
    "model": None,
    "packing": ("particle_count", "sand_radius_min_mm", "sand_radius_max_mm", "deposit", "surface",
                "levelling_pressure_kPa", "expansion_area_fraction"),
    "materials": ("sand",),
    # the deposit is made under the sand's contact law (the calibrated one, as configured)
    "calibration": ("micro_parameters",),
}


def packing_inputs(eff):
    """The part of an effective config that the sand packing depends on (PACKING_READS)."""
    return {section: eff[section] if names is None else {k: eff[section][k] for k in names if k in eff[section]}
            for section, names in PACKING_READS.items()}


# What only the loading run reads (how long it runs, what it records, how often it checkpoints):
# the packing, the builds and the step calibration never do, so the workflow leaves these keys out
# of their fingerprints (rules/common.smk), and changing one reruns the loading runs only.
LOADING_RUN_KEYS = {
    "load": ("cycles",),
    # (dem.rate_band: which cases the workflow also loads at 2T; the workflow's case configs drop it,
    # the jobs run from config.yaml by hand carry it, and no job reads it)
    "dem": ("steps_per_cycle", "steps_per_cycle_source", "cycle_model_time_s", "rate_band", "stress_band_mm",
            "fine_record_cycles", "vtk",
            "checkpoint_every_cycles", "loading_protocol", "staged_loading"),
}
# What only the step calibration reads (its candidates and criterion): the packing and the builds
# leave these out too; a change reruns the step calibration and, through steps_per_cycle.json, the runs.
STEP_CALIBRATION_KEYS = {
    "dem": ("step_calibration",),
}
# What one candidate of the step calibration does not depend on: what only the loading run reads
# (a candidate runs one cycle of its own model time and records nothing of the run's), the search's
# candidates and tolerance (extending the list keeps those done) and the thread count.
CANDIDATE_IGNORES = (LOADING_RUN_KEYS, {"dem": ("step_calibration", "threads")})


def without_keys(data, *key_sets):
    """``data`` without the keys of ``key_sets`` (section -> key names): a stage's fingerprint."""
    data = dict(data)
    for keys in key_sets:
        for section, names in keys.items():
            if section in data:
                data[section] = {k: v for k, v in data[section].items() if k not in names}
    return data


def column_cases(config):
    """Names of the cases that have a column (not the control)."""
    return [name for name, c in config["cases"].items() if c.get("column_radius_mm") is not None]


def mean_disc_area_mm2(r_min, r_max):
    """Mean disc area for radii uniform in [r_min, r_max]: pi * E[r^2]."""
    return math.pi * (r_min ** 2 + r_min * r_max + r_max ** 2) / 3.0


DEFAULT_VARIANT = "dense_elastic"


def results_dir(eff):
    """Where a study's results go: results/<scale>/ for the default variant, else
    results/<variant>/<scale>/ (``model_variant``; absent = the default)."""
    variant = eff.get("model_variant", DEFAULT_VARIANT)
    return "results/%s" % eff["scale"] if variant == DEFAULT_VARIANT else "results/%s/%s" % (variant, eff["scale"])


def area_fraction(eff):
    """Fraction of the model box covered by the sand discs of the gradation (-)."""
    p, m = eff["packing"], eff["model"]
    discs = p["particle_count"] * mean_disc_area_mm2(p["sand_radius_min_mm"], p["sand_radius_max_mm"])
    return discs / (m["width_mm"] * m["height_mm"])


def column_depth_available_mm(eff):
    """Depth below the cushion in which a column can sit: H - l1 (mm)."""
    return eff["model"]["height_mm"] - eff["model"]["cushion_thickness_mm"]


def aggregate_particles_across(eff, radius_mm):
    """How many mean-size aggregate particles fit across a column of radius ``radius_mm``."""
    p = eff["packing"]
    mean_d = p["aggregate_radius_min_mm"] + p["aggregate_radius_max_mm"]
    return 2.0 * radius_mm / mean_d


def unresolved_cases(eff, min_particles_across=4.0):
    """Column cases narrower than ``min_particles_across`` aggregate particles at this scale."""
    return [n for n in column_cases(eff)
            if aggregate_particles_across(eff, eff["cases"][n]["column_radius_mm"]) < min_particles_across]


def rate_band_cases(eff):
    """The cases of a study loaded again at twice the model time per cycle (``dem.rate_band``: true
    for every case, false for none, or a list of names), among the cases the scale runs; none for a
    staged loading (the band is of continuous cycles)."""
    band = eff["dem"].get("rate_band", False)
    if eff["dem"].get("loading_protocol") == "staged" or not band:
        return []
    return sorted(eff["cases"]) if band is True else [c for c in sorted(eff["cases"]) if c in band]


def for_case(cfg, case):
    """The effective config of one case's DEM runs: the case entry's own ``encasement`` keys (if
    any) over ``materials.encasement``. Every other key is the study's: one model for all cases."""
    own = (cfg["cases"][case] or {}).get("encasement")
    if not own:
        return cfg
    return dict(cfg, materials=dict(cfg["materials"], encasement=dict(cfg["materials"]["encasement"], **own)))


def validate_config(config, scale=None):
    """Validate a raw config (schema, then cross-field checks); return the effective config.

    A config without a `theory` section is a stage config (the DEM's) and is accepted as such.

    Raises :class:`ConfigError` listing every problem before any job starts.
    """
    optional = tuple(k for k in OPTIONAL_FOR_STAGES if k not in config)
    problems = schema_errors(config, optional)
    if problems:
        raise ConfigError(problems)
    scale = scale or config["scale"]
    if scale not in config["scales"]:
        raise ConfigError(["config key `scale` = %r: must be one of %s" % (scale, scale_names(config))])
    eff = effective_config(config, scale)
    problems = schema_errors(dict(eff, scales=config["scales"]), optional)
    from gesc.config_checks import cross_field_errors     # (it imports this module's helpers)
    problems += cross_field_errors(config, eff)
    if problems:
        raise ConfigError(problems)
    return eff


def _setting_value(text):
    """A ``--set`` value as YAML reads it, except that ``1e-9`` is a number (YAML 1.1 wants ``1.0e-9``)."""
    value = yaml.safe_load(text)
    if isinstance(value, str):
        try:
            return float(value)
        except ValueError:
            pass
    return value


def parse_settings(settings):
    """``KEY=VALUE`` strings (dotted key, YAML value) as a nested dict: ``dem.loading_protocol=staged``."""
    out, problems = {}, []
    for item in settings:
        key, sep, value = item.partition("=")
        parts = key.strip().split(".")
        if not sep or not all(parts):
            problems.append("--set %r: must be KEY=VALUE with a dotted key, e.g. dem.loading_protocol=staged" % item)
            continue
        node = out
        for part in parts[:-1]:
            node = node.setdefault(part, {})
            if not isinstance(node, dict):
                problems.append("--set %r: %s is set twice, once as a value" % (item, part))
                break
        else:
            node[parts[-1]] = _setting_value(value)
    if problems:
        raise ConfigError(problems)
    return out


def load_config(path=None, scale=None, overrides=None, settings=()):
    """Read ``path`` (default: the repository's config.yaml), merge ``overrides``, validate.

    ``settings`` (``KEY=VALUE`` strings, :func:`parse_settings`) have the last word: they are
    merged into the chosen scale's overrides, so a key the scale sets is overridden too; a
    section no scale may override (``materials``, ``cases``) is merged into the file's own. They
    are validated like the file.

    Returns the effective config of ``scale`` (default: the config's own ``scale``).
    """
    raw = read_yaml(path or DEFAULT_CONFIG)
    if overrides:
        raw = deep_merge(raw, overrides)
    scales, name = raw.get("scales") or {}, scale or raw.get("scale")
    if settings and name in scales:          # (an unknown scale: validate_config names it)
        given = parse_settings(settings)
        in_scale = set(load_schema()["$defs"]["scale_override"]["properties"])
        top = {k: v for k, v in given.items() if k not in in_scale}
        if top:
            raw = deep_merge(raw, top)
        given = {k: v for k, v in given.items() if k in in_scale}
        raw = dict(raw, scales=dict(scales, **{name: deep_merge(scales[name] or {}, given)}))
    return validate_config(raw, scale)

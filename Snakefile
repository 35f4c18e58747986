# GESC composite foundation under cyclic loading: from config.yaml to the paper's results.
#
# Method (paper §2-5), one rule file per stage:
#   rules/common.smk   the validated configuration of the chosen scale, written once per scale
#   rules/calibrate.smk biaxial tests calibrate the micro-parameters of sand and aggregate (§2.2)
#   rules/simulate.smk the DEM (§2): sand packing per seed, the search of the loading rate, each case
#                      at that rate and at half of it
#   rules/analyse.smk  bulge profile, l0 and r_e, stress ratio, settlement per case and seed (§5)
#   rules/theory.smk   the analytical settlement model (§3-4) on the paper's own inputs (Table 3)
#   rules/elastic_twin.smk the same box as a plane-strain linear-elastic FE model: w and n per case
#   rules/report.smk   Table 2, Table 3 (DEM against theory), Figs 6-8, the HTML report
#   rules/screen.smk   the screen of the paper's unstated choices (configs/regime_screen.yaml):
#                      target `regime_screen`, not part of `all`
#   rules/validation/  the studies the validation pages cite, each a target not part of `all`:
#                      `paper_resolution` (resolution.smk), `unit_cell`, `validate_extrapolation`,
#                      `bench_dem` and `bench_steps` (bench.smk)
#
# Pick a scale with `--config scale=smoke|quick|paper` (default: config.yaml's `scale`).
from snakemake.utils import min_version, validate

min_version("9.0")

configfile: "config.yaml"

# Types and ranges (schemas/config.schema.yaml), then the cross-field checks of gesc/config.py:
# a bad value stops the workflow here, before any job starts. gesc.config reports every
# problem as `key = value: what is allowed`; Snakemake's validate() then checks the same schema.
sys.path.insert(0, workflow.basedir)
from gesc.config import (LOADING_RUN_KEYS, STEP_CALIBRATION_KEYS, packing_inputs, validate_config,
                         without_keys)

# (`--config regime_screen=FILE`: the screen's spec, rules/screen.smk; not a key of the study)
SCREEN_SPEC = config.pop("regime_screen", "configs/regime_screen.yaml")
# (`--config res_seed=1 ...`: the validation studies' own settings, rules/validation/; not keys of the study)
VALIDATION = {k: config.pop(k) for k in list(config) if k.startswith(("res_", "cell_", "long_", "bench_"))}
STUDY = validate_config(config)
validate(config, "schemas/config.schema.yaml")
SCALE = STUDY["scale"]

report: "report/workflow.rst"

include: "rules/common.smk"
include: "rules/calibrate.smk"
include: "rules/simulate.smk"
include: "rules/analyse.smk"
include: "rules/theory.smk"
include: "rules/elastic_twin.smk"
include: "rules/report.smk"
include: "rules/screen.smk"
include: "rules/validation/resolution.smk"
include: "rules/validation/unit_cell.smk"
include: "rules/validation/extrapolation.smk"
include: "rules/validation/bench.smk"


rule all:
    input:
        study_targets(),
        rules.elastic_twin.output.csv,
    default_target: True

# The effective configuration of the run, written for the scripts to read.
#
# Each stage reads only the part of the configuration it depends on, written at parse time and
# rewritten only when its content changes: a change to a theory parameter touches
# results/<scale>/config/theory.yaml only, so no DEM job reruns.
import json
import os

PYTHON = sys.executable
from gesc.config import results_dir
RESULTS = results_dir(STUDY)     # results/<scale>, or results/<variant>/<scale> for a model variant

wildcard_constraints:
    case="[A-Za-z][A-Za-z0-9_]*",
    seed=r"\d+",

THEORY_SECTIONS = ("theory",)

# Minutes a job of each DEM rule may run (the `runtime` a cluster scheduler gets; a local run
# ignores it), by scale: at least the study's own `make bench` wall times times three (smoke: the
# test suite's smoke study; quick: the quick studies of 2026-12-18, the loading at 0.27 s per cycle
# and 131-167 steps/s; the search of the time, at most its five candidates' one cycle each, 2 s of
# model time; the rate band's runs get twice simulate_case's), the long scale's 1500-cycle runs
# (docs/performance.md), and at the paper scale the projection there (1500 cycles of 0.27 s at
# dt 1.01e-5 s and 37.5 steps/s: 712 s a cycle, 297 h; a job that hits its limit resumes from
# its checkpoint when resubmitted). A scale not listed takes the paper's.
JOB_MINUTES = {
    "smoke": {"packing": 10, "calibrate_material": 15, "build_case": 10, "find_steps_per_cycle": 30,
              "simulate_case": 15},
    "quick": {"packing": 10, "calibrate_material": 25, "build_case": 5, "find_steps_per_cycle": 30,
              "simulate_case": 35},
    "long": {"packing": 10, "calibrate_material": 15, "build_case": 10, "find_steps_per_cycle": 30,
             "simulate_case": 3 * 24 * 60},
    "paper": {"packing": 24 * 60, "calibrate_material": 60, "build_case": 3 * 60, "find_steps_per_cycle": 4 * 24 * 60,
              "simulate_case": 15 * 24 * 60},
}


def job_minutes(rule):
    """The runtime (minutes) of a DEM rule's jobs at this scale (:data:`JOB_MINUTES`)."""
    return JOB_MINUTES.get(SCALE, JOB_MINUTES["paper"])[rule]


# Memory (MB) of a DEM job, by scale: the quick study's `make bench` peaks (0.27-0.28 GB for the
# packing, the calibrations, the builds and the runs; 2026-12-18) times about four; smoke and long
# are smaller models. The paper scale's peak is not measured: a 22,286-disc model holds about six
# times quick's discs and contacts, hence 2 GB.
JOB_MEM_MB = {"smoke": 1000, "quick": 1200, "long": 1000, "paper": 2000}


def job_mem_mb():
    """The memory (MB) a DEM job asks for at this scale (:data:`JOB_MEM_MB`)."""
    return JOB_MEM_MB.get(SCALE, JOB_MEM_MB["paper"])


def write_if_changed(path, data):
    """Write ``data`` as YAML-compatible JSON to ``path`` unless the file already holds it."""
    text = json.dumps(data, indent=1, sort_keys=True) + "\n"
    if os.path.exists(path):
        with open(path) as fh:
            if fh.read() == text:
                return path
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w") as fh:
        fh.write(text)
    os.replace(tmp, path)
    return path


def stage_config(exclude=(), per_seed=False):
    """The effective config (as a loadable config file: one scale, no override) of a stage.

    ``per_seed``: for jobs that get their seed as a wildcard, the list of seeds is cut to the first
    (a loadable default), so that adding a seed leaves the jobs of the other seeds alone.
    """
    data = {k: v for k, v in STUDY.items() if k not in exclude}
    data["scales"] = {SCALE: {}}
    if per_seed:
        data["seeds"] = STUDY["seeds"][:1]
    return data


# theory: everything; simulation: everything but the theory constants
THEORY_CONFIG = write_if_changed(f"{RESULTS}/config/theory.json", stage_config())
DEM_CONFIG = write_if_changed(f"{RESULTS}/config/dem.json", stage_config(exclude=THEORY_SECTIONS))


# staged cycles (dem.loading_protocol): the runs need no step calibration (README, 'The staged cycle')
STAGED = STUDY["dem"]["loading_protocol"] == "staged"
# continuous cycles at the search's model time per cycle (steps_per_cycle.json; each case its count
# at its own time step), or as configured (dem.steps_per_cycle_source: model_time or config): then
# no search runs
CALIBRATED_STEPS = not STAGED and STUDY["dem"]["steps_per_cycle_source"] == "calibration"
# the rate band (dem.rate_band): the cases loaded again at twice the model time per cycle (every
# case, or those named), in results/<scale>/dem/<case>/seed<k>/twice_the_time/ (continuous cycles only)
from gesc.config import rate_band_cases
RATE_BAND_CASES = rate_band_cases(STUDY)
RATE_BAND = bool(RATE_BAND_CASES)
from gesc.dem_files import RATE_BAND_DIR
# which keys each stage leaves out of its fingerprint: gesc/config.py (LOADING_RUN_KEYS, read by the
# loading runs only; STEP_CALIBRATION_KEYS, by the step calibration only), shared with the step
# search's own resume check (yade_scripts/steps_search.py)

# the sand packing: only what it reads (gesc/config.py: PACKING_READS), so a build setting (the
# settling, the zero-load drift check, the mass scales) rebuilds the cases from the same packing
# (with the stage config's `scales` and first seed, which change nothing: kept so that the
# fingerprints of existing studies stay as they are)
_PACKING_STAGE = stage_config(per_seed=True)
PACKING_CONFIG = write_if_changed(f"{RESULTS}/config/packing.json", dict(
    packing_inputs(_PACKING_STAGE), scales=_PACKING_STAGE["scales"], seeds=_PACKING_STAGE["seeds"]))


def widest_case():
    """The column case whose footprint the control case's stresses are measured in (the widest)."""
    cols = {n: c["column_radius_mm"] for n, c in STUDY["cases"].items() if c["column_radius_mm"] is not None}
    if not cols:
        return None
    widest = max(cols.values())
    return sorted(n for n, r in cols.items() if r == widest)[0]     # a tie keeps the first name


def case_config(case):
    """The DEM config of one case: every DEM section, but of `cases` (and of the staged
    settings) only what this run reads.

    A foundation run reads its own case, and the control case also the widest column (its
    stresses are measured in that footprint). So adding or editing another case leaves this
    file, and the run, alone.
    """
    data = stage_config(exclude=THEORY_SECTIONS, per_seed=True)
    if not STAGED:      # continuous cycles read none of the staged settings: editing them reruns no run
        data["dem"] = {k: v for k, v in data["dem"].items() if k != "staged_loading"}
    keep = {case}
    if STUDY["cases"][case]["column_radius_mm"] is None and widest_case():
        keep.add(widest_case())
    data["cases"] = {k: v for k, v in STUDY["cases"].items() if k in keep}
    # which cases carry a rate band is the workflow's (RATE_BAND_CASES): no run reads it, so that
    # naming another case for the band reruns no run
    data["dem"] = {k: v for k, v in data["dem"].items() if k != "rate_band"}
    return data


CASE_CONFIG = {c: write_if_changed(f"{RESULTS}/config/case_{c}.json", case_config(c)) for c in STUDY["cases"]}
# what a case's build depends on: its config without LOADING_RUN_KEYS and STEP_CALIBRATION_KEYS;
# the step calibration on a build: the build's and its own keys
BUILD_FINGERPRINT = {c: write_if_changed(f"{RESULTS}/config/build_{c}.json",
                                         without_keys(case_config(c), LOADING_RUN_KEYS, STEP_CALIBRATION_KEYS))
                     for c in STUDY["cases"]}


def step_calibration_fingerprint(case):
    """What the step calibration on ``case``'s build depends on (written when the workflow loads)."""
    return write_if_changed(f"{RESULTS}/config/step_calibration.json", without_keys(case_config(case), LOADING_RUN_KEYS))


def study_targets():
    """Every file the study produces at the chosen scale (extended stage by stage)."""
    return [
        "results/theory/paper_table3.csv",
        "results/theory/paper_table3.json",
        f"{RESULTS}/table2.csv",
        f"{RESULTS}/table3.csv",
        f"{RESULTS}/trends.csv",
        f"{RESULTS}/figures/fig6_bulge.png",
        f"{RESULTS}/figures/fig7_settlement.png",
        f"{RESULTS}/figures/fig8_settlement_vs_geometry.png",
        f"{RESULTS}/figures/stress_ratio.png",
        f"{RESULTS}/materials/sand.json",
        f"{RESULTS}/materials/aggregate.json",
        f"{RESULTS}/figures/calibration_sand.png",
        f"{RESULTS}/figures/calibration_aggregate.png",
    ]

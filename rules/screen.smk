# The screen of the paper's unstated choices (configs/regime_screen.yaml; gesc/screen.py reads and
# checks it): each level's ground is deposited per seed, the control A and the column case D are
# built on it and loaded once, slowly, to the peak and back (yade_scripts/single_loading.py), the
# control again at half the ramp time (the rate band), and every level whose control settles
# more than `cycles_when_control_over_twin` times its elastic twin is cycled (10 cycles of A and
# D). analysis/regime_screen.py turns each run into a row and the rows into the table.
#
# Each row is also kept as a record under docs/data/regime_screen/ (`make screen` publishes them,
# with the commit, date and machine): a run whose committed record has the same fingerprint (the
# level, its ground and contact law, the study's DEM config, the seed, the ramps) is not rerun.
from gesc.screen import (CALIBRATED, check_level_configs, control_level, fingerprint, ground_of, level_settings,
                         load_screen, materials_of)

SCREEN = load_screen(SCREEN_SPEC, STUDY["cases"])
check_level_configs(SCREEN, DEM_CONFIG, SCALE)
SCREEN_DIR = f"results/screen/{SCALE}"
SCREEN_RECORDS = f"docs/data/regime_screen/{SCALE}"
with open(DEM_CONFIG) as _fh:
    _DEM_CONFIG_DATA = json.load(_fh)
# no screen run reads dem.rate_band (which of the study's cases also run at twice the time): in
# the runs' identity it is held at `true`, the value the records were first made under, so that
# choosing the study's band cases reruns none of the screen
_DEM_CONFIG_DATA["dem"]["rate_band"] = True
# nor the search of the model time (the screen's runs take their times from the spec): its
# criterion's keys added since the records were made are left out of the runs' identity
for _key in ("inertial_number_limit", "min_margin"):
    _DEM_CONFIG_DATA["dem"]["step_calibration"].pop(_key, None)

wildcard_constraints:
    level="[A-Za-z0-9_.]+",
    ground="[A-Za-z0-9_.]+",
    mat="[A-Za-z0-9_.]+",


def screen_materials_dir(level):
    """The material calibration a level's jobs read: the study's, or the screen's variant of it."""
    name = materials_of(SCREEN, level)
    return f"{RESULTS}/materials" if name == CALIBRATED else f"{SCREEN_DIR}/materials/{name}"


def screen_packing(level, seed):
    """The packing of a level's ground: the study's own for the default ground, else the screen's."""
    ground = ground_of(SCREEN, level)
    g = SCREEN["grounds"][ground]
    if not g["packing"] and g["materials"] == CALIBRATED:
        return f"{RESULTS}/packing/seed{seed}.txt"
    return f"{SCREEN_DIR}/ground/{ground}/seed{seed}.txt"


def screen_set(level):
    return "".join(" --set %s" % s for s in level_settings(SCREEN, level))


def run_fingerprint(level, case, seed, kind):
    """The identity of one run: what the row depends on (a committed record must match it)."""
    ground = ground_of(SCREEN, level)
    return fingerprint(kind, case, int(seed), SCREEN["grounds"][ground], SCREEN["materials"][materials_of(SCREEN, level)],
                       SCREEN["levels"][level]["set"], _DEM_CONFIG_DATA,
                       {k: SCREEN[k] for k in ("single_loading_ramp_s", "rate_band_ramp_s", "cycles",
                                               "cycle_model_time_s")})


def screen_row(level, case, seed, kind):
    """The row of one run: its committed record when that has the run's fingerprint and no newer
    row is in results/, else the row results/ makes (kind: single or cycles)."""
    made = f"{SCREEN_DIR}/{level}/{case}/seed{seed}/{kind}_row.json"
    record = f"{SCREEN_RECORDS}/{level}/{case}_seed{seed}_{kind}.json"
    if not os.path.exists(made) and os.path.exists(record):
        with open(record) as fh:
            if json.load(fh).get("fingerprint") == run_fingerprint(level, case, seed, kind):
                return record
    return made


def material_fingerprint(mat):
    """The identity of one screen material's calibration: its spec and the study's DEM config."""
    return fingerprint("material", SCREEN["materials"][mat], _DEM_CONFIG_DATA)


def screen_material_report(mat):
    """A material's calibration as the screen's table needs it: its committed record when that has
    the calibration's fingerprint and results/ holds none, else the one results/ makes."""
    made = f"{SCREEN_DIR}/materials/{mat}/sand.json"
    record = f"docs/data/regime_screen_materials/{SCALE}/{mat}.json"
    if not os.path.exists(made) and os.path.exists(record):
        with open(record) as fh:
            if json.load(fh).get("fingerprint") == material_fingerprint(mat):
                return record
    return made


def screen_material_args(mat):
    """biaxial.py's arguments for a screen's sand: its config ``settings`` (e.g. samples made as a
    ground is), and either a search afresh to the targets (``search: true``) or the calibration's
    kn and ks/kn at its own or another contact friction (``sand_contact_friction_deg``), the tests
    run once to report the E, nu and phi that result."""
    m = SCREEN["materials"][mat]
    sets = "".join(" --set %s" % s for s in m.get("settings", []))
    if m.get("search"):
        return sets
    friction = m.get("sand_contact_friction_deg")
    return sets + (" --no-search $({PYTHON} -m analysis.regime_screen micro-args --calibration {sand}{f})").format(
        PYTHON=PYTHON, sand=f"{RESULTS}/materials/sand.json", f="" if friction is None else " --friction-deg %r" % friction)


rule screen_sand_material:
    # the sand of another contact law or tested on other samples: the calibration's kn and ks/kn at
    # its own or another contact friction (the tests run once to report the E, nu and phi that
    # result), or a calibration searched afresh, under the material's settings; the aggregate's kept
    input:
        sand=f"{RESULTS}/materials/sand.json",
        aggregate=f"{RESULTS}/materials/aggregate.json",
    output:
        sand=f"{SCREEN_DIR}/materials/{{mat}}/sand.json",
        aggregate=f"{SCREEN_DIR}/materials/{{mat}}/aggregate.json",
        fingerprint=f"{SCREEN_DIR}/materials/{{mat}}/fingerprint.txt",
    params:
        args=lambda w: screen_material_args(w.mat),
        fingerprint=lambda w: material_fingerprint(w.mat),
    log:
        f"{SCREEN_DIR}/logs/material_{{mat}}.log",
    threads: 1
    resources:
        mem_mb=job_mem_mb(),
        runtime=job_minutes("calibrate_material"),
    shell:
        "{YADE} -j1 yade_scripts/biaxial.py --config {DEM_CONFIG} --material sand{params.args}"
        " --out {output.sand} > {log} 2>&1 && cp {input.aggregate} {output.aggregate}"
        " && echo {params.fingerprint} > {output.fingerprint}"


def _ground_level(ground):
    """A level on ``ground`` (its packing settings and contact law are the ground's)."""
    return next(n for n in SCREEN["levels"] if ground_of(SCREEN, n) == ground)


rule screen_packing:
    input:
        materials=lambda w: [f"{screen_materials_dir(_ground_level(w.ground))}/sand.json"],
    output:
        packing=f"{SCREEN_DIR}/ground/{{ground}}/seed{{seed}}.txt",
        stats=f"{SCREEN_DIR}/ground/{{ground}}/seed{{seed}}.txt.json",
    params:
        materials=lambda w: screen_materials_dir(_ground_level(w.ground)),
        set=lambda w: "".join(" --set %s" % s for s in SCREEN["grounds"][w.ground]["packing"]),
    priority: 20
    log:
        f"{SCREEN_DIR}/logs/packing_{{ground}}_seed{{seed}}.log",
    threads: 1
    resources:
        mem_mb=job_mem_mb(),
        runtime=job_minutes("packing"),
    shell:
        "{YADE} -j1 yade_scripts/packing.py --config {DEM_CONFIG} --seed {wildcards.seed}{params.set}"
        " --materials {params.materials} --out {output.packing} > {log} 2>&1"


rule screen_build:
    input:
        packing=lambda w: screen_packing(w.level, w.seed),
        materials=lambda w: [f"{screen_materials_dir(w.level)}/sand.json", f"{screen_materials_dir(w.level)}/aggregate.json"],
    output:
        built=f"{SCREEN_DIR}/{{level}}/{{case}}/seed{{seed}}/built.yade.gz",
        report=f"{SCREEN_DIR}/{{level}}/{{case}}/seed{{seed}}/built.json",
    params:
        out=lambda w: f"{SCREEN_DIR}/{w.level}/{w.case}/seed{w.seed}",
        materials=lambda w: screen_materials_dir(w.level),
        set=lambda w: screen_set(w.level),
    priority: 10
    log:
        f"{SCREEN_DIR}/logs/build_{{level}}_{{case}}_seed{{seed}}.log",
    threads: 1
    resources:
        mem_mb=job_mem_mb(),
        runtime=job_minutes("build_case"),
    shell:
        "{YADE} -j1 yade_scripts/build_case.py --config {DEM_CONFIG} --case {wildcards.case} --seed {wildcards.seed}"
        " --packing {input.packing} --materials {params.materials}{params.set} --out {params.out} > {log} 2>&1"


rule screen_built_state:
    # the built column case's discs, before any load: the reference of its bulge
    input:
        built=f"{SCREEN_DIR}/{{level}}/{{case}}/seed{{seed}}/built.yade.gz",
    output:
        state=f"{SCREEN_DIR}/{{level}}/{{case}}/seed{{seed}}/built_state/state.json",
    params:
        out=lambda w: f"{SCREEN_DIR}/{w.level}/{w.case}/seed{w.seed}/built_state",
        materials=lambda w: screen_materials_dir(w.level),
        set=lambda w: screen_set(w.level),
    log:
        f"{SCREEN_DIR}/logs/built_state_{{level}}_{{case}}_seed{{seed}}.log",
    threads: 1
    resources:
        mem_mb=job_mem_mb(),
        runtime=job_minutes("build_case"),
    shell:
        "{YADE} -j1 yade_scripts/build_state.py --config {DEM_CONFIG} --case {wildcards.case} --seed {wildcards.seed}"
        " --from-built {input.built} --materials {params.materials}{params.set} --out {params.out} > {log} 2>&1"


def single_loading_rule(ramp_key, name):
    """The command of one slow loading to the peak and back over ``SCREEN[ramp_key]`` seconds."""
    return ("{YADE} -j1 yade_scripts/single_loading.py --config {DEM_CONFIG} --case {wildcards.case}"
            " --seed {wildcards.seed} --from-built {input.built} --ramp-seconds " + str(SCREEN[ramp_key]) +
            " --materials {params.materials}{params.set} --out {params.out} > {log} 2>&1")


rule screen_single_loading:
    input:
        built=f"{SCREEN_DIR}/{{level}}/{{case}}/seed{{seed}}/built.yade.gz",
    output:
        summary=f"{SCREEN_DIR}/{{level}}/{{case}}/seed{{seed}}/single/single_loading.json",
    params:
        out=lambda w: f"{SCREEN_DIR}/{w.level}/{w.case}/seed{w.seed}/single",
        materials=lambda w: screen_materials_dir(w.level),
        set=lambda w: screen_set(w.level),
    log:
        f"{SCREEN_DIR}/logs/single_{{level}}_{{case}}_seed{{seed}}.log",
    threads: 1
    resources:
        mem_mb=job_mem_mb(),
        runtime=job_minutes("simulate_case"),
    shell:
        single_loading_rule("single_loading_ramp_s", "single")


rule screen_rate_band:
    # the control again at half the ramp time: how much the loading rate moves its settlement
    input:
        built=f"{SCREEN_DIR}/{{level}}/{{case}}/seed{{seed}}/built.yade.gz",
    output:
        summary=f"{SCREEN_DIR}/{{level}}/{{case}}/seed{{seed}}/single_fast/single_loading.json",
    params:
        out=lambda w: f"{SCREEN_DIR}/{w.level}/{w.case}/seed{w.seed}/single_fast",
        materials=lambda w: screen_materials_dir(w.level),
        set=lambda w: screen_set(w.level),
    log:
        f"{SCREEN_DIR}/logs/single_fast_{{level}}_{{case}}_seed{{seed}}.log",
    threads: 1
    resources:
        mem_mb=job_mem_mb(),
        runtime=job_minutes("simulate_case"),
    shell:
        single_loading_rule("rate_band_ramp_s", "single_fast")


def _is_control(case):
    return STUDY["cases"][case]["column_radius_mm"] is None


checkpoint screen_single_row:
    # a checkpoint: whether a level is cycled is read from its control's row
    input:
        twin=f"{RESULTS}/elastic_twin.csv",
        single=f"{SCREEN_DIR}/{{level}}/{{case}}/seed{{seed}}/single/single_loading.json",
        fast=lambda w: f"{SCREEN_DIR}/{w.level}/{w.case}/seed{w.seed}/single_fast/single_loading.json"
        if _is_control(w.case) else [],
        state=lambda w: [] if _is_control(w.case) else f"{SCREEN_DIR}/{w.level}/{w.case}/seed{w.seed}/built_state/state.json",
        packing=lambda w: screen_packing(w.level, w.seed),
        materials=lambda w: f"{screen_materials_dir(w.level)}/sand.json",
    output:
        row=f"{SCREEN_DIR}/{{level}}/{{case}}/seed{{seed}}/single_row.json",
    params:
        run=lambda w: f"{SCREEN_DIR}/{w.level}/{w.case}/seed{w.seed}",
        fingerprint=lambda w: run_fingerprint(w.level, w.case, w.seed, "single"),
        materials=lambda w: screen_materials_dir(w.level),
    log:
        f"{SCREEN_DIR}/logs/single_row_{{level}}_{{case}}_seed{{seed}}.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    shell:
        "{PYTHON} -m analysis.regime_screen single-row --config {DEM_CONFIG} --level {wildcards.level}"
        " --case {wildcards.case} --seed {wildcards.seed} --run {params.run} --packing {input.packing}"
        " --materials {params.materials} --twin {input.twin} --fingerprint {params.fingerprint}"
        " --out {output.row} > {log} 2>&1"


rule screen_cycles:
    input:
        built=f"{SCREEN_DIR}/{{level}}/{{case}}/seed{{seed}}/built.yade.gz",
    output:
        run=f"{SCREEN_DIR}/{{level}}/{{case}}/seed{{seed}}/cycles/run.json",
        history=f"{SCREEN_DIR}/{{level}}/{{case}}/seed{{seed}}/cycles/history.csv",
    params:
        out=lambda w: f"{SCREEN_DIR}/{w.level}/{w.case}/seed{w.seed}/cycles",
        materials=lambda w: screen_materials_dir(w.level),
        set=lambda w: screen_set(w.level),
    log:
        f"{SCREEN_DIR}/logs/cycles_{{level}}_{{case}}_seed{{seed}}.log",
    threads: 1
    resources:
        mem_mb=job_mem_mb(),
        runtime=job_minutes("simulate_case"),
    shell:
        # resumable: an interrupted run goes on from its last checkpoint
        "{YADE} -j1 yade_scripts/load_case.py --config {DEM_CONFIG} --case {wildcards.case} --seed {wildcards.seed}"
        " --from-built {input.built} --set dem.steps_per_cycle_source=model_time"
        " --set dem.cycle_model_time_s={SCREEN[cycle_model_time_s]} --cycles {SCREEN[cycles]}"
        " --materials {params.materials}{params.set} --out {params.out} --resume > {log} 2>&1"


rule screen_cycles_row:
    input:
        run=f"{SCREEN_DIR}/{{level}}/{{case}}/seed{{seed}}/cycles/run.json",
    output:
        row=f"{SCREEN_DIR}/{{level}}/{{case}}/seed{{seed}}/cycles_row.json",
    params:
        run=lambda w: f"{SCREEN_DIR}/{w.level}/{w.case}/seed{w.seed}/cycles",
        fingerprint=lambda w: run_fingerprint(w.level, w.case, w.seed, "cycles"),
    log:
        f"{SCREEN_DIR}/logs/cycles_row_{{level}}_{{case}}_seed{{seed}}.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    shell:
        "{PYTHON} -m analysis.regime_screen cycles-row --config {DEM_CONFIG} --level {wildcards.level}"
        " --case {wildcards.case} --seed {wildcards.seed} --run {params.run}"
        " --fingerprint {params.fingerprint} --out {output.row} > {log} 2>&1"


def screen_control_case():
    return next(c for c in SCREEN["cases"] if _is_control(c))


def screen_single_rows():
    """Every single loading's row of the screen: each level's cases, each seed."""
    return [screen_row(level, case, seed, "single") for level, lv in SCREEN["levels"].items()
            for case in lv["cases"] for seed in SCREEN["seeds"]]


def screen_cycled(level):
    """Whether a level is cycled: its control's (first seed's) single loading settles more than
    `cycles_when_control_over_twin` times the elastic twin's control (the row holds both)."""
    control = screen_control_case()
    other, seed = control_level(SCREEN, level), SCREEN["seeds"][0]
    path = screen_row(other, control, seed, "single")
    if path.startswith(SCREEN_DIR):     # made by this workflow: wait for it
        path = checkpoints.screen_single_row.get(level=other, case=control, seed=seed).output.row
    with open(path) as fh:
        row = json.load(fh)
    return row["w_peak_mm"] > SCREEN["cycles_when_control_over_twin"] * row["w_twin_mm"]


def screen_cycle_rows(wildcards):
    """The cycles' rows of every cycled level (known once the first seed's controls are loaded)."""
    rows = []
    for level, lv in SCREEN["levels"].items():
        if screen_cycled(level):
            cases = lv["cases"]
            rows += [screen_row(level, c, s, "cycles") for c in cases for s in SCREEN["seeds"]]
    return rows


rule regime_screen:
    # the table of the screen: every level beside the default, mean and range over the seeds
    input:
        singles=screen_single_rows(),
        cycles=screen_cycle_rows,
        # every material, those no ground is made with too (the calibrated sand tested in a state);
        # a committed record of the same calibration stands for it
        materials=[screen_material_report(m) for m in SCREEN["materials"] if m != CALIBRATED],
        screen=SCREEN_SPEC,
    output:
        csv=f"{SCREEN_DIR}/regime_screen.csv",
        md=f"{SCREEN_DIR}/regime_screen.md",
    log:
        f"{SCREEN_DIR}/logs/regime_screen.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    shell:
        "{PYTHON} -m analysis.regime_screen table --screen {input.screen}"
        " --rows {input.singles} {input.cycles} --out-csv {output.csv} --out-md {output.md} > {log} 2>&1"

# The paper's resolution for ten cycles (docs/validation/resolution.md): the paper's 22,286 sand
# discs under the quick calibration's micro-parameters (so that the resolution alone changes), one
# deposit, every case built from it and cycled at one model time per cycle, each build's state
# dumped; then the cases' cycles beside the control's (validation.cycles_table) and the ground by
# region (analysis.ground_state). Target `paper_resolution` (`make paper-resolution`), not part of
# `all`. A stopped loading resumes from its checkpoint, started afresh if its build or its time per
# cycle changed since. On the 2-core machine (2026-12-22): 45-70 min for the packing, 5-11 min a
# build, 35-38 min a case's ten cycles at 0.0675 s.
#
# Its settings (`--config res_KEY=VALUE`, the Makefile's RES_KEY):
#   res_seed       the deposit's seed (1)
#   res_cases      the cases, the control A among them (A B C D E F)
#   res_scale      the count and gradation (paper; smoke checks the target in minutes)
#   res_materials  the micro-parameters (the study variant's quick calibration, made if missing)
#   res_cycle_s    model time per cycle (a variant's own dem.cycle_model_time_s, else 0.0675 s)
# A model variant's settings (configs/variants/<name>.yaml) go to every step; its results apart.
from gesc.config import DEFAULT_VARIANT, read_yaml
from gesc.where import model_settings

RES_VARIANT = STUDY.get("model_variant", DEFAULT_VARIANT)
_RES_OVERLAY = {} if RES_VARIANT == DEFAULT_VARIANT else read_yaml(f"configs/variants/{RES_VARIANT}.yaml")
RES_SEED = int(VALIDATION.get("res_seed", 1))
_cases = VALIDATION.get("res_cases", "A B C D E F")
RES_CASES = _cases.split() if isinstance(_cases, str) else [str(c) for c in _cases]
RES_SCALE = str(VALIDATION.get("res_scale", "paper"))
_RES_OWN_MATERIALS = f"{os.path.dirname(RESULTS)}/quick/materials"
RES_MATERIALS = str(VALIDATION.get("res_materials", _RES_OWN_MATERIALS))
RES_CYCLE_S = float(VALIDATION.get("res_cycle_s", _RES_OVERLAY.get("dem", {}).get("cycle_model_time_s", 0.0675)))
RES_SETS = "".join(" --set '%s'" % s for s in model_settings(_RES_OVERLAY))
RES = f"{os.path.dirname(RESULTS)}/{RES_SCALE}_resolution/seed{RES_SEED}"
RES_COMMON = (f"--scale {RES_SCALE} --seed {RES_SEED} --materials {RES_MATERIALS} --packing {RES}/packing.txt"
              + RES_SETS)


def res_materials():
    """The micro-parameters' files; a clear error where they are neither there nor made here."""
    files = [f"{RES_MATERIALS}/sand.json", f"{RES_MATERIALS}/aggregate.json"]
    if "A" not in RES_CASES:
        raise ValueError(f"paper_resolution: res_cases = {RES_CASES} must hold the control, A")
    if RES_CYCLE_S <= 0:
        raise ValueError(f"paper_resolution: res_cycle_s = {RES_CYCLE_S} must be a model time > 0 s")
    producible = SCALE == "quick" and os.path.normpath(RES_MATERIALS) == os.path.normpath(f"{RESULTS}/materials")
    if not producible and not all(os.path.exists(f) for f in files):
        raise ValueError(f"paper_resolution: res_materials = {RES_MATERIALS} holds no sand.json and aggregate.json "
                         f"(the default, {_RES_OWN_MATERIALS}, is made by the quick study)")
    return files


rule res_packing:
    input:
        materials=lambda w: res_materials(),
    output:
        packing=f"{RES}/packing.txt",
    params:
        materials=os.path.abspath(RES_MATERIALS),
    log:
        f"{RES}/packing.log",
    threads: 1
    resources:
        mem_mb=JOB_MEM_MB["paper"],
        runtime=JOB_MINUTES["paper"]["packing"],
    shell:
        "{YADE} -j1 yade_scripts/packing.py --scale {RES_SCALE} --seed {RES_SEED} --materials {RES_MATERIALS}"
        "{RES_SETS} --out {output.packing} > {log} 2>&1"


def res_priority(w):
    """The control and D first: where the study is stopped early, their pair is the one that is done."""
    return 5 if w.case in ("A", "D") else 0


rule res_build:
    input:
        packing=f"{RES}/packing.txt",
    output:
        report=f"{RES}/build_{{case}}/built.json",
    priority: res_priority
    log:
        f"{RES}/build_{{case}}.log",
    threads: 1
    resources:
        mem_mb=JOB_MEM_MB["paper"],
        runtime=JOB_MINUTES["paper"]["build_case"],
    shell:
        "{YADE} -j1 yade_scripts/build_case.py {RES_COMMON} --case {wildcards.case} --out {RES}/build_{wildcards.case}"
        " > {log} 2>&1"


rule res_built_state:
    input:
        report=f"{RES}/build_{{case}}/built.json",
    output:
        state=f"{RES}/state_{{case}}/state.json",
    log:
        f"{RES}/state_{{case}}.log",
    threads: 1
    resources:
        mem_mb=JOB_MEM_MB["paper"],
        runtime=JOB_MINUTES["paper"]["build_case"],
    shell:
        "{YADE} -j1 yade_scripts/build_state.py {RES_COMMON} --case {wildcards.case}"
        " --from-built {RES}/build_{wildcards.case}/built.yade.gz --out {RES}/state_{wildcards.case} > {log} 2>&1"


rule res_cycles:
    # a checkpoint older than the build, or made at another time per cycle, is another run's:
    # the run starts afresh (the time is kept beside the run, cycle_time.txt)
    input:
        report=f"{RES}/build_{{case}}/built.json",
    output:
        run=f"{RES}/cycles_{{case}}/run.json",
    params:
        cycle_s=RES_CYCLE_S,
        out=lambda w: f"{RES}/cycles_{w.case}",
    priority: res_priority
    log:
        f"{RES}/cycles_{{case}}.log",
    threads: 1
    resources:
        mem_mb=JOB_MEM_MB["paper"],
        runtime=JOB_MINUTES["paper"]["simulate_case"],
    shell:
        "ck={params.out}/checkpoint.yade.gz; was=$(cat {params.out}/cycle_time.txt 2>/dev/null || cat {RES}/cycle_time.txt"
        " 2>/dev/null || true); if [ -e $ck ] && {{ [ {input.report} -nt $ck ] || [ \"$was\" != {params.cycle_s} ]; }};"
        " then rm -rf {params.out}; fi; mkdir -p {params.out} && echo {params.cycle_s} > {params.out}/cycle_time.txt && "
        "{YADE} -j1 yade_scripts/load_case.py {RES_COMMON} --case {wildcards.case}"
        " --from-built {RES}/build_{wildcards.case}/built.yade.gz"
        " --set dem.steps_per_cycle_source=model_time --set dem.cycle_model_time_s={params.cycle_s}"
        " --set dem.checkpoint_every_cycles=2 --cycles 10 --out {params.out} --resume >> {log} 2>&1"


rule res_cycles_table:
    input:
        runs=expand(f"{RES}/cycles_{{case}}/run.json", case=RES_CASES),
    output:
        table=f"{RES}/cycles_table.csv",
    params:
        runs=" ".join(f"--run {c} {RES}/cycles_{c}" for c in RES_CASES if c != "A"),
    shell:
        "{PYTHON} -m validation.cycles_table --control {RES}/cycles_A {params.runs} --out {output.table}"


rule res_ground_state:
    input:
        states=expand(f"{RES}/state_{{case}}/state.json", case=RES_CASES),
    output:
        table=f"{RES}/ground_state.csv",
    params:
        dirs=" ".join(f"{RES}/state_{c}" for c in RES_CASES),
    shell:
        "{PYTHON} -m analysis.ground_state {params.dirs} --out {output.table}"


rule paper_resolution:
    input:
        rules.res_cycles_table.output.table,
        rules.res_ground_state.output.table,

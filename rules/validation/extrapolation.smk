# The power-law extrapolation to 1500 cycles (docs/validation/cycles.md) checked on runs that
# simulate all 1500 cycles: the scale `long` (the smoke model), each case built once, its own
# search of the model time per cycle (the control's time step is 3x the column cases': the chain
# discs) and its 1500 cycles from that build; validation.extrapolation_check fits the first 10, 20, 50
# and 150 cycles and compares the extrapolated band with the simulated value at 1500. Target
# `validate_extrapolation` (`make validate-extrapolation`), not part of `all`; a model variant's
# settings go to every step (results/<variant>/long/).
#
# Its setting (`--config long_cases="A D"`, the Makefile's LONG_CASES): the cases (A D).
_long_cases = VALIDATION.get("long_cases", "A D")
LONG_CASES = _long_cases.split() if isinstance(_long_cases, str) else [str(c) for c in _long_cases]
LONG = f"{os.path.dirname(RESULTS)}/long"
LONG_SETS = RES_SETS      # the variant's settings (rules/validation/resolution.smk)


def long_case(w):
    """The case's name, checked against the config's cases (a clear error before any run)."""
    if w.case not in STUDY["cases"]:
        raise ValueError(f"validate_extrapolation: long_cases holds {w.case}, not a case of the config "
                         f"({', '.join(sorted(STUDY['cases']))})")
    return []


rule long_packing:
    output:
        packing=f"{LONG}/packing/seed1.txt",
    log:
        f"{LONG}/packing/seed1.log",
    threads: 1
    resources:
        mem_mb=JOB_MEM_MB["long"],
        runtime=JOB_MINUTES["long"]["packing"],
    shell:
        "{YADE} -j1 yade_scripts/packing.py --scale long --seed 1{LONG_SETS} --out {output.packing} > {log} 2>&1"


# The build has a directory of its own: a fresh build clears the run files of its --out
# directory, and must never touch a 1500-cycle run's history and checkpoint.
rule long_build:
    input:
        packing=f"{LONG}/packing/seed1.txt",
        check=long_case,
    output:
        built=f"{LONG}/build/{{case}}/built.yade.gz",
    log:
        f"{LONG}/build/{{case}}/log.txt",
    threads: 1
    resources:
        mem_mb=JOB_MEM_MB["long"],
        runtime=JOB_MINUTES["long"]["build_case"],
    shell:
        "{YADE} -j1 yade_scripts/build_case.py --scale long --case {wildcards.case} --seed 1{LONG_SETS}"
        " --packing {input.packing} --out {LONG}/build/{wildcards.case} > {log} 2>&1"


rule long_steps_per_cycle:
    input:
        built=f"{LONG}/build/{{case}}/built.yade.gz",
    output:
        steps=f"{LONG}/steps_per_cycle_{{case}}.json",
    log:
        f"{LONG}/steps_per_cycle_{{case}}/log.txt",
    threads: 1
    resources:
        mem_mb=JOB_MEM_MB["long"],
        runtime=JOB_MINUTES["long"]["find_steps_per_cycle"],
    shell:
        "{YADE} -j1 yade_scripts/steps_per_cycle.py --scale long --case {wildcards.case} --seed 1{LONG_SETS}"
        " --from-built {input.built} --out {LONG}/steps_per_cycle_{wildcards.case} --resume > {log} 2>&1"
        " && mv {LONG}/steps_per_cycle_{wildcards.case}/steps_per_cycle.json {output.steps}"


rule long_cycles:
    input:
        built=f"{LONG}/build/{{case}}/built.yade.gz",
        steps=f"{LONG}/steps_per_cycle_{{case}}.json",
    output:
        history=f"{LONG}/dem/{{case}}/seed1/run.json",
    log:
        f"{LONG}/dem/{{case}}/seed1/log.txt",
    threads: 1
    resources:
        mem_mb=JOB_MEM_MB["long"],
        runtime=JOB_MINUTES["long"]["simulate_case"],
    shell:
        "{YADE} -j1 yade_scripts/load_case.py --scale long --case {wildcards.case} --seed 1{LONG_SETS}"
        " --from-built {input.built} --steps-file {input.steps} --out {LONG}/dem/{wildcards.case}/seed1 --resume"
        " >> {log} 2>&1"


rule long_extrapolation:
    input:
        run=f"{LONG}/dem/{{case}}/seed1/run.json",
    output:
        check=f"{LONG}/extrapolation_{{case}}.json",
        figure=f"{LONG}/figures/extrapolation_{{case}}.png",
    shell:
        "{PYTHON} -m validation.extrapolation_check --run {LONG}/dem/{wildcards.case}/seed1 --fit-cycles 10 20 50 150"
        " --target 1500 --out {output.check} --figure {output.figure}"


rule validate_extrapolation:
    input:
        expand(f"{LONG}/extrapolation_{{case}}.json", case=LONG_CASES),

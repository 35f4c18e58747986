# §2: the DEM model. The sand packing of each seed is built once, under the sand's calibrated
# contact law, and every case starts from it; each case's model is built and equilibrated once
# (columns inserted, plate placed, zero-load drift checked); the model time of a quasi-static load
# cycle is searched once per scale on the built model of one case; then each built model is
# loaded cycle by cycle at that time, and again at twice it (the rate band).
# YADE runs under Debian's Python through the `yade` launcher, one thread per case (two cases
# side by side at one thread each beat one case on two threads).

YADE = "yade -n -x"


def calibration_case():
    """The case whose steps per cycle are calibrated: the widest, longest column."""
    cols = [(c["column_radius_mm"], c["column_length_mm"], n) for n, c in STUDY["cases"].items()
            if c["column_radius_mm"] is not None]
    return max(cols)[2] if cols else sorted(STUDY["cases"])[0]


rule packing:
    input:
        fingerprint=PACKING_CONFIG,
        # deposited under the sand's calibrated contact law, as the ground is loaded with
        materials=calibration_inputs(materials=("sand",)),
    output:
        packing=f"{RESULTS}/packing/seed{{seed}}.txt",
        stats=f"{RESULTS}/packing/seed{{seed}}.txt.json",
    params:
        # the full DEM config is read, but only what the fingerprint holds matters
        config=DEM_CONFIG,
    # on the longest path (sand calibration, packing, builds, search): ahead of the small jobs
    priority: 20
    log:
        f"{RESULTS}/logs/packing_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/packing_seed{{seed}}.tsv"
    threads: 1
    resources:
        mem_mb=job_mem_mb(),
        runtime=job_minutes("packing"),
    shell:
        # one thread: a seed gives the same particles every time
        "{YADE} -j1 yade_scripts/packing.py --config {params.config} --seed {wildcards.seed}"
        " --materials {RESULTS}/materials --out {output.packing} > {log} 2>&1"


rule build_case:
    input:
        fingerprint=lambda w: BUILD_FINGERPRINT[w.case],
        packing=f"{RESULTS}/packing/seed{{seed}}.txt",
        materials=lambda w: calibration_inputs(w.case),
    output:
        built=f"{RESULTS}/dem/{{case}}/seed{{seed}}/built.yade.gz",
        report=f"{RESULTS}/dem/{{case}}/seed{{seed}}/built.json",
    params:
        # the case's full config is read, but only what the fingerprint holds matters
        config=lambda w: CASE_CONFIG[w.case],
        out=lambda w: f"{RESULTS}/dem/{w.case}/seed{w.seed}",
    # the step calibration waits for its case's model: build that one first
    priority: lambda w: 10 if w.case == calibration_case() else 0
    log:
        f"{RESULTS}/logs/build_{{case}}_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/build_{{case}}_seed{{seed}}.tsv"
    threads: 1
    resources:
        mem_mb=job_mem_mb(),
        runtime=job_minutes("build_case"),
    shell:
        "{YADE} -j1 yade_scripts/build_case.py --config {params.config} --case {wildcards.case}"
        " --seed {wildcards.seed} --packing {input.packing} --materials {RESULTS}/materials"
        " --out {params.out} > {log} 2>&1"


rule find_steps_per_cycle:
    input:
        fingerprint=step_calibration_fingerprint(calibration_case()),
        build_fingerprint=BUILD_FINGERPRINT[calibration_case()],
        built=f"{RESULTS}/dem/{calibration_case()}/seed{STUDY['seeds'][0]}/built.yade.gz",
        materials=calibration_inputs(),
    output:
        steps=f"{RESULTS}/steps_per_cycle.json",
    # every run waits for it: ahead of the remaining builds
    priority: 10
    params:
        config=CASE_CONFIG[calibration_case()],
        case=calibration_case(),
        out=f"{RESULTS}/steps_per_cycle_run",
    log:
        f"{RESULTS}/logs/steps_per_cycle.log",
    benchmark:
        f"{RESULTS}/benchmarks/steps_per_cycle.tsv"
    threads: 1
    resources:
        mem_mb=job_mem_mb(),
        runtime=job_minutes("find_steps_per_cycle"),
    shell:
        # --resume: the candidates an interrupted attempt finished are kept (steps_per_cycle_run/), the one it
        # was running goes on from its last cycle; files of another build or config are not used
        "{YADE} -j1 yade_scripts/steps_per_cycle.py --config {params.config} --case {params.case}"
        " --seed {STUDY[seeds][0]} --from-built {input.built} --materials {RESULTS}/materials"
        " --out {params.out} --resume > {log} 2>&1"
        " && mv {params.out}/steps_per_cycle.json {output.steps}"


def loading_command(extra=""):
    """load_case.py on one built case, resumable: the command of both loading rules (the study's
    rate and the rate band's, which adds ``extra``)."""
    return ("{YADE} -j{threads} yade_scripts/load_case.py --config {input.config} --case {wildcards.case}"
            " --seed {wildcards.seed} --from-built {input.built}{params.steps}" + extra +
            " --materials {RESULTS}/materials --out {params.out} --resume > {log} 2>&1")


rule simulate_case:
    input:
        config=lambda w: CASE_CONFIG[w.case],
        built=f"{RESULTS}/dem/{{case}}/seed{{seed}}/built.yade.gz",
        # continuous cycles: the search's model time per cycle (or the config's, dem.steps_per_cycle_source);
        # staged cycles hold each level to rest
        steps=f"{RESULTS}/steps_per_cycle.json" if CALIBRATED_STEPS else [],
        materials=lambda w: calibration_inputs(w.case),
    output:
        history=f"{RESULTS}/dem/{{case}}/seed{{seed}}/history.csv",
        fine=f"{RESULTS}/dem/{{case}}/seed{{seed}}/fine.csv",
        encasement=f"{RESULTS}/dem/{{case}}/seed{{seed}}/encasement.csv",
        run=f"{RESULTS}/dem/{{case}}/seed{{seed}}/run.json",
    params:
        out=lambda w: f"{RESULTS}/dem/{w.case}/seed{w.seed}",
        # (else the script takes the staged levels, or dem.steps_per_cycle_source: config's count)
        steps=f" --steps-file {RESULTS}/steps_per_cycle.json" if CALIBRATED_STEPS else "",
    log:
        f"{RESULTS}/logs/simulate_{{case}}_seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/simulate_{{case}}_seed{{seed}}.tsv"
    threads: 1
    resources:
        mem_mb=job_mem_mb(),
        runtime=job_minutes("simulate_case"),
    shell:
        # --resume continues from the last checkpoint if an earlier attempt was interrupted
        loading_command()


# The rate band: every case loaded again at twice the model time per cycle (half the rate), from
# the same built model. What the cycles accumulate approaches its slow-loading limit slowly
# (docs/validation/rate.md, "Step count and rate"): the two runs bound how much the rate moves it.
rule simulate_case_at_twice_the_time:
    input:
        config=lambda w: CASE_CONFIG[w.case],
        built=f"{RESULTS}/dem/{{case}}/seed{{seed}}/built.yade.gz",
        steps=f"{RESULTS}/steps_per_cycle.json" if CALIBRATED_STEPS else [],
        materials=lambda w: calibration_inputs(w.case),
    output:
        history=f"{RESULTS}/dem/{{case}}/seed{{seed}}/{RATE_BAND_DIR}/history.csv",
        run=f"{RESULTS}/dem/{{case}}/seed{{seed}}/{RATE_BAND_DIR}/run.json",
    params:
        out=lambda w: f"{RESULTS}/dem/{w.case}/seed{w.seed}/{RATE_BAND_DIR}",
        steps=f" --steps-file {RESULTS}/steps_per_cycle.json" if CALIBRATED_STEPS else "",
    # after the runs at the study's own rate: the tables need those first
    priority: -5
    log:
        f"{RESULTS}/logs/simulate_{{case}}_seed{{seed}}_{RATE_BAND_DIR}.log",
    benchmark:
        f"{RESULTS}/benchmarks/simulate_{{case}}_seed{{seed}}_{RATE_BAND_DIR}.tsv"
    threads: 1
    resources:
        mem_mb=job_mem_mb(),
        runtime=2 * job_minutes("simulate_case"),
    shell:
        loading_command(" --cycle-time-factor 2")

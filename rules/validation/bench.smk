# The DEM's cost on one scene (docs/performance.md): case D built from seed 1's packing, then
# yade_scripts/bench_dem.py (the naive against the tuned engines, the full recorders, the projected
# 1500 cycles; target `bench_dem`, `make bench-dem`) and the search of the model time per cycle on
# the same build (one cycle per candidate, hours on one core at the paper scale; target
# `bench_steps`, `make bench-steps`). Neither is part of `all`; the packing and the build are their
# own steps, since at the paper scale they take hours.
#
# Its settings (`--config bench_KEY=VALUE`, the Makefile's BENCH_KEY):
#   bench_scale      the scene's scale (paper)
#   bench_materials  the micro-parameters (the scale's calibration where there is one, else the
#                    quick study's)
#   bench_build_threads  threads of the build (1; the benchmark itself runs one thread)
#   bench_threads_steps  steps of each run of `bench_threads` (1500; three runs a thread count)
BENCH_SCALE = str(VALIDATION.get("bench_scale", "paper"))
BENCH = f"results/{BENCH_SCALE}"
BENCH_BUILD_THREADS = int(VALIDATION.get("bench_build_threads", 1))


def bench_materials():
    """The scene's calibration directory: the one named, the scale's own, else the quick study's."""
    named = VALIDATION.get("bench_materials")
    options = [str(named)] if named else [f"{BENCH}/materials", "results/quick/materials"]
    for d in options:
        if os.path.exists(f"{d}/sand.json") and os.path.exists(f"{d}/aggregate.json"):
            return d
    raise ValueError(f"bench: bench_materials = {' or '.join(options)} holds no sand.json and aggregate.json "
                     "(run make study, or set BENCH_MATERIALS=DIR)")


# at the study's own scale the scene is the study's packing and build (rules/simulate.smk)
if BENCH != RESULTS:
  rule bench_packing:
      input:
          materials=lambda w: f"{bench_materials()}/sand.json",
      output:
          packing=f"{BENCH}/packing/seed1.txt",
      params:
          materials=lambda w: bench_materials(),
      log:
          f"{BENCH}/logs/packing_seed1.log",
      threads: 1
      resources:
          mem_mb=JOB_MEM_MB.get(BENCH_SCALE, JOB_MEM_MB["paper"]),
          runtime=JOB_MINUTES.get(BENCH_SCALE, JOB_MINUTES["paper"])["packing"],
      shell:
          "{YADE} -j1 yade_scripts/packing.py --scale {BENCH_SCALE} --seed 1 --materials {params.materials}"
          " --out {output.packing} > {log} 2>&1"


  rule bench_build:
      input:
          packing=f"{BENCH}/packing/seed1.txt",
      output:
          built=f"{BENCH}/dem/D/seed1/built.yade.gz",
      params:
          materials=lambda w: bench_materials(),
      log:
          f"{BENCH}/logs/build_D_seed1.log",
      threads: BENCH_BUILD_THREADS
      resources:
          mem_mb=JOB_MEM_MB.get(BENCH_SCALE, JOB_MEM_MB["paper"]),
          runtime=JOB_MINUTES.get(BENCH_SCALE, JOB_MINUTES["paper"])["build_case"],
      shell:
          "{YADE} -j{threads} yade_scripts/build_case.py --scale {BENCH_SCALE} --case D --seed 1 --packing {input.packing}"
          " --materials {params.materials} --out {BENCH}/dem/D/seed1 > {log} 2>&1"


rule bench_dem:
    input:
        built=f"{BENCH}/dem/D/seed1/built.yade.gz",
    output:
        report=f"results/bench_dem_{BENCH_SCALE}.json",
    params:
        materials=lambda w: bench_materials(),
    log:
        f"{BENCH}/logs/bench_dem.log",
    threads: 1
    shell:
        "set -o pipefail; {YADE} -j1 yade_scripts/bench_dem.py --scale {BENCH_SCALE} --materials {params.materials}"
        " --from-built {input.built} --out {output.report} 2>&1 | tee {log}"


if BENCH != RESULTS:
  rule bench_steps:
      input:
          built=f"{BENCH}/dem/D/seed1/built.yade.gz",
      output:
          steps=f"{BENCH}/steps_per_cycle.json",
      params:
          materials=lambda w: bench_materials(),
      log:
          f"{BENCH}/logs/steps_per_cycle.log",
      threads: 1
      shell:
          "{YADE} -j1 yade_scripts/steps_per_cycle.py --scale {BENCH_SCALE} --case D --seed 1 --from-built {input.built}"
          " --materials {params.materials} --out {BENCH}/steps_per_cycle_run --resume > {log} 2>&1"
          " && mv {BENCH}/steps_per_cycle_run/steps_per_cycle.json {output.steps}"
else:
  rule bench_steps:
      input:
          f"{RESULTS}/steps_per_cycle.json",


# YADE's OpenMP speed-up (target `bench_threads`, `make bench-threads`): the loading's step rate of
# case D at one and at two threads, on the study's quick build and on the paper-resolution study's
# build (rules/validation/resolution.smk: made there if missing, hours), one after the other in one
# job that holds both cores, so that no other job shares them; then the four side by side with the
# parallel fraction they imply and its projection to more cores (validation/bench_threads.py).
BENCH_THREADS = (1, 2)
BENCH_THREADS_STEPS = int(VALIDATION.get("bench_threads_steps", 1500))
if BENCH_THREADS_STEPS < 1:
    raise ValueError(f"bench_threads_steps = {BENCH_THREADS_STEPS} must be at least 1")


rule bench_threads:
    input:
        quick=f"{RESULTS}/dem/D/seed1/built.yade.gz",
        paper_report=f"{RES}/build_D/built.json",   # (res_build's output; the scene beside it)
        quick_config=lambda w: CASE_CONFIG["D"],
    output:
        report=f"{os.path.dirname(RESULTS)}/bench_threads.json",
        table=f"{os.path.dirname(RESULTS)}/bench_threads.md",
    params:
        work=f"{os.path.dirname(RESULTS)}/bench_threads",
        paper=f"{RES}/build_D/built.yade.gz",
        threads=" ".join(str(t) for t in BENCH_THREADS),
    log:
        f"{os.path.dirname(RESULTS)}/logs/bench_threads.log",
    threads: max(BENCH_THREADS)
    shell:
        "mkdir -p {params.work} && : > {log} && for t in {params.threads}; do"
        " {YADE} -j$t yade_scripts/bench_threads.py --config {input.quick_config} --from-built {input.quick}"
        " --materials {RESULTS}/materials --steps {BENCH_THREADS_STEPS}"
        " --out {params.work}/quick_j$t.json >> {log} 2>&1 &&"
        " {YADE} -j$t yade_scripts/bench_threads.py --scale {RES_SCALE} --from-built {params.paper}"
        " --materials {RES_MATERIALS}{RES_SETS} --steps {BENCH_THREADS_STEPS}"
        " --out {params.work}/{RES_SCALE}_j$t.json >> {log} 2>&1; done"
        " && {PYTHON} -m validation.bench_threads {params.work}/*.json --out-json {output.report}"
        " --out-md {output.table} >> {log} 2>&1"

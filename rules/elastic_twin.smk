# The elastic twin of the DEM model (continuum.elastic_twin.py): the same box, plate, cushion and
# columns as a plane-strain linear-elastic finite-element model (scikit-fem, Q1), per case the
# plate settlement under the peak load and the stress concentration ratio n in the DEM's
# footprints. About half a minute on one core (6 cases at h = 2.5 mm, 0.6 GB); it needs no DEM run.

# what the twin reads: every DEM section (the box, the plate, the materials' macro moduli, the
# columns, the cases, dem.stress_band_mm, the encasement disc radius of n's footprints), with
# the seeds cut to the first (the twin has none), so that adding a seed leaves it alone
ELASTIC_TWIN_CONFIG = write_if_changed(f"{RESULTS}/config/elastic_twin.json",
                                       stage_config(exclude=THEORY_SECTIONS, per_seed=True))


rule elastic_twin:
    input:
        config=ELASTIC_TWIN_CONFIG,
    output:
        csv=f"{RESULTS}/elastic_twin.csv",
    params:
        h_mm=2.5,
    log:
        f"{RESULTS}/logs/elastic_twin.log",
    benchmark:
        f"{RESULTS}/benchmarks/elastic_twin.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    shell:
        "{PYTHON} -m continuum.elastic_twin --config {input.config} --scale {SCALE} --out {output.csv}"
        " --h-mm {params.h_mm} > {log} 2>&1"

# §5.3: Table 2 and Table 3 (the theory of §3-4 applied to each case with the DEM's r_e and n),
# the figures, and the HTML report (`snakemake --report`, the last step of `make study`).


def summaries():
    return expand(f"{RESULTS}/analysis/{{case}}/seed{{seed}}/summary.json", case=sorted(STUDY["cases"]),
                  seed=STUDY["seeds"])


rule tables:
    input:
        config=THEORY_CONFIG,
        summaries=summaries(),
        # measured macro values, when the theory is told to use them
        materials=[f"{RESULTS}/materials/{m}.json" for m in GRANULAR_MATERIALS]
        if STUDY["theory"]["material_properties"] == "calibrated" else [],
    output:
        table2=report(f"{RESULTS}/table2.csv", caption="../report/table2.rst", category="Tables"),
        table3=report(f"{RESULTS}/table3.csv", caption="../report/table3.rst", category="Tables"),
        table2_md=f"{RESULTS}/table2.md",
        table3_md=f"{RESULTS}/table3.md",
        cases=f"{RESULTS}/cases.csv",
        theory=f"{RESULTS}/theory.json",
    log:
        f"{RESULTS}/logs/tables.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=20,
    shell:
        "{PYTHON} -m analysis.tables --config {input.config} --summaries {input.summaries}"
        " --materials {RESULTS}/materials --out-dir {RESULTS} > {log} 2>&1"


rule paper_trends:
    input:
        cases=f"{RESULTS}/cases.csv",
    output:
        csv=report(f"{RESULTS}/trends.csv", caption="../report/trends.rst", category="Tables"),
        md=f"{RESULTS}/trends.md",
    log:
        f"{RESULTS}/logs/trends.log",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    shell:
        "{PYTHON} -m analysis.trends {input.cases} --csv {output.csv} --md {output.md} > {log} 2>&1"


FIRST_SEED = STUDY["seeds"][0]
COLUMN_CASES = [c for c in sorted(STUDY["cases"]) if STUDY["cases"][c]["column_radius_mm"] is not None]


rule figures:
    input:
        config=DEM_CONFIG,
        table3=f"{RESULTS}/table3.csv",
        runs=expand(f"{RESULTS}/dem/{{case}}/seed{FIRST_SEED}/run.json", case=sorted(STUDY["cases"])),
        bulges=expand(f"{RESULTS}/analysis/{{case}}/seed{FIRST_SEED}/bulge.csv", case=COLUMN_CASES),
        # the rate band's runs, drawn beside the runs
        slower=expand(f"{RESULTS}/dem/{{case}}/seed{FIRST_SEED}/{RATE_BAND_DIR}/run.json", case=RATE_BAND_CASES),
    output:
        fig6=report(f"{RESULTS}/figures/fig6_bulge.png", caption="../report/fig6.rst", category="Figures"),
        fig7=report(f"{RESULTS}/figures/fig7_settlement.png", caption="../report/fig7.rst", category="Figures"),
        fig8=report(f"{RESULTS}/figures/fig8_settlement_vs_geometry.png", caption="../report/fig8.rst",
                    category="Figures"),
        ratio=report(f"{RESULTS}/figures/stress_ratio.png", caption="../report/stress_ratio.rst", category="Figures"),
    params:
        runs=" ".join(f"{c}={RESULTS}/dem/{c}/seed{FIRST_SEED}" for c in sorted(STUDY["cases"])),
        bulges=" ".join(f"{c}={RESULTS}/analysis/{c}/seed{FIRST_SEED}/bulge.csv" for c in COLUMN_CASES),
    log:
        f"{RESULTS}/logs/figures.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=20,
    shell:
        "{PYTHON} -m analysis.figures --config {input.config} --table3 {input.table3} --runs {params.runs}"
        " --bulges {params.bulges} --out-dir {RESULTS}/figures > {log} 2>&1"

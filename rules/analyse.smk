# §5: from particle data to engineering quantities, per case and seed: the bulge profile of the
# encasement (Fig 6), Brauns' l0 and the equivalent radius r_e (Eqs 2-4), the limit stress
# concentration ratio (Table 2) and the settlement after the last cycle.


rule case_summary:
    input:
        # the case's own DEM config: another case or another seed leaves this summary alone
        config=lambda w: CASE_CONFIG[w.case],
        run=f"{RESULTS}/dem/{{case}}/seed{{seed}}/run.json",
        history=f"{RESULTS}/dem/{{case}}/seed{{seed}}/history.csv",
        encasement=f"{RESULTS}/dem/{{case}}/seed{{seed}}/encasement.csv",
        # the rate band: the same case at twice the model time per cycle
        twice_the_time=lambda w: f"{RESULTS}/dem/{w.case}/seed{w.seed}/{RATE_BAND_DIR}/run.json"
                                 if w.case in RATE_BAND_CASES else [],
    output:
        bulge=f"{RESULTS}/analysis/{{case}}/seed{{seed}}/bulge.csv",
        summary=f"{RESULTS}/analysis/{{case}}/seed{{seed}}/summary.json",
    params:
        run_dir=lambda w: f"{RESULTS}/dem/{w.case}/seed{w.seed}",
        band=lambda w: f" --twice-the-time {RESULTS}/dem/{w.case}/seed{w.seed}/{RATE_BAND_DIR}"
                       if w.case in RATE_BAND_CASES else "",
    log:
        f"{RESULTS}/logs/case_summary_{{case}}_seed{{seed}}.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    shell:
        "{PYTHON} -m analysis.case_summary --config {input.config} --case {wildcards.case} --run {params.run_dir}"
        "{params.band} --bulge {output.bulge} --summary {output.summary} > {log} 2>&1"

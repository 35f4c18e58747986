# §3-4: the analytical settlement model, recomputed from the paper's own published inputs
# (r, r_e, l of Table 3; n of Table 2), both by the closed forms and numerically.


rule theory_paper_table3:
    input:
        config=THEORY_CONFIG,
    output:
        csv="results/theory/paper_table3.csv",
        json="results/theory/paper_table3.json",
    log:
        "results/logs/theory_paper_table3.log",
    threads: 1
    resources:
        mem_mb=500,
        runtime=10,
    shell:
        "{PYTHON} -m theory paper --config {input.config} --out results/theory > {log} 2>&1"

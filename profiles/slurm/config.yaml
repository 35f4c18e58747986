# Snakemake's SLURM executor (optional: `.venv/bin/pip install snakemake-executor-plugin-slurm`).
#   .venv/bin/snakemake --profile profiles/slurm --config scale=paper
# Each rule declares threads, mem_mb and runtime (minutes); these are the cluster-wide defaults.
executor: slurm
jobs: 100
latency-wait: 60
rerun-incomplete: true
printshellcmds: true
default-resources:
  slurm_partition: ""      # set your partition here or with --default-resources slurm_partition=...
  mem_mb: 4000
  runtime: 60
set-resources:
  simulate_case:
    runtime: 5760          # a paper-scale case: several days at ~50 steps/s (see make bench-dem)
    mem_mb: 4000
  build_case:
    runtime: 1440          # a paper-scale build: settles of up to 8 x 4000 steps and the zero-load drift check
    mem_mb: 4000
  find_steps_per_cycle:
    runtime: 1440          # a few cycles at each candidate, from the built model
  calibrate_material:
    runtime: 720

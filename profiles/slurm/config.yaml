# Snakemake's SLURM executor (`.venv/bin/pip install -r requirements-slurm.txt`).
#   .venv/bin/snakemake --profile profiles/slurm --config scale=paper
# The knobs a cluster needs, each also a command-line option:
#   slurm_partition          the partition (below, or --default-resources slurm_partition=NAME)
#   slurm_account            the account to charge (--default-resources slurm_account=NAME); on a
#                            cluster without accounting, `slurm-no-account: true` instead
#   slurm-status-command     how finished jobs are seen: sacct (needs the accounting database) or
#                            squeue (needs MinJobAge in slurm.conf longer than the status interval)
#   slurm-requeue            let SLURM requeue a preempted or failed job; a DEM job resumes from its
#                            checkpoint (every dem.checkpoint_every_cycles) when it runs again
# Each rule's runtime (minutes) comes from the study's own benchmarks at each scale
# (rules/common.smk JOB_MINUTES), and its memory likewise (JOB_MEM_MB: the quick jobs peak at 0.28 GB).
# `make test-slurm` runs the smoke study through this profile on a one-node SLURM and checks its
# tables against a local run (tests/slurm/slurm_check.py: no accounting, squeue, no account).
executor: slurm
jobs: 100
latency-wait: 60
rerun-incomplete: true
printshellcmds: true
default-resources:
  slurm_partition: ""      # your partition, or --default-resources slurm_partition=...
  mem_mb: 4000
  runtime: 60
# slurm-no-account: true
# slurm-status-command: squeue
# slurm-requeue: true

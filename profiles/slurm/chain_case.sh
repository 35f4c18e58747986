#!/bin/bash
# One case's loading on SLURM for longer than the wall-time limit (the paper's 1500 cycles): a chain
# of jobs, each continuing from the last checkpoint of the one before.
#
#   sbatch --time=24:00:00 --cpus-per-task=2 [--partition=P] [--account=A] profiles/slurm/chain_case.sh \
#       --scale paper --case D --seed 1 --from-built results/paper/dem/D/seed1/built.yade.gz \
#       --materials results/paper/materials --out results/paper/dem/D/seed1 [load_case.py options]
#
# Each job of the chain, before it starts the DEM:
# 1. if it is not the first, reads how the job before it ended: only one stopped by its wall time
#    (TIMEOUT), its node (NODE_FAIL) or a preemption (PREEMPTED) is continued; any other end (a bad
#    option, a crash) stops the chain here, with the state named, so that an error is not repeated
#    job after job;
# 2. submits its successor with the same options, to start only if this job does not end well
#    (--dependency=afternotok); when this job completes, the successor's dependency can never be
#    met and SLURM removes it (--kill-on-invalid-dep=yes);
# 3. runs load_case.py with --resume: it continues from the last checkpoint in --out (one every
#    dem.checkpoint_every_cycles) and writes run.json only when the last cycle is done. A job after
#    the first whose --out holds run.json and no checkpoint does nothing: the run before it completed
#    and was stopped on its way out (SLURM checks the limit every few tens of seconds).
# The job's threads are its --cpus-per-task (YADE's OpenMP threads); GESC_CHAIN_MAX_LINKS (40) bounds
# the chain's length. Every job appends to the first job's output file.
# `make test-slurm CHAIN=1` runs a chain on the smoke scale with a one-minute limit and checks that
# its history is the uninterrupted run's.
set -euo pipefail

link=${GESC_CHAIN_LINK:-1}
max_links=${GESC_CHAIN_MAX_LINKS:-40}
job=${SLURM_JOB_ID:?chain_case.sh runs as a SLURM batch job: sbatch [options] profiles/slurm/chain_case.sh ARGS}
cd "${SLURM_SUBMIT_DIR:-.}"

field() {   # one field of `scontrol show job` (KEY=VALUE, one line)
    scontrol show job "$1" -o 2>/dev/null | tr ' ' '\n' | sed -n "s/^$2=//p" | head -1
}

echo "chain: link $link of at most $max_links, SLURM job $job, $(date -u +%FT%TZ), on $(hostname)"
if [ -n "${GESC_CHAIN_PREVIOUS:-}" ]; then
    state=$(field "$GESC_CHAIN_PREVIOUS" JobState)
    case "$state" in
        TIMEOUT|NODE_FAIL|PREEMPTED) echo "chain: job $GESC_CHAIN_PREVIOUS ended $state: continuing from its last checkpoint" ;;
        "") echo "chain: job $GESC_CHAIN_PREVIOUS is no longer known to SLURM: continuing from the last checkpoint" ;;
        *) echo "chain: job $GESC_CHAIN_PREVIOUS ended $state, not at its wall time: the chain stops here" >&2
           exit 1 ;;
    esac
fi

out=""
previous_arg=""
for arg in "$@"; do
    [ "$previous_arg" = "--out" ] && out=$arg
    case "$arg" in --out=*) out=${arg#--out=} ;; esac
    previous_arg=$arg
done
if [ "$link" -gt 1 ] && [ -n "$out" ] && [ -f "$out/run.json" ] && [ ! -f "$out/checkpoint.yade.gz" ]; then
    echo "chain: $out/run.json is there and no checkpoint: the run completed; nothing to do"
    exit 0
fi

if [ "$link" -lt "$max_links" ]; then
    script=$(field "$job" Command)
    limit=$(squeue -h -j "$job" -o %l)
    output=$(field "$job" StdOut)
    opts=(--parsable --dependency="afternotok:$job" --kill-on-invalid-dep=yes --time="$limit"
          --job-name="${SLURM_JOB_NAME:-gesc-chain}" --cpus-per-task="${SLURM_CPUS_PER_TASK:-1}"
          --open-mode=append --output="$output"
          --export="ALL,GESC_CHAIN_LINK=$((link + 1)),GESC_CHAIN_PREVIOUS=$job")
    [ -n "${SLURM_JOB_PARTITION:-}" ] && opts+=(--partition="$SLURM_JOB_PARTITION")
    [ -n "${SLURM_JOB_ACCOUNT:-}" ] && opts+=(--account="$SLURM_JOB_ACCOUNT")
    next=$(sbatch "${opts[@]}" "$script" "$@")
    echo "chain: successor $next submitted (runs if job $job does not complete)"
else
    echo "chain: link $max_links is the last (GESC_CHAIN_MAX_LINKS); no successor"
fi

exec yade -n -x -j"${SLURM_CPUS_PER_TASK:-1}" yade_scripts/load_case.py "$@" --resume

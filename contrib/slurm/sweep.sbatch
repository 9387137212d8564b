#!/bin/bash
# One shard of an `ebt sweep` per array task: shard I of N from Slurm's array
# variables (`--shard auto`), written to OUTDIR/part-I.json, which is also its
# checkpoint (resubmit the task with `--resume` to finish an interrupted shard).
#
#   jid=$(sbatch --parsable --array=0-7 contrib/slurm/sweep.sbatch OUTDIR SWEEP_ARGS...)
#   (any one range works: --array=1-9:2 runs shards 0 to 4 of 5)
#   sbatch --dependency=afterok:$jid contrib/slurm/merge.sbatch OUTDIR
#
# SWEEP_ARGS are `ebt sweep`'s: FILE --world WORLD --vary KEY=A..B --bins EDGES ...
# EBT names the binary (default: `ebt` on the PATH).
#SBATCH --job-name=ebt-sweep
#SBATCH --cpus-per-task=1
#SBATCH --output=ebt-sweep-%A_%a.out
set -euo pipefail
out=$1
shift
exec "${EBT:-ebt}" sweep "$@" --jobs "${SLURM_CPUS_PER_TASK:-1}" --shard auto \
    -o "$out/part-${SLURM_ARRAY_TASK_ID}.json"

#!/bin/bash
# The merge job after an array of `sweep.sbatch` shards (`--dependency=afterok:JOBID`):
# OUTDIR/merged.json is byte for byte the result of the sweep run in one process.
#SBATCH --job-name=ebt-merge
#SBATCH --output=ebt-merge-%j.out
set -euo pipefail
out=$1
exec "${EBT:-ebt}" merge "$out"/part-*.json -o "$out/merged.json"

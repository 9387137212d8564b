#!/bin/bash
# End to end on a real scheduler: a sweep as a 4-task Slurm array plus the merge
# job, against the same sweep in one process. Run by .ci/run after the test suite
# (it needs root, Debian's slurm packages, and target/debug/ebt).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
ebt=${EBT:-$root/target/debug/ebt}
work=$(mktemp -d)
cluster="$work/cluster"
"$root/contrib/slurm/one-node-cluster.sh" start "$cluster"
trap '"$root/contrib/slurm/one-node-cluster.sh" stop "$cluster"; rm -rf "$work"' EXIT
export SLURM_CONF="$cluster/slurm.conf"
args=(skills/insert.skill --world worlds/block.yaml --runtime free
    --vary block.error.position.x=0..8mm --bins 0,1mm,3mm,8mm --trials 6 --max-time 4 --seed 9)
cd "$root"
"$ebt" sweep "${args[@]}" --format json > "$work/whole.json"
mkdir -p "$work/parts"
jid=$(EBT="$ebt" sbatch --parsable --chdir="$root" --output="$work/sweep-%a.out" \
    --array=0-3 contrib/slurm/sweep.sbatch "$work/parts" "${args[@]}")
mid=$(EBT="$ebt" sbatch --parsable --chdir="$root" --output="$work/merge.out" \
    --dependency=afterok:"$jid" contrib/slurm/merge.sbatch "$work/parts")
deadline=$((SECONDS + 120))
while [ $SECONDS -lt $deadline ]; do
    if [ -s "$work/parts/merged.json" ] && ! timeout 5 squeue -h -j "$mid" 2> /dev/null | grep -q .; then
        break
    fi
    sleep 1
done
if ! cmp "$work/whole.json" "$work/parts/merged.json"; then
    echo "the Slurm-merged sweep differs from the one-process sweep" >&2
    tail -n 20 "$work"/*.out "$cluster"/slurmctld.log >&2 || true
    exit 1
fi
echo "slurm: 4 array tasks + merge job = the one-process sweep, byte for byte"

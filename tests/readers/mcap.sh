#!/usr/bin/env bash
# The MCAP trace read back by a reader nobody here wrote: the PyPI `mcap` and
# `mcap-protobuf-support` packages, in a virtual environment this script makes
# (and keeps, under target/, for the next run). It checks the schemas, the
# message counts against the ticks, and the decoded poses, wrenches, twists and
# node statuses against the CSV and JSON-lines traces of the same run.
# usage: tests/readers/mcap.sh [EBT]   (default target/debug/ebt)
set -euo pipefail
cd "$(dirname "$0")/../.."
ebt=${1:-target/debug/ebt}
venv=target/readers-venv
if ! "$venv/bin/python" -c "import mcap, mcap_protobuf" 2> /dev/null; then
    python3 -m venv "$venv"
    "$venv/bin/pip" install -q "mcap==1.6.*" "mcap-protobuf-support==0.6.*"
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# Experiment C through a rod strike: Shake's excitation, CheckCollision's retreat,
# skipped skills with false conditions, a dynamic rod.
for ext in csv jsonl mcap; do
    "$ebt" run skills/insert_c.skill --world worlds/piston.yaml --set misalignment=3mm \
        --set big_end.size.x=74mm --seed 1 --trace "$out/run.$ext" > /dev/null
done
"$venv/bin/python" tests/readers/check_mcap.py "$out/run.mcap" "$out/run.csv" "$out/run.jsonl"

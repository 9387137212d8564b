#!/usr/bin/env bash
# The ROS 2 runtime's benchmark (not a timed test): tick-to-publish latency and
# late targets at 20 Hz, 100 Hz and 1 kHz, each over a 60 s run against the
# Cyclone DDS peer on loopback. Prints one Markdown row per rate
# (docs/performance.md, "ROS 2 runtime").
# usage: tests/ros2/latency.sh [EBT] [SECONDS]   (default target/release/ebt, 60)
set -euo pipefail
cd "$(dirname "$0")/../.."
ebt=${1:-$PWD/target/release/ebt}
secs=${2:-60}
venv=target/ros2-venv
if ! "$venv/bin/python" -c "import cyclonedds" 2> /dev/null; then
    python3 -m venv "$venv"
    "$venv/bin/pip" install -q "cyclonedds==11.0.*" "pytest==8.*"
fi
out=$(mktemp -d)
trap 'kill $(jobs -p) 2> /dev/null || true; rm -rf "$out"' EXIT
echo "| rate | targets | late | median | p99 |"
echo "|---|---|---|---|---|"
for rate in 20Hz 100Hz 1kHz; do
    (cd tests/ros2 && exec "../../$venv/bin/python" peer.py --domain 60 --start 0.5,0,0.5 \
        --duration $((secs + 30)) --record "$out/peer.jsonl") &
    peer=$!
    until grep -q ready "$out/peer.jsonl" 2> /dev/null; do sleep 0.1; done
    sleep 0.5
    # The approach descends through free space for the whole run: no wall, no push.
    "$ebt" run tests/ros2/retreat.skill --world tests/ros2/wall.yaml --runtime ros2 --rmw cyclonedds \
        --domain-id 60 --rate "$rate" --max-time "${secs}s" --format json > "$out/run.json" || true
    kill "$peer"; wait "$peer" 2> /dev/null || true
    python3 - "$rate" "$out/run.json" <<'PY'
import json, sys
t = json.load(open(sys.argv[2]))["targets"]
print(f"| {sys.argv[1]} | {t['published']} | {t['late']} | {t['median_us']:.0f} us | {t['p99_us']:.0f} us |")
PY
done

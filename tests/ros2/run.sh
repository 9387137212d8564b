#!/usr/bin/env bash
# `ebt run --runtime ros2` against a peer nobody here wrote the wire format of:
# Cyclone DDS's Python binding (PyPI `cyclonedds`) plays a compliant robot
# (tests/ros2/peer.py) on loopback; pytest runs the binary against it. The
# virtual environment is made under target/ and kept for the next run. A peer
# that cannot start fails the tests; nothing is skipped.
# usage: tests/ros2/run.sh [EBT]   (default target/debug/ebt)
set -euo pipefail
cd "$(dirname "$0")/../.."
export EBT=${1:-$PWD/target/debug/ebt}
venv=target/ros2-venv
if ! "$venv/bin/python" -c "import cyclonedds, pytest" 2> /dev/null; then
    python3 -m venv "$venv"
    "$venv/bin/pip" install -q "cyclonedds==11.0.*" "pytest==8.*"
fi
"$venv/bin/python" -m pytest -q tests/ros2

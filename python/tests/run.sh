#!/usr/bin/env bash
# The Python package built and tested: a virtual environment under target/ (kept
# for the next run), the extension built in place by maturin from the workspace's
# Cargo.lock, then pytest over python/tests (the bindings against the `ebt`
# binary, the docs' ```python examples, the notebook executed with nbclient).
# usage: python/tests/run.sh [EBT]   (default target/debug/ebt; pytest's own flags after --)
set -euo pipefail
cd "$(dirname "$0")/../.."
export EBT_BIN=${1:-target/debug/ebt}
shift || true
[ "${1:-}" = "--" ] && shift
[ -x "$EBT_BIN" ] || { echo "python/tests/run.sh: no ebt binary at $EBT_BIN (cargo build --locked)" >&2; exit 1; }
venv=target/python-venv
if ! "$venv/bin/python" -c "import maturin, numpy, pandas, pyarrow, pytest, nbclient, ipykernel, matplotlib, tqdm, mypy" 2> /dev/null; then
    python3 -m venv "$venv"
    "$venv/bin/pip" install -q -r python/tests/requirements.txt
fi
# The notebook's kernel is this environment's Python.
"$venv/bin/python" -m ipykernel install --sys-prefix --name python3 > /dev/null
(. "$venv/bin/activate" && maturin develop --locked -q -m python/Cargo.toml)
"$venv/bin/python" -m pytest -q python/tests "$@"

#!/usr/bin/env bash
# `ebt lsp` in a real editor's client: headless Neovim (Debian's package) opens
# a broken skill file; its built-in LSP client must receive the checker's
# diagnostic at the line and column `ebt check` reports, and a hover.
set -euo pipefail
cd "$(dirname "$0")/../.."

if ! command -v nvim > /dev/null; then
    apt-get install -y -q neovim > /dev/null \
        || { apt-get update -q > /dev/null && apt-get install -y -q neovim > /dev/null; }
fi
cargo build --locked -q
export EBT_BIN="$PWD/target/debug/ebt"
export EBT_NVIM_OUT
EBT_NVIM_OUT="$(mktemp)"
trap 'rm -f "$EBT_NVIM_OUT"' EXIT

# The corpus file `ebt check` reports at 3:16 (1-based): `algn` in `children { algn }`.
file=tests/integration/corpus/unknown_child.skill
checked=$("$EBT_BIN" check "$file" 2>&1 || true)
grep -q "unknown_child.skill:3:16" <<< "$checked" \
    || { echo "nvim.sh: ebt check no longer reports 3:16 for $file" >&2; exit 1; }
# Hover on `children`' neighbour: the processor name on line 2 (0-based 1).
line=$(grep -n "processor:" "$file" | head -1 | cut -d: -f1)
col=$(( $(sed -n "${line}p" "$file" | grep -bo "processor: " | head -1 | cut -d: -f1) + 11 ))
export EBT_HOVER_LINE=$((line - 1)) EBT_HOVER_COL=$col

timeout 60 nvim --headless --clean -n -c "luafile tests/readers/nvim_lsp.lua" "$file"
cat "$EBT_NVIM_OUT"
grep -q "^diagnostic 2:15 ebt::unknown-child no skill or primitive is called \`algn\`" "$EBT_NVIM_OUT" \
    || { echo "nvim.sh: Neovim did not receive the diagnostic at 2:15 (0-based)" >&2; exit 1; }
grep -q "^hover " "$EBT_NVIM_OUT" \
    || { echo "nvim.sh: Neovim received no hover" >&2; exit 1; }
echo "nvim.sh: ok"

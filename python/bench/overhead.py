"""What the Python binding costs a run: `ebt.run` in-process against `ebt run` as
a process, the same trial, interleaved, medians (docs/performance.md).

usage: python python/bench/overhead.py EBT_BINARY [REPEATS]
Build both in release first: `cargo build --release --locked` and
`pip install ./python` (or `maturin develop --release -m python/Cargo.toml`).
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import time

import ebt

TRIALS = {
    # The README's run: 6.75 s simulated, 136 ticks.
    "readme": ("skills/insert_c.skill", {"misalignment": "1.5mm"}, 2, None),
    # B circling the deck under Shake: contact physics all the way to the limit.
    "circling": ("skills/insert_b.skill", {"misalignment": "6mm"}, 1, 10.0),
}


def cli_seconds(binary: str, skill: str, sets: dict, seed: int, max_time: float | None) -> float:
    args = [binary, "run", skill, "--world", "worlds/piston.yaml", "--seed", str(seed)]
    for k, v in sets.items():
        args += ["--set", f"{k}={v}"]
    if max_time is not None:
        args += ["--max-time", str(max_time)]
    started = time.perf_counter()
    subprocess.run(args, stdout=subprocess.DEVNULL, check=False)
    return time.perf_counter() - started


def py_seconds(skill: str, sets: dict, seed: int, max_time: float | None) -> float:
    started = time.perf_counter()
    ebt.run(skill, "worlds/piston.yaml", set=sets, seed=seed, max_time=max_time)
    return time.perf_counter() - started


def main() -> None:
    binary = sys.argv[1]
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 15
    print(f"{'trial':10} {'cli median (s)':>15} {'python median (s)':>18} {'python/cli':>11}  spread (min-max)")
    for name, (skill, sets, seed, max_time) in TRIALS.items():
        py_seconds(skill, sets, seed, max_time)  # warm: the files in the page cache
        cli, py = [], []
        for _ in range(repeats):
            cli.append(cli_seconds(binary, skill, sets, seed, max_time))
            py.append(py_seconds(skill, sets, seed, max_time))
        c, p = statistics.median(cli), statistics.median(py)
        print(f"{name:10} {c:15.4f} {p:18.4f} {p / c:11.3f}  cli {min(cli):.4f}-{max(cli):.4f}, python {min(py):.4f}-{max(py):.4f}")


if __name__ == "__main__":
    main()

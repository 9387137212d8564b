"""Shared fixtures: the repository, the `ebt` binary the bindings are compared with."""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def binary() -> Path:
    """The `ebt` binary (EBT_BIN, else the debug build `cargo test` leaves): a test
    that compares with the CLI fails loudly when it is missing, never skips."""
    path = Path(os.environ.get("EBT_BIN", ROOT / "target" / "debug" / "ebt"))
    if not path.is_file():
        raise RuntimeError(f"no ebt binary at {path}: build it (cargo build --locked) or set EBT_BIN")
    return path


@pytest.fixture
def cli():
    """Runs `ebt ARGS...` in the repository; returns (exit code, stdout, stderr)."""

    def call(*args: str) -> tuple[int, str, str]:
        env = dict(os.environ, NO_COLOR="1")
        p = subprocess.run([str(binary()), *args], cwd=ROOT, capture_output=True, text=True, env=env)
        return p.returncode, p.stdout, p.stderr

    return call


@pytest.fixture
def cli_json(cli):
    """Runs `ebt ARGS... --format json` and parses its document."""

    def call(*args: str) -> tuple[int, dict]:
        code, out, err = cli(*args, "--format", "json")
        assert out, f"no JSON on stdout; stderr: {err}"
        return code, json.loads(out)

    return call


@pytest.fixture(autouse=True, scope="session")
def in_root():
    """Paths in the tests are the repository's, as in the docs."""
    before = os.getcwd()
    os.chdir(ROOT)
    yield
    os.chdir(before)

# Type stubs of the extension module `ebt._native` (python/src/*.rs).
from typing import Any, Callable, Optional

__version__: str

class Diagnostic:
    """One diagnostic of the checker or the world: `ebt check --format json`'s fields."""

    severity: str
    code: str
    message: str
    help: Optional[str]
    file: Optional[str]
    line: Optional[int]
    column: Optional[int]
    end_line: Optional[int]
    end_column: Optional[int]
    labels: list[tuple[str, int, int, str]]
    rendered: str

class EbtError(Exception):
    """Every error ebt raises: the input, the usage, or the run."""

class InputError(EbtError):
    """The input is refused: `diagnostics` says where and why."""

    diagnostics: list[Diagnostic]

def check(
    path: Optional[str] = None,
    source: Optional[str] = None,
    *,
    name: Optional[str] = None,
    world: Optional[str] = None,
    skill: Optional[str] = None,
    runtime: str = "rapier",
    max_file_bytes: int = ...,
) -> list[Diagnostic]: ...
def run(
    skill: str,
    world: str,
    *,
    set: list[str] = ...,
    seed: int = 0,
    runtime: str = "rapier",
    max_time: Optional[float] = None,
    root: Optional[str] = None,
    trace: Optional[str] = None,
    precision: Optional[int] = None,
    plot: Optional[str] = None,
    max_file_bytes: int = ...,
) -> dict[str, Any]: ...
def sweep(
    skill: str,
    world: str,
    *,
    vary: list[str],
    bins: list[str] = ...,
    trials: int = 20,
    seed: int = 0,
    jobs: Optional[int] = None,
    set: list[str] = ...,
    runtime: str = "rapier",
    max_time: Optional[float] = None,
    root: Optional[str] = None,
    early_end: bool = True,
    progress: Optional[Callable[[int, int], Any]] = None,
    max_file_bytes: int = ...,
) -> dict[str, Any]: ...
def enumerate(
    skill: str,
    *,
    world: Optional[str] = None,
    root: Optional[str] = None,
    count: bool = False,
    limit: Optional[int] = None,
    explain: bool = False,
    judge_all: bool = False,
    max_file_bytes: int = ...,
) -> dict[str, Any]: ...
def tree(
    skill: str,
    *,
    format: str = "ascii",
    root: Optional[str] = None,
    max_depth: int = 64,
    max_file_bytes: int = ...,
) -> str: ...

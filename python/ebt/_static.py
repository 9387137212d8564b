"""ebt.enumerate and ebt.tree: what a skill can do, without running it."""

from __future__ import annotations

from typing import Any

from . import _native
from ._args import PathLike, maybe_path, path


def enumerate(
    skill: PathLike,
    *,
    world: PathLike | None = None,
    root: str | None = None,
    count: bool = False,
    limit: int | None = None,
    explain: bool = False,
    judge_all: bool = False,
) -> dict[str, Any]:
    """Every motion combination the tree can produce, with safety verdicts (``ebt enumerate``).

    Returns ``ebt enumerate --format json``'s document as a dict (``count``,
    ``combinations``, ``safety``, ``pruned`` with ``explain``), plus
    ``warnings``. ``count`` counts and judges without listing; ``limit`` lists
    at most that many; ``judge_all`` judges every combination as ``--deny
    unsafe`` does.
    """
    return _native.enumerate(
        path(skill),
        world=maybe_path(world),
        root=root,
        count=count,
        limit=limit,
        explain=explain,
        judge_all=judge_all,
    )


def tree(
    skill: PathLike, *, format: str = "ascii", root: str | None = None, max_depth: int = 64
) -> str:
    """The tree drawn as ``ebt tree`` draws it: ``"ascii"``, ``"dot"`` (Graphviz) or
    ``"btcpp"`` (BehaviorTree.CPP v4 XML, docs/btcpp.md); levels below ``max_depth``
    are summarised (text only)."""
    return _native.tree(path(skill), format=format, root=root, max_depth=max_depth)

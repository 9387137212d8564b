"""ebt.enumerate and ebt.tree: what a skill can do, without running it."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from . import _native
from ._args import PathLike, maybe_path, path
from ._native import Diagnostic


@dataclass(frozen=True)
class Enumeration:
    """Every motion combination a tree can produce (``ebt enumerate``)."""

    count: int
    """How many combinations there are (exact: Python's integers have no bound)."""
    count_log2: float
    combinations: list[dict[str, Any]]
    """The combinations listed: each one's members, merged configuration and verdict."""
    safety: dict[str, Any] | None
    """The verdicts over every combination (``unsafe``, ``by_kind``), when judged."""
    pruned: list[dict[str, Any]] | None
    """With ``explain``: the pairs of members that never run together, and why."""
    warnings: list[Diagnostic]
    document: dict[str, Any] = field(repr=False)
    """The whole ``ebt enumerate --format json`` document."""


def enumerate(
    skill: PathLike,
    *,
    world: PathLike | None = None,
    root: str | None = None,
    count: bool = False,
    limit: int | None = None,
    explain: bool = False,
    judge_all: bool = False,
) -> Enumeration:
    """Every motion combination the tree can produce, with safety verdicts (``ebt enumerate``).

    ``count`` counts and judges without listing; ``limit`` lists at most that
    many; ``judge_all`` judges every combination as ``--deny unsafe`` does.
    """
    doc = _native.enumerate(
        path(skill),
        world=maybe_path(world),
        root=root,
        count=count,
        limit=limit,
        explain=explain,
        judge_all=judge_all,
    )
    warnings = list(doc.pop("warnings"))
    return Enumeration(
        count=int(doc["count"]),
        count_log2=doc["count_log2"],
        combinations=list(doc["combinations"]),
        safety=doc.get("safety"),
        pruned=doc.get("pruned"),
        warnings=warnings,
        document=doc,
    )


def tree(
    skill: PathLike, *, format: str = "ascii", root: str | None = None, max_depth: int = 64
) -> str:
    """The tree drawn as ``ebt tree`` draws it: ``"ascii"``, ``"dot"`` (Graphviz) or
    ``"btcpp"`` (BehaviorTree.CPP v4 XML, docs/btcpp.md); levels below ``max_depth``
    are summarised (text only)."""
    return _native.tree(path(skill), format=format, root=root, max_depth=max_depth)

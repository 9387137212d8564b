"""ebt.check: parse and validate a skill file or skill text."""

from __future__ import annotations

from . import _native
from ._args import PathLike, maybe_path, path
from ._native import Diagnostic


def _is_path(skill: PathLike) -> bool:
    """A PathLike is a path; text is skill source when it has a line break or a
    brace (every skill has one), and a path otherwise, so that a mistyped path
    is said to be missing rather than parsed as a skill."""
    if not isinstance(skill, str):
        return True
    return "\n" not in skill and "{" not in skill


def check(
    skill: PathLike,
    world: PathLike | None = None,
    *,
    root: str | None = None,
    name: str | None = None,
    runtime: str = "rapier",
) -> list[Diagnostic]:
    """Checks a skill (``ebt check``) and grounds it in ``world`` if given.

    ``skill`` is a path, or the text of a skill (text with a line break or a
    ``{``; then ``name`` is the file name
    diagnostics show, ``<source>`` by default, and ``use`` reads files relative
    to the current folder). ``root`` is ``--skill``: the root skill, when the
    file has several candidates. ``runtime`` is the runtime whose scene the world
    must build (``"rapier"``, or ``"free"``), as ``run`` would refuse it.

    Returns the warnings. Raises :class:`InputError` when there is an error:
    its message is the rustc-style text ``ebt check`` prints, and its
    ``diagnostics`` say where (file, line, column), what and the fix.
    """
    if isinstance(skill, str) and not _is_path(skill):
        return _native.check(source=skill, name=name, world=maybe_path(world), skill=root, runtime=runtime)
    return _native.check(path(skill), world=maybe_path(world), skill=root, runtime=runtime)

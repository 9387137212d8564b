"""ebt.check: parse and validate a skill file or skill text."""

from __future__ import annotations

import os

from . import _native
from ._args import PathLike, maybe_path, path
from ._native import Diagnostic


def _is_path(skill: PathLike) -> bool:
    """A PathLike is a path; text is a path when it is one line that names a file
    or ends in ``.skill``, and skill source otherwise."""
    if not isinstance(skill, str):
        return True
    if "\n" in skill:
        return False
    return os.path.isfile(skill) or skill.endswith(".skill")


def check(
    skill: PathLike,
    world: PathLike | None = None,
    *,
    root: str | None = None,
    name: str | None = None,
) -> list[Diagnostic]:
    """Checks a skill (``ebt check``) and grounds it in ``world`` if given.

    ``skill`` is a path, or the text of a skill (then ``name`` is the file name
    diagnostics show, ``<source>`` by default, and ``use`` reads files relative
    to the current folder). ``root`` is ``--skill``: the root skill, when the
    file has several candidates.

    Returns the warnings. Raises :class:`InputError` when there is an error:
    its message is the rustc-style text ``ebt check`` prints, and its
    ``diagnostics`` say where (file, line, column), what and the fix.
    """
    if isinstance(skill, str) and not _is_path(skill):
        return _native.check(source=skill, name=name, world=maybe_path(world), skill=root)
    return _native.check(path(skill), world=maybe_path(world), skill=root)

"""Python values turned into the command line's arguments."""

from __future__ import annotations

import numbers
import os
from typing import Mapping, Union

Value = Union[str, float, int, "list[float]", "tuple[float, ...]"]
PathLike = Union[str, "os.PathLike[str]"]


def value_text(value: Value) -> str:
    """A value as ``--set`` reads it: text as it is, numbers in full precision (SI)."""
    if isinstance(value, bool) or type(value).__name__ == "bool_":
        raise TypeError(f"{value!r} is not a world value: write a number or text")
    if isinstance(value, str):
        return value
    # Python's and numpy's numbers alike (np.float32 from an array, np.int64 from arange).
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        return repr(float(value))
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(value_text(v) for v in value) + "]"
    raise TypeError(f"{value!r} is not a world value: write a number, a list of numbers or text")


def sets(set: Mapping[str, Value] | None) -> list[str]:
    """``set={"key": value}`` as the ``KEY=VALUE`` list ``--set`` takes."""
    if set is None:
        return []
    if not isinstance(set, Mapping):
        raise TypeError("set= takes a dict of world keys to values, e.g. {'misalignment': '1.5mm'}")
    return [f"{key}={value_text(value)}" for key, value in set.items()]


def seed(value: int) -> int:
    """A seed: a non-negative integer below 2**64, as ``--seed`` takes."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"seed={value!r} is not an integer")
    if not 0 <= int(value) < 2**64:
        raise ValueError(f"seed={value} is not between 0 and 2**64 - 1")
    return int(value)


def path(p: PathLike) -> str:
    """A path as text."""
    return os.fspath(p)


def maybe_path(p: PathLike | None) -> str | None:
    """A path as text, or None."""
    return None if p is None else os.fspath(p)

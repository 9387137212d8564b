"""ebt.run: one run of a skill in a world, and its trace as numpy arrays."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from . import _native
from ._args import PathLike, Value, maybe_path, path, seed as checked_seed, sets
from ._native import Diagnostic

if TYPE_CHECKING:
    import pandas
    import pyarrow


@dataclass(frozen=True)
class Trace:
    """A run's ticks as arrays (one row per tick), the CSV trace's columns at full precision.

    ``position``, ``velocity``, ``force`` and ``torque`` are ``(ticks, 3)``,
    ``orientation`` is ``(ticks, 4)`` (w, x, y, z), ``statuses`` is
    ``(ticks, len(nodes))`` with codes into ``status_names``; ``force_norm`` is
    what the tree sensed, which a world's script may set. The arrays are
    read-only views of what the run recorded.
    """

    t: np.ndarray
    position: np.ndarray
    orientation: np.ndarray
    velocity: np.ndarray
    force: np.ndarray
    torque: np.ndarray
    force_norm: np.ndarray
    """The end effector's ``ForceNorm`` as the tree sensed it (N): the measured
    force's norm, unless the world's script sets it (the CSV's ``force_norm``)."""
    active_codes: np.ndarray
    active_names: list[str]
    nodes: list[str]
    statuses: np.ndarray
    status_names: list[str]

    @staticmethod
    def _of(columns: dict[str, Any]) -> Trace:
        n = columns["ticks"]

        def f64(name: str, width: int) -> np.ndarray:
            a = np.frombuffer(columns[name], dtype="<f8")
            return a if width == 1 else a.reshape(n, width)

        nodes = list(columns["nodes"])
        statuses = np.frombuffer(columns["statuses"], dtype=np.uint8).reshape(n, len(nodes))
        return Trace(
            t=f64("t", 1),
            position=f64("position", 3),
            orientation=f64("orientation", 4),
            velocity=f64("velocity", 3),
            force=f64("force", 3),
            torque=f64("torque", 3),
            force_norm=f64("force_norm", 1),
            active_codes=np.frombuffer(columns["active"], dtype="<u4"),
            active_names=list(columns["active_names"]),
            nodes=nodes,
            statuses=statuses,
            status_names=list(columns["status_names"]),
        )

    def __len__(self) -> int:
        return len(self.t)

    @property
    def active(self) -> np.ndarray:
        """The contributions in force after each tick, joined by ``;`` (the CSV's ``active``)."""
        active: np.ndarray = np.asarray(self.active_names, dtype=object)[self.active_codes]
        return active

    def status(self, node: str) -> np.ndarray:
        """What ``node`` (a path of ``nodes``) returned at each tick, by name."""
        try:
            i = self.nodes.index(node)
        except ValueError:
            raise KeyError(f"no node {node!r}; the nodes are {self.nodes}") from None
        status: np.ndarray = np.asarray(self.status_names, dtype=object)[self.statuses[:, i]]
        return status

    def columns(self) -> dict[str, np.ndarray]:
        """The CSV trace's columns by name (docs/traces.md), as arrays."""
        p, v, f, q, tq = self.position, self.velocity, self.force, self.orientation, self.torque
        return {
            "t": self.t,
            "x": p[:, 0], "y": p[:, 1], "z": p[:, 2],
            "vx": v[:, 0], "vy": v[:, 1], "vz": v[:, 2],
            "fx": f[:, 0], "fy": f[:, 1], "fz": f[:, 2],
            "force_norm": self.force_norm,
            "active": self.active,
            "qw": q[:, 0], "qx": q[:, 1], "qy": q[:, 2], "qz": q[:, 3],
            "tx": tq[:, 0], "ty": tq[:, 1], "tz": tq[:, 2],
        }  # fmt: skip

    def to_pandas(self) -> pandas.DataFrame:
        """The trace as a pandas DataFrame: the CSV's columns, then one column per node's status."""
        import pandas as pd

        frame = pd.DataFrame(self.columns())
        for i, node in enumerate(self.nodes):
            frame[node] = pd.Categorical.from_codes(self.statuses[:, i], self.status_names)
        return frame

    def to_arrow(self) -> pyarrow.Table:
        """The trace as a pyarrow Table (needs pyarrow): the CSV's columns, then the node statuses."""
        import pyarrow as pa

        cols = {k: pa.array(v) for k, v in self.columns().items() if k != "active"}
        cols["active"] = pa.DictionaryArray.from_arrays(
            pa.array(self.active_codes, type=pa.uint32()), pa.array(self.active_names)
        )
        for i, node in enumerate(self.nodes):
            cols[node] = pa.DictionaryArray.from_arrays(
                pa.array(self.statuses[:, i]), pa.array(self.status_names)
            )
        return pa.table(cols)


@dataclass(frozen=True)
class RunResult:
    """How a run went (``ebt run --format json``'s fields), its warnings and its trace."""

    outcome: str
    """``"success"``, ``"failure"`` or ``"timeout"``."""
    reason: str
    explanation: str
    """The reason with its cause: the node that decided and the condition that was false."""
    sim_time: float
    ticks: int
    final_position: np.ndarray
    max_force: float
    goal: dict[str, Any] | None
    contacts: dict[str, float | None]
    cause: dict[str, Any] | None
    runtime: str
    seed: int
    warnings: list[Diagnostic]
    trace: Trace
    summary: dict[str, Any] = field(repr=False)
    """The whole ``ebt run --format json`` document."""

    @property
    def succeeded(self) -> bool:
        return self.outcome == "success"


def run(
    skill: PathLike,
    world: PathLike,
    *,
    set: dict[str, Value] | None = None,
    seed: int = 0,
    runtime: str = "rapier",
    max_time: float | None = None,
    root: str | None = None,
    trace: PathLike | None = None,
    precision: int | None = None,
    plot: PathLike | None = None,
) -> RunResult:
    """Runs the root skill of ``skill`` in ``world`` (``ebt run``).

    ``set`` overrides world values (``--set KEY=VALUE``; bare numbers are SI),
    ``seed`` seeds the world's random values, ``runtime`` is ``"rapier"``
    (contact physics) or ``"free"``, ``max_time`` is in simulated seconds (the
    world's ``robot.max_time`` by default), ``root`` is ``--skill``. ``trace``
    and ``plot`` also write the files ``ebt run --trace/--plot`` write
    (``precision``: ``--precision``, the trace file's decimals; every bit by default).

    A failed or timed-out run is a result, not an exception; invalid input
    raises :class:`InputError`. Ctrl-C stops the run within a tick.
    """
    out = _native.run(
        path(skill),
        path(world),
        set=sets(set),
        seed=checked_seed(seed),
        runtime=runtime,
        max_time=max_time,
        root=root,
        trace=maybe_path(trace),
        precision=precision,
        plot=maybe_path(plot),
    )
    s = out["summary"]
    return RunResult(
        outcome=s["outcome"],
        reason=s["reason"],
        explanation=out["explanation"],
        sim_time=s["sim_time"],
        ticks=s["ticks"],
        final_position=np.asarray(s["final_position"]),
        max_force=s["max_force"],
        goal=s["goal"],
        contacts=dict(s["contacts"]),
        cause=s["cause"],
        runtime=s["runtime"],
        seed=s["seed"],
        warnings=list(out["warnings"]),
        trace=Trace._of(out["trace"]),
        summary=s,
    )

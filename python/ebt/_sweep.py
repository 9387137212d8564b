"""ebt.sweep: Monte-Carlo success rates per bin (or grid cell), and every trial's record."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Callable, Mapping, Sequence, Union

import numpy as np

from . import _native
from ._args import PathLike, Value, maybe_path, path, seed as checked_seed, sets, value_text
from ._native import Diagnostic

if TYPE_CHECKING:
    import pandas

Range = Union[str, "tuple[Value, Value]"]
Edges = Union[str, Sequence[Value]]


@dataclass(frozen=True)
class Bin:
    """One bin of a sweep (a cell of a grid): its bounds per key, its counts and
    the 95 % Wilson interval of its success rate."""

    bounds: dict[str, tuple[float, float]]
    """Per key, the bin ``[from, to)``, in SI."""
    trials: int
    successes: int
    timeouts: int
    at_rest: int
    """Of the time-outs, those that ended early at a fixed point or a cycle (``early_end``)."""
    low: float
    """The Wilson interval's lower end."""
    high: float
    """The Wilson interval's upper end."""
    contacts: dict[str, tuple[int, int]]
    """Per contact monitor: (trials in which the pair touched, successes among them)."""

    @property
    def rate(self) -> float:
        """Successes over trials (NaN for a bin with no trial)."""
        return self.successes / self.trials if self.trials else float("nan")


@dataclass(frozen=True)
class TrialRecord:
    """Every trial of a sweep, column by column (one entry per trial, in trial order).

    ``values`` is ``(trials, len(keys))``: each trial's drawn values, in SI.
    ``outcome`` holds codes into ``outcome_names``; ``seed`` is the world seed
    that ``ebt run --seed`` replays the trial with (with ``--set KEY=VALUE``).
    """

    index: np.ndarray
    cell: np.ndarray
    values: np.ndarray
    seed: np.ndarray
    outcome: np.ndarray
    outcome_names: list[str]
    sim_time: np.ndarray
    keys: list[str]

    def __len__(self) -> int:
        return len(self.index)

    @property
    def succeeded(self) -> np.ndarray:
        """A boolean per trial."""
        ok: np.ndarray = self.outcome == self.outcome_names.index("success")
        return ok

    def to_pandas(self) -> pandas.DataFrame:
        """One row per trial: index, cell, each key's value, seed, outcome, sim_time."""
        import pandas as pd

        frame = pd.DataFrame({"index": self.index, "cell": self.cell})
        for i, key in enumerate(self.keys):
            frame[key] = self.values[:, i]
        frame["seed"] = self.seed
        frame["outcome"] = pd.Categorical.from_codes(self.outcome, self.outcome_names)
        frame["sim_time"] = self.sim_time
        return frame


@dataclass(frozen=True)
class SweepResult:
    """A sweep's bins with their intervals, every trial's record, and the
    ``ebt sweep --format json`` document (``document``), which ``ebt curve``,
    ``ebt map`` and ``ebt merge`` read."""

    keys: list[str]
    units: list[str]
    """The unit each key reads in for people (mm, deg, N): the CLI table's."""
    bins: list[Bin]
    trials: TrialRecord
    seed: int
    trials_per_bin: int
    jobs: int
    wall_seconds: float
    warnings: list[Diagnostic]
    document: dict[str, Any] = field(repr=False)

    def to_pandas(self) -> pandas.DataFrame:
        """One row per bin: each key's from and to, trials, successes, rate, low, high, timeouts, at_rest."""
        import pandas as pd

        rows = []
        for b in self.bins:
            row: dict[str, Any] = {}
            for key, (lo, hi) in b.bounds.items():
                row[f"{key}.from"] = lo
                row[f"{key}.to"] = hi
            row.update(
                trials=b.trials, successes=b.successes, rate=b.rate, low=b.low, high=b.high,
                timeouts=b.timeouts, at_rest=b.at_rest,
            )  # fmt: skip
            rows.append(row)
        return pd.DataFrame(rows)


def _vary(vary: Mapping[str, Range] | Sequence[str] | str) -> list[str]:
    """``vary=`` as the ``--vary KEY=FROM..TO`` list."""
    if isinstance(vary, str):
        return [vary]
    if isinstance(vary, Mapping):
        out = []
        for key, r in vary.items():
            if isinstance(r, str):
                out.append(f"{key}={r}")
            else:
                lo, hi = r
                out.append(f"{key}={value_text(lo)}..{value_text(hi)}")
        return out
    return [str(v) for v in vary]


def _edges(edges: Edges) -> str:
    return edges if isinstance(edges, str) else ",".join(value_text(e) for e in edges)


def _bins(bins: Mapping[str, Edges] | Edges | None) -> list[str]:
    """``bins=`` as the ``--bins`` list: one key's edges, or per key."""
    if bins is None:
        return []
    if isinstance(bins, Mapping):
        return [f"{key}={_edges(e)}" for key, e in bins.items()]
    return [_edges(bins)]


class _Bar:
    """``progress="tqdm"``: a tqdm bar told each trial, redrawn at tqdm's own pace."""

    def __init__(self) -> None:
        from tqdm.auto import tqdm

        self.bar = tqdm(unit="trial")

    def __call__(self, done: int, total: int) -> None:
        if self.bar.total != total:
            self.bar.total = total
            self.bar.refresh()
        self.bar.update(done - self.bar.n)

    def close(self) -> None:
        self.bar.close()


def sweep(
    skill: PathLike,
    world: PathLike,
    *,
    vary: Mapping[str, Range] | Sequence[str] | str,
    bins: Mapping[str, Edges] | Edges | None = None,
    trials: int = 20,
    seed: int = 0,
    jobs: int | None = None,
    set: dict[str, Value] | None = None,
    runtime: str = "rapier",
    max_time: float | None = None,
    root: str | None = None,
    early_end: bool = True,
    progress: Callable[[int, int], Any] | str | None = None,
) -> SweepResult:
    """Monte-Carlo success rates per bin (``ebt sweep``).

    ``vary`` is ``{"misalignment": "0..5mm"}`` (or ``(0, 0.005)``, SI), one key
    per axis of a grid; ``bins`` the edges, ``"0,1mm,2mm,5mm"`` or a list, or a
    dict per key. The result does not depend on ``jobs`` (threads; all cores by
    default). The GIL is released while the trials run; Ctrl-C stops the sweep
    within a second and raises KeyboardInterrupt. ``progress`` is called with
    (trials done, total) after each trial; ``progress="tqdm"`` draws a bar.
    ``early_end`` ends a trial at a fixed point or a cycle of up to 2 s as the
    time-out it would become, as ``ebt sweep`` does unless ``--no-early-end``.
    The input's warnings are in the result's ``warnings``.
    """
    bar = _Bar() if progress == "tqdm" else None
    tell = bar if bar is not None else progress
    if isinstance(tell, str):
        raise ValueError(f"progress={tell!r}: give a callable(done, total) or \"tqdm\"")
    try:
        out = _native.sweep(
            path(skill),
            path(world),
            vary=_vary(vary),
            bins=_bins(bins),
            trials=trials,
            seed=checked_seed(seed),
            jobs=jobs,
            set=sets(set),
            runtime=runtime,
            max_time=max_time,
            root=root,
            early_end=early_end,
            progress=tell,
        )
    finally:
        if bar is not None:
            bar.close()
    keys = list(out["keys"])
    t = out["trials"]
    n = t["count"]
    record = TrialRecord(
        index=np.frombuffer(t["index"], dtype="<u8"),
        cell=np.frombuffer(t["cell"], dtype="<u4"),
        values=np.frombuffer(t["values"], dtype="<f8").reshape(n, len(keys)),
        seed=np.frombuffer(t["seed"], dtype="<u8"),
        outcome=np.frombuffer(t["outcome"], dtype=np.uint8),
        outcome_names=list(t["outcome_names"]),
        sim_time=np.frombuffer(t["sim_time"], dtype="<f8"),
        keys=keys,
    )
    bins_out = [
        Bin(
            bounds={k: (lo, hi) for k, (lo, hi) in zip(keys, c["bounds"])},
            trials=c["trials"],
            successes=c["successes"],
            timeouts=c["timeouts"],
            at_rest=c["at_rest"],
            low=c["low"],
            high=c["high"],
            contacts={k: (v[0], v[1]) for k, v in c["contacts"].items()},
        )
        for c in out["cells"]
    ]
    return SweepResult(
        keys=keys,
        units=list(out["units"]),
        bins=bins_out,
        trials=record,
        seed=seed,
        trials_per_bin=trials,
        jobs=out["jobs"],
        wall_seconds=out["wall_seconds"],
        warnings=list(out["warnings"]),
        document=out["document"],
    )

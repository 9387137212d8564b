"""ebt.sweep against `ebt sweep`: the same seed gives the same numbers, per bin and per trial."""

from __future__ import annotations

import _thread
import json
import os
import threading
import time

import numpy as np
import pytest

import ebt

SMALL = dict(vary={"misalignment": "0..3mm"}, bins="0,1mm,3mm", trials=4, seed=7, max_time=8)
ARGS = ["sweep", "skills/insert_b.skill", "--world", "worlds/piston.yaml", "--vary",
        "misalignment=0..3mm", "--bins", "0,1mm,3mm", "--trials", "4", "--seed", "7",
        "--max-time", "8"]  # fmt: skip


def tasks() -> int:
    return len(os.listdir("/proc/self/task"))


@pytest.fixture(scope="module")
def small():
    return ebt.sweep("skills/insert_b.skill", "worlds/piston.yaml", **SMALL)


def test_the_document_is_the_cli_json(small, cli_json):
    code, doc = cli_json(*ARGS)
    assert code == 0
    assert json.loads(json.dumps(small.document)) == doc


def test_bins_carry_the_cli_counts_and_wilson_intervals(small, cli):
    code, out, err = cli(*ARGS)
    assert code == 0, err
    # The table's rows: from, to, trials, successes, rate, interval, ...
    rows = [line.split() for line in out.splitlines()[2:] if line.strip()[:1].isdigit()]
    assert len(rows) == len(small.bins)
    for b, row in zip(small.bins, rows):
        assert 0 <= b.low <= b.rate <= b.high <= 1
        assert (int(row[2]), int(row[3])) == (b.trials, b.successes)
        assert row[4] == f"{100 * b.rate:.0f}%"
        assert row[5] == f"{100 * b.low:.0f}-{100 * b.high:.0f}%"


def test_the_trial_record_adds_up_to_the_bins(small):
    t = small.trials
    assert len(t) == sum(b.trials for b in small.bins) == 8
    assert list(t.index) == list(range(8))
    for i, b in enumerate(small.bins):
        mine = t.cell == i
        assert mine.sum() == b.trials
        assert t.succeeded[mine].sum() == b.successes
        (lo, hi), = b.bounds.values()
        assert np.all((t.values[mine, 0] >= lo) & (t.values[mine, 0] < hi))
    frame = small.trials.to_pandas()
    assert list(frame.columns) == ["index", "cell", "misalignment", "seed", "outcome", "sim_time"]
    bins = small.to_pandas()
    assert list(bins["trials"]) == [b.trials for b in small.bins]


def test_a_failure_replays_from_its_record(small):
    t = small.trials
    failed = np.flatnonzero(~t.succeeded)
    if len(failed) == 0:
        pytest.fail("the small sweep has no failure to replay: choose one that has")
    i = failed[0]
    r = ebt.run("skills/insert_b.skill", "worlds/piston.yaml", seed=int(t.seed[i]),
                set={"misalignment": float(t.values[i, 0])}, max_time=8)  # fmt: skip
    assert r.outcome == t.outcome_names[t.outcome[i]]


def test_the_result_does_not_depend_on_jobs(small):
    one = ebt.sweep("skills/insert_b.skill", "worlds/piston.yaml", jobs=1, **SMALL)
    assert one.document == small.document
    np.testing.assert_array_equal(one.trials.seed, small.trials.seed)


def test_progress_is_told_every_trial():
    seen = []
    ebt.sweep("skills/insert_b.skill", "worlds/piston.yaml", progress=lambda d, n: seen.append((d, n)),
              **{**SMALL, "trials": 2})  # fmt: skip
    assert seen[0] == (0, 4) and seen[-1] == (4, 4)
    assert [d for d, _ in seen] == sorted(d for d, _ in seen)


def test_a_raising_callback_stops_the_sweep_with_its_exception():
    def bad(done, total):
        if done:
            raise RuntimeError("the callback broke")

    with pytest.raises(RuntimeError, match="the callback broke"):
        ebt.sweep("skills/insert_b.skill", "worlds/piston.yaml", progress=bad, **SMALL)


def test_bad_units_are_refused_with_the_key():
    with pytest.raises(ebt.InputError, match="misalignment"):
        ebt.sweep("skills/insert_b.skill", "worlds/piston.yaml", vary={"misalignment": "0..5N"},
                  bins="0,5N")  # fmt: skip


def test_ctrl_c_stops_a_sweep_within_a_second_and_leaves_no_thread():
    before = tasks()
    timer = threading.Timer(1.0, _thread.interrupt_main)
    timer.start()
    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        # 6 mm: B circles the deck for the whole 600 s in every trial.
        ebt.sweep("skills/insert_b.skill", "worlds/piston.yaml", vary={"misalignment": "6mm..7mm"},
                  bins="6mm,7mm", trials=8, jobs=2, max_time=600, early_end=False)  # fmt: skip
    stopped = time.monotonic() - started
    timer.join()
    assert stopped < 2.0, f"the sweep stopped {stopped - 1.0:.2f} s after Ctrl-C"
    deadline = time.monotonic() + 1.0
    while tasks() > before and time.monotonic() < deadline:
        time.sleep(0.01)
    assert tasks() == before, "a sweep thread is still running"


def test_the_gil_is_released_while_the_trials_run():
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.01)

    t = threading.Thread(target=count)
    t.start()
    started = time.monotonic()
    ebt.sweep("skills/insert_b.skill", "worlds/piston.yaml", **{**SMALL, "trials": 2})
    took = time.monotonic() - started
    done.set()
    t.join()
    during = [x for x in ticks if started <= x <= started + took]
    # A thread that holds the GIL would starve the counter; released, it ticks every 10 ms.
    assert len(during) >= 0.5 * took / 0.01, (len(during), took)


def test_python_numbers_vary_without_a_warning_and_tqdm_draws():
    pytest.importorskip("tqdm", reason="tqdm is optional: .ci/run installs it")
    s = ebt.sweep("skills/insert_b.skill", "worlds/piston.yaml", vary={"misalignment": (0, 0.003)},
                  bins=[0, 0.001, 0.003], trials=1, seed=7, max_time=2, progress="tqdm")  # fmt: skip
    assert s.warnings == []
    assert [b.trials for b in s.bins] == [1, 1]
    with pytest.raises(ValueError, match="progress"):
        ebt.sweep("skills/insert_b.skill", "worlds/piston.yaml", progress="bar", **SMALL)

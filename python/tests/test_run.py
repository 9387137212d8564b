"""ebt.run against `ebt run`: the same seed gives the same numbers through both."""

from __future__ import annotations

import _thread
import csv
import json
import os
import threading
import time

import numpy as np
import pytest

import ebt

PISTON = ("skills/insert_c.skill", "worlds/piston.yaml")


def tasks() -> int:
    """The threads of this process, as the kernel counts them."""
    return len(os.listdir("/proc/self/task"))


def test_the_readme_run_matches_the_cli(cli_json):
    code, doc = cli_json("run", PISTON[0], "--world", PISTON[1], "--set", "misalignment=1.5mm", "--seed", "2")
    r = ebt.run(*PISTON, set={"misalignment": "1.5mm"}, seed=2)
    # The same document (JSON has lists where Python has tuples).
    assert json.loads(json.dumps(r.summary)) == doc
    assert code == (0 if r.succeeded else 1)
    assert r.ticks == len(r.trace) == doc["ticks"]
    # The last row is the state the run ended in.
    assert r.trace.t[-1] == pytest.approx(r.sim_time, abs=0.05 + 1e-9)


def test_a_bare_number_is_si_and_equals_its_unit_form():
    a = ebt.run(*PISTON, set={"misalignment": "1.5mm"}, seed=2, max_time=2)
    b = ebt.run(*PISTON, set={"misalignment": 0.0015}, seed=2, max_time=2)
    assert a.summary == b.summary
    np.testing.assert_array_equal(a.trace.position, b.trace.position)


def test_the_trace_arrays_are_the_csv_trace(tmp_path, cli):
    path = tmp_path / "t.csv"
    code, _, err = cli("run", "skills/insert_b.skill", "--world", "worlds/piston.yaml",
                       "--seed", "3", "--max-time", "3", "--trace", str(path))  # fmt: skip
    assert code in (0, 1), err
    r = ebt.run("skills/insert_b.skill", "worlds/piston.yaml", seed=3, max_time=3)
    with open(path) as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == len(r.trace)
    cols = r.trace.columns()
    for name in ("t", "x", "y", "z", "vx", "vy", "vz", "fx", "fy", "fz", "force_norm",
                 "qw", "qx", "qy", "qz", "tx", "ty", "tz"):  # fmt: skip
        written = np.array([float(row[name]) for row in rows])
        # The CSV keeps every bit (the shortest decimal that reads back as the same double).
        np.testing.assert_array_equal(written, cols[name], err_msg=name)
    assert [row["active"] for row in rows] == list(cols["active"])


def test_node_statuses_and_frames():
    r = ebt.run(*PISTON, set={"misalignment": "1.5mm"}, seed=2, max_time=3)
    t = r.trace
    assert t.statuses.shape == (len(t), len(t.nodes))
    root = t.status(t.nodes[0])
    assert set(root) <= {"running", "success", "failure"}
    frame = t.to_pandas()
    assert list(frame.columns[:19]) == list(t.columns())
    assert len(frame) == len(t)
    assert frame[t.nodes[0]].iloc[0] == root[0]
    with pytest.raises(KeyError):
        t.status("no/such/node")


def test_arrow_when_pyarrow_is_present():
    pa = pytest.importorskip("pyarrow", reason="pyarrow is optional: .ci/run installs it")
    r = ebt.run(*PISTON, seed=2, max_time=1)
    table = r.trace.to_arrow()
    assert isinstance(table, pa.Table) and table.num_rows == len(r.trace)


def test_bad_input_raises_with_the_diagnostics_place(tmp_path):
    world = tmp_path / "w.yaml"
    world.write_text("robot:\n  mass: nan\n")
    with pytest.raises(ebt.InputError) as e:
        ebt.run("skills/insert_c.skill", world)
    d = e.value.diagnostics[0]
    assert (d.file, d.line) == (str(world), 2) and d.column is not None
    with pytest.raises(ebt.InputError, match="misalignment"):
        ebt.run(*PISTON, set={"misalignment": "5N"})
    with pytest.raises(ValueError, match="runtime"):
        ebt.run(*PISTON, runtime="gazebo")


def test_ctrl_c_stops_a_run_within_a_second_and_leaves_no_thread():
    before = tasks()
    timer = threading.Timer(0.5, _thread.interrupt_main)
    timer.start()
    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        # B circles the deck for the full 600 s: about 90 s of wall time if not stopped.
        ebt.run("skills/insert_b.skill", PISTON[1], set={"misalignment": "6mm"}, max_time=600)
    stopped = time.monotonic() - started
    timer.join()
    assert stopped < 1.5, f"the run stopped {stopped - 0.5:.2f} s after Ctrl-C"
    assert tasks() == before


@pytest.mark.parametrize("runtime", ["rapier", "free"])
def test_force_norm_is_what_the_tree_sensed(tmp_path, cli, runtime):
    # The script pushes with 30 N and sets the sensed ForceNorm to 15 N: the trace's
    # force_norm is what the condition read, `force` the measured wrench (as the CSV).
    from conftest import ROOT

    world = (ROOT / "worlds/free_space.yaml").read_text() + (
        "\nscript:\n  - { at: 0 s, force: [0, 30, 0] }\n"
        "  - { at: 0 s, object: gripper, property: ForceNorm, value: 15 N }\n"
    )
    (tmp_path / "w.yaml").write_text(world)
    skill = "skill felt { params { g: Gripper } pre { property(> g[ForceNorm] 10 N) } children { Wait(0.5 s) } }\n"
    (tmp_path / "felt.skill").write_text(skill)
    r = ebt.run(tmp_path / "felt.skill", tmp_path / "w.yaml", runtime=runtime)
    assert r.succeeded, r.explanation
    assert np.all(r.trace.force_norm[1:] == 15.0)
    np.testing.assert_allclose(r.trace.force[1:, 1], 30.0, atol=1e-6)
    code, _, err = cli("run", str(tmp_path / "felt.skill"), "--world", str(tmp_path / "w.yaml"),
                       "--runtime", runtime, "--trace", str(tmp_path / "t.csv"))  # fmt: skip
    assert code == 0, err
    with open(tmp_path / "t.csv") as f:
        written = [float(row["force_norm"]) for row in csv.DictReader(f)]
    assert written == list(r.trace.force_norm)


def test_python_numbers_are_si_without_a_warning_and_numpy_scalars_work():
    r = ebt.run(*PISTON, set={"misalignment": 0.0015}, seed=2, max_time=1)
    assert r.warnings == []
    s = ebt.run(*PISTON, set={"misalignment": np.float32(0.0015)}, seed=np.int64(2), max_time=1)
    assert s.trace.t.shape == r.trace.t.shape
    with pytest.raises(TypeError):
        ebt.run(*PISTON, set={"misalignment": True})


def test_out_of_range_arguments_are_value_errors():
    with pytest.raises(ValueError, match="seed"):
        ebt.run(*PISTON, seed=-1)
    with pytest.raises(ValueError, match="precision"):
        ebt.run(*PISTON, precision=18, trace="/tmp/never.csv", max_time=1)
    with pytest.raises(ValueError, match="max_time"):
        ebt.run(*PISTON, max_time=float("nan"))

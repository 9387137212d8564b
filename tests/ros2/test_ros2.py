"""ebt's ROS 2 runtime against an independent DDS peer (Cyclone DDS from PyPI).

Each test starts `peer.py` (a compliant robot integrating eqs. 1-2 at 500 Hz) on
its own DDS domain, runs the real `ebt` binary with `--runtime ros2`, and checks
what the peer heard and did: physical facts (a closed-form step, a wall
reached, a velocity bound), the hold when the run ends or the robot goes
silent, and the exit codes of docs/cli.md.
"""

import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
EBT = os.environ.get("EBT", str(ROOT / "target" / "debug" / "ebt"))
PY = sys.executable

M, B, K = 2.0, 1000.0, 1000.0  # tests/ros2/*.yaml's robot: m, b = m a_max / (2 v_max), k
V_MAX = 0.1


class Peer:
    """peer.py in a subprocess; its record read back as JSON lines."""

    def __init__(self, tmp, domain, *args, name="peer"):
        self.record = tmp / f"{name}.jsonl"
        self.proc = subprocess.Popen(
            [PY, str(HERE / "peer.py"), "--domain", str(domain), "--record", str(self.record), *args],
            cwd=HERE,
            stderr=subprocess.PIPE,
            text=True,
        )
        deadline = time.time() + 20
        while not (self.record.exists() and self.record.read_text().startswith('{"kind": "ready"')):
            if self.proc.poll() is not None:
                raise AssertionError(f"the peer did not start: {self.proc.stderr.read()}")
            if time.time() > deadline:
                raise AssertionError("the peer did not start within 20 s")
            time.sleep(0.05)
        # Discovery between the two participants takes a moment.
        time.sleep(0.5)

    def rows(self, kind):
        return [r for r in map(json.loads, self.record.read_text().splitlines()) if r["kind"] == kind]

    def stop(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            self.proc.wait(10)
        err = self.proc.stderr.read()
        assert "Traceback" not in err, err


# The peer is Python on a 2-core machine: a 300 ms silence, not 100 ms, before ebt
# gives up on it, except where the time to the hold is what a test measures.
SLACK = ("--feedback-timeout", "300ms")


def ebt(domain, skill, world, *args, timeout=60):
    cmd = [EBT, "run", skill, "--world", world, "--runtime", "ros2", "--domain-id", str(domain),
           "--rmw", "cyclonedds", *SLACK, *args]
    return subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=timeout)


def step_response(t, step):
    """m x'' + b x' + k x = k x_g from rest, over-damped (b^2 > 4 m k)."""
    d = math.sqrt(B * B - 4 * M * K)
    r1, r2 = (-B + d) / (2 * M), (-B - d) / (2 * M)
    return step * (1 + (r2 * math.exp(r1 * t) - r1 * math.exp(r2 * t)) / (r1 - r2))


def test_a_free_space_step_follows_the_closed_form(tmp_path):
    peer = Peer(tmp_path, 41, "--start", "0.5,0,0.5", "--damping", str(B))
    r = ebt(41, "tests/ros2/step.skill", "tests/ros2/step.yaml", "--max-time", "3s")
    peer.stop()
    assert r.returncode == 1, r.stderr  # MotionCtrl runs until the time limit
    targets = peer.rows("target")
    assert targets, "the peer heard no target"
    t0 = targets[0]["t"]
    # The goal's step reaches the peer whole (0.5 mm, under v_max dt = 1 mm).
    assert abs(targets[0]["x"][0] - 0.5005) < 1e-9, targets[0]
    states = [s for s in peer.rows("state") if t0 <= s["t"] <= t0 + 2.9]
    assert len(states) > 1000
    worst = max(abs(s["x"][0] - 0.5 - step_response(s["t"] - t0, 0.0005)) for s in states)
    # The peer's 2 ms Euler step and its first target's arrival within one of its
    # periods bound the error: 2 % of the step.
    assert worst < 0.02 * 0.0005, f"worst error {worst * 1e6:.2f} um"
    # After 2.9 s the slow pole k/b = 1/s has taken the step to 1 - e^-2.9 = 94.5 %.
    assert states[-1]["x"][0] - 0.5 > 0.9 * 0.0005


def test_a_guarded_approach_reaches_done_on_the_wall(tmp_path):
    peer = Peer(tmp_path, 42, "--start", "0.5,0,0.5", "--wall", "0.47", "--damping", str(B))
    r = ebt(42, "skills/guarded_motion.skill", "tests/ros2/wall.yaml", "--max-time", "15s")
    peer.stop()
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.startswith("success"), r.stdout
    last = peer.rows("state")[-1]
    # At rest on the wall (the 8 N press ended in the hold): within 0.5 mm of its face.
    assert 0.4695 < last["x"][2] < 0.4700, last
    # ebt's wrench is in the base frame: it told the controller so.
    assert all(s["hand_frame"] is False for s in peer.rows("stiffness"))
    # Align's k_z = 0 reached the controller through set_parameters.
    assert any(s["k"][2] == 0.0 for s in peer.rows("stiffness"))
    # The hold: no wrench once the run ended, and the robot's stiffness back.
    assert peer.rows("wrench")[-1]["f"] == [0.0, 0.0, 0.0]
    assert peer.rows("stiffness")[-1]["k"] == [1000.0, 1000.0, 1000.0]
    assert "holds at its measured pose" in r.stderr
    # The tree arrived as DiagnosticArrays, the root's success among them.
    arrays = peer.rows("diagnostics")
    assert arrays, "no DiagnosticArray heard"
    names = {s[0] for a in arrays for s in a["status"]}
    assert "ebt: guarded_motion" in names, sorted(names)[:5]
    assert any(s == ["ebt: guarded_motion", "success", 0] for a in arrays for s in a["status"])


def test_targets_obey_the_velocity_bound(tmp_path):
    # The retreat's goal jumps 5 cm above the robot: the targets ramp at v_max.
    peer = Peer(tmp_path, 43, "--start", "0.5,0,0.5", "--push", "0.5:2.5:0,0,30")
    r = ebt(43, "tests/ros2/retreat.skill", "tests/ros2/wall.yaml", "--max-time", "3s")
    peer.stop()
    assert r.returncode == 1, r.stderr
    targets = peer.rows("target")
    assert len(targets) > 200
    for a, b in zip(targets, targets[1:]):
        dt = b["stamp"] - a["stamp"]
        step = math.dist(a["x"], b["x"])
        assert step <= V_MAX * dt + 1e-9, f"{step * 1e3:.3f} mm in {dt * 1e3:.1f} ms"
    # And on the peer's clock, as the targets arrived: within its 2 ms period of jitter.
    for a, b in zip(targets, targets[1:]):
        heard = b["t"] - a["t"]
        assert math.dist(a["x"], b["x"]) <= V_MAX * (heard + 0.002) + 1e-9


def test_the_retreat_branch_fires_on_the_scripted_contact(tmp_path):
    # A 30 N push up from 0.5 s to 1.5 s after the first target: ForceNorm > 5 N.
    peer = Peer(tmp_path, 44, "--start", "0.5,0,0.5", "--push", "0.5:1.5:0,0,30")
    trace = tmp_path / "run.csv"
    r = ebt(44, "tests/ros2/retreat.skill", "tests/ros2/wall.yaml", "--max-time", "3s", "--trace", str(trace))
    peer.stop()
    assert r.returncode == 1, r.stderr
    rows = [line.split(",") for line in trace.read_text().splitlines()]
    head, rows = rows[0], rows[1:]
    t, active = head.index("t"), head.index("active")
    retreating = [float(row[t]) for row in rows if "react/retreat" in row[active]]
    assert retreating, "the retreat never ran"
    # It ran while the push acted, and not before it.
    assert 0.45 <= retreating[0] <= 0.75, retreating[0]
    assert not any("react/retreat" in row[active] for row in rows if float(row[t]) < 0.45)
    # The peer rose while retreating: its targets climbed above the start.
    assert max(x["x"][2] for x in peer.rows("target")) > 0.52


def long_run(tmp, domain, *extra):
    """A listener recording what ebt sends, the robot, and a 20 s run started in the background."""
    listener = Peer(tmp, domain, "--listen", name="listener")
    peer = Peer(tmp, domain, "--start", "0.5,0,0.5")
    run = subprocess.Popen(
        [EBT, "run", "tests/ros2/retreat.skill", "--world", "tests/ros2/wall.yaml", "--runtime", "ros2",
         "--domain-id", str(domain), "--rmw", "cyclonedds", "--max-time", "20s", "--trace", str(tmp / "run.csv"), *extra],
        cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )
    return listener, peer, run


def test_killing_the_robot_gives_a_hold_within_200_ms_and_exit_3(tmp_path):
    listener, peer, run = long_run(tmp_path, 46)
    time.sleep(2.0)
    killed = time.time()
    peer.proc.kill()
    out, err = run.communicate(timeout=10)
    ended = time.time()
    time.sleep(0.3)
    listener.stop()
    assert run.returncode == 3, err
    assert "went silent" in err and "hold" in err, err
    # The trace is written as far as the run went (about 2 s of 20 Hz ticks).
    assert len((tmp_path / "run.csv").read_text().splitlines()) > 30
    assert ended - killed < 1.0
    # The first zero wrench after the kill, at the last measured pose: the hold.
    holds = [w for w in listener.rows("wrench") if w["wall"] > killed and w["f"] == [0.0, 0.0, 0.0]]
    assert holds, "no hold heard"
    assert holds[0]["wall"] - killed < 0.2, f"hold after {(holds[0]['wall'] - killed) * 1e3:.0f} ms"


def test_sigterm_holds_and_exits_143(tmp_path):
    listener, peer, run = long_run(tmp_path, 47, *SLACK)
    time.sleep(1.5)
    sent = time.time()
    run.send_signal(signal.SIGTERM)
    out, err = run.communicate(timeout=10)
    time.sleep(0.3)
    peer.stop()
    listener.stop()
    assert run.returncode == 143, err
    assert "SIGTERM" in err and "hold" in err, err
    holds = [w for w in listener.rows("wrench") if w["wall"] > sent and w["f"] == [0.0, 0.0, 0.0]]
    assert holds and holds[0]["wall"] - sent < 0.2


def test_a_missing_robot_is_a_clear_error_within_the_connect_time(tmp_path):
    began = time.time()
    r = ebt(48, "skills/guarded_motion.skill", "tests/ros2/wall.yaml", "--connect-timeout", "1s")
    took = time.time() - began
    assert r.returncode == 3, r.stderr
    assert "no robot answered within 1.0 s" in r.stderr, r.stderr
    assert "ft_sensor_wrench" in r.stderr
    assert took < 3.0, took


def test_sim_time_and_tf_pose(tmp_path):
    peer = Peer(tmp_path, 49, "--start", "0.5,0,0.5", "--wall", "0.47", "--clock", "--tf", "base_link:tool0")
    r = ebt(49, "skills/guarded_motion.skill", "tests/ros2/wall.yaml", "--max-time", "15s",
            "--use-sim-time", "--tf", "base_link:tool0")
    peer.stop()
    assert r.returncode == 0, r.stdout + r.stderr
    # Stamps are /clock's: the peer's own time, not the wall clock's.
    stamps = [x["stamp"] for x in peer.rows("target")]
    assert stamps and max(stamps) < 100, stamps[-1]


def test_bridge_flags_are_refused_on_a_simulation():
    r = subprocess.run([EBT, "run", "skills/guarded_motion.skill", "--world", "tests/ros2/wall.yaml",
                        "--runtime", "free", "--rate", "1kHz"], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 2
    assert "--rate" in r.stderr and "--runtime ros2" in r.stderr


def test_a_rate_that_is_not_a_multiple_of_the_tick_rate_is_refused(tmp_path):
    r = ebt(50, "skills/guarded_motion.skill", "tests/ros2/wall.yaml", "--rate", "30Hz")
    assert r.returncode == 2, r.stderr
    assert "whole multiple" in r.stderr


def test_the_docs_example_runs(tmp_path):
    """docs/ros2.md's ```sh block: the peer's command and ebt's, as a reader types them."""
    text = (ROOT / "docs" / "ros2.md").read_text()
    block = text.split("```sh\n", 1)[1].split("```", 1)[0].splitlines()
    peer_line = next(line for line in block if "peer.py" in line).split("peer.py", 1)[1].split()
    run_line = next(line for line in block if line.startswith("ebt run")).split()[1:]
    # The reader's domain and record path, made this test's own.
    peer_args = peer_line[:]
    peer_args[peer_args.index("--domain") + 1] = "51"
    i = peer_args.index("--record")
    peer_args = peer_args[:i] + peer_args[i + 2:]
    peer = Peer(tmp_path, 51, *[a for a in peer_args if a not in ("--domain", "51")])
    run_args = run_line[:]
    run_args[run_args.index("--domain-id") + 1] = "51"
    r = subprocess.run([EBT, *run_args, "--max-time", "15s"], cwd=ROOT, capture_output=True, text=True, timeout=60)
    peer.stop()
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.startswith("success"), r.stdout


def test_a_refused_stiffness_holds_and_exits_3(tmp_path):
    peer = Peer(tmp_path, 52, "--start", "0.5,0,0.5", "--refuse-stiffness")
    r = ebt(52, "skills/guarded_motion.skill", "tests/ros2/wall.yaml", "--max-time", "15s")
    peer.stop()
    assert r.returncode == 3, r.stderr
    assert "refused the stiffness" in r.stderr and "hold" in r.stderr, r.stderr
    assert peer.rows("wrench")[-1]["f"] == [0.0, 0.0, 0.0]


def test_ctrl_c_while_waiting_for_the_robot_exits_130(tmp_path):
    run = subprocess.Popen(
        [EBT, "run", "skills/guarded_motion.skill", "--world", "tests/ros2/wall.yaml", "--runtime", "ros2",
         "--domain-id", "53", "--connect-timeout", "30s"],
        cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )
    time.sleep(1.0)
    sent = time.time()
    run.send_signal(signal.SIGINT)
    out, err = run.communicate(timeout=10)
    assert run.returncode == 130, err
    assert "SIGINT" in err, err
    assert time.time() - sent < 1.0


def test_ros_domain_id_is_the_default_domain_and_never_breaks_a_simulation(tmp_path):
    peer = Peer(tmp_path, 54, "--start", "0.5,0,0.5", "--wall", "0.47")
    env = {**os.environ, "ROS_DOMAIN_ID": "54"}
    cmd = [EBT, "run", "skills/guarded_motion.skill", "--world", "tests/ros2/wall.yaml", "--runtime", "ros2",
           "--rmw", "cyclonedds", *SLACK, "--max-time", "15s"]
    r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=60, env=env)
    peer.stop()
    assert r.returncode == 0, r.stderr
    for value in ("", "abc"):
        env = {**os.environ, "ROS_DOMAIN_ID": value}
        sim = subprocess.run([EBT, "run", "tests/ros2/step.skill", "--world", "tests/ros2/step.yaml",
                              "--runtime", "free", "--max-time", "0.1"], cwd=ROOT, capture_output=True, text=True, env=env)
        assert sim.returncode == 1, sim.stderr  # a time-out: the simulation ran
    env = {**os.environ, "ROS_DOMAIN_ID": "abc"}
    bad = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, env=env)
    assert bad.returncode == 2 and "ROS_DOMAIN_ID=abc" in bad.stderr, bad.stderr

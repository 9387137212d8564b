"""A compliant robot for ebt's ROS 2 runtime, written against ROS 2's DDS conventions.

It plays FZI's Cartesian compliance controller on a robot in free space with
one wall: at 500 Hz it integrates the impedance law, eqs. 1-2 of the paper,

    m dv/dt + b v = K (x_t - x) + W + F_ext,    dx/dt = v,

from what it hears (`target_frame` x_t, `target_wrench` W, the stiffness K set
through `set_parameters`), with F_ext the wall's penalty force and a scripted
push, and publishes `current_pose`, `ft_sensor_wrench` (F_ext) and, if asked,
`/tf` and `/clock`. Translation only: the attitude stays the start's.

    python peer.py --domain 7 --start 0.5,0,0.5 --wall 0.47 --record run.jsonl

With --listen it only records what ebt sends (the hold after a peer is killed).
"""

import argparse
import json
import signal
import sys
import time

from cyclonedds.core import Policy, Qos
from cyclonedds.domain import DomainParticipant
from cyclonedds.pub import DataWriter
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic
from cyclonedds.util import duration

import msgs

RELIABLE = Qos(Policy.Reliability.Reliable(duration(milliseconds=100)), Policy.History.KeepLast(10))
BEST_EFFORT = Qos(Policy.Reliability.BestEffort, Policy.History.KeepLast(100))


def triple(text):
    v = [float(c) for c in text.split(",")]
    if len(v) != 3:
        raise argparse.ArgumentTypeError(f"{text}: three comma-separated numbers")
    return v


def push(text):
    t0, t1, f = text.split(":")
    return float(t0), float(t1), triple(f)


def arguments(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--domain", type=int, required=True)
    p.add_argument("--ns", default="cartesian_compliance_controller")
    p.add_argument("--start", type=triple, default=[0.5, 0.0, 0.5])
    p.add_argument("--mass", type=float, default=2.0, help="m (kg)")
    p.add_argument("--damping", type=float, default=1000.0, help="b (N s/m)")
    p.add_argument("--stiffness", type=triple, default=[1000.0, 1000.0, 1000.0], help="K before any set_parameters (N/m)")
    p.add_argument("--wall", type=float, default=None, help="a floor at this z (m)")
    p.add_argument("--wall-stiffness", type=float, default=2e4)
    p.add_argument("--push", type=push, default=None, help="T0:T1:FX,FY,FZ, seconds after the first target")
    p.add_argument("--rate", type=float, default=500.0)
    p.add_argument("--clock", action="store_true", help="publish /clock")
    p.add_argument("--tf", default=None, help="publish /tf as BASE:EE")
    p.add_argument("--frame", default="base_link")
    p.add_argument("--duration", type=float, default=60.0)
    p.add_argument("--record", required=True)
    p.add_argument("--listen", action="store_true", help="record ebt's messages only")
    p.add_argument("--refuse-stiffness", action="store_true", help="answer every set_parameters with a refusal")
    return p.parse_args(argv)


class Peer:
    def __init__(self, a):
        self.a = a
        self.dp = DomainParticipant(a.domain)
        ns = a.ns.strip("/")

        def topic(name, ty):
            return Topic(self.dp, name, ty)

        self.targets = DataReader(self.dp, topic(f"rt/{ns}/target_frame", msgs.PoseStamped), qos=BEST_EFFORT)
        self.wrenches = DataReader(self.dp, topic(f"rt/{ns}/target_wrench", msgs.WrenchStamped), qos=BEST_EFFORT)
        self.diagnostics = DataReader(self.dp, topic("rt/diagnostics", msgs.DiagnosticArray), qos=BEST_EFFORT)
        self.out = open(a.record, "w")
        self.x = list(a.start)
        self.v = [0.0, 0.0, 0.0]
        self.k = list(a.stiffness)
        self.target = list(a.start)
        self.wrench = [0.0, 0.0, 0.0]
        self.first_target = None
        self.t = 0.0
        self.stopping = False
        # FZI's default: target_wrench in the end effector's frame until ebt says otherwise.
        self.hand_frame = True
        if a.listen:
            return
        self.pose = DataWriter(self.dp, topic(f"rt/{ns}/current_pose", msgs.PoseStamped), qos=RELIABLE)
        self.sensed = DataWriter(self.dp, topic(f"rt/{ns}/ft_sensor_wrench", msgs.WrenchStamped), qos=RELIABLE)
        self.requests = DataReader(
            self.dp, topic(f"rq/{ns}/set_parametersRequest", msgs.SetParametersRequest), qos=BEST_EFFORT
        )
        self.replies = DataWriter(
            self.dp, topic(f"rr/{ns}/set_parametersReply", msgs.SetParametersResponse), qos=RELIABLE
        )
        self.clock = DataWriter(self.dp, topic("rt/clock", msgs.Clock), qos=BEST_EFFORT) if a.clock else None
        self.tf = None
        if a.tf:
            from tf_msg import TFMessage  # only when asked: keeps the default peer small

            self.tf = DataWriter(self.dp, topic("rt/tf", TFMessage), qos=RELIABLE)

    def log(self, **row):
        # Buffered: flushed at the end (a killed peer's record is not read).
        self.out.write(json.dumps(row) + "\n")

    def hear(self, wall):
        # A writer's end arrives as an invalid sample (no data): skipped.
        for m in self.targets.take(N=100):
            if not isinstance(m, msgs.PoseStamped):
                continue
            p = m.pose.position
            self.target = [p.x, p.y, p.z]
            if self.first_target is None:
                self.first_target = self.t
            self.log(kind="target", wall=wall, t=self.t, stamp=msgs.secs(m.header.stamp), frame=m.header.frame_id, x=self.target)
        for m in self.wrenches.take(N=100):
            if not isinstance(m, msgs.WrenchStamped):
                continue
            f = m.wrench.force
            self.wrench = [f.x, f.y, f.z]
            tq = m.wrench.torque
            self.log(kind="wrench", wall=wall, t=self.t, f=self.wrench, torque=[tq.x, tq.y, tq.z])
        for m in self.diagnostics.take(N=10):
            if not isinstance(m, msgs.DiagnosticArray):
                continue
            self.log(kind="diagnostics", wall=wall, t=self.t, status=[[s.name, s.message, s.level] for s in m.status])
        if self.a.listen:
            return
        for r in self.requests.take(N=10):
            if not isinstance(r, msgs.SetParametersRequest):
                continue
            results = []
            for p in r.parameters:
                axis = {"stiffness.trans_x": 0, "stiffness.trans_y": 1, "stiffness.trans_z": 2}.get(p.name)
                known = (p.name.startswith("stiffness.") and p.value.type == 3) or (  # PARAMETER_DOUBLE
                    p.name == "hand_frame_control" and p.value.type == 1  # PARAMETER_BOOL
                )
                ok = known and not self.a.refuse_stiffness
                if ok and axis is not None:
                    self.k[axis] = p.value.double_value
                if ok and p.name == "hand_frame_control":
                    self.hand_frame = p.value.bool_value
                results.append(msgs.SetParametersResult(successful=ok, reason="" if ok else f"refused {p.name}"))
            self.log(kind="stiffness", wall=wall, t=self.t, k=list(self.k), hand_frame=self.hand_frame)
            self.replies.write(
                msgs.SetParametersResponse(guid=r.guid, seq_high=r.seq_high, seq_low=r.seq_low, results=results)
            )

    def external(self):
        a, f = self.a, [0.0, 0.0, 0.0]
        if a.wall is not None and self.x[2] < a.wall:
            f[2] += a.wall_stiffness * (a.wall - self.x[2]) - 0.05 * a.wall_stiffness * min(self.v[2], 0.0)
        if a.push and self.first_target is not None:
            t0, t1, fp = a.push
            if t0 <= self.t - self.first_target < t1:
                f = [f[i] + fp[i] for i in range(3)]
        return f

    def step(self, dt):
        a = self.a
        f_ext = self.external()
        for i in range(3):
            f = self.k[i] * (self.target[i] - self.x[i]) + self.wrench[i] + f_ext[i]
            # Semi-implicit Euler with the damping implicit: stable for any b dt / m.
            self.v[i] = (self.v[i] + f * dt / a.mass) / (1.0 + dt * a.damping / a.mass)
            self.x[i] += self.v[i] * dt
        self.t += dt
        return f_ext

    def publish(self, f_ext):
        h = msgs.Header(stamp=msgs.stamp(self.t), frame_id=self.a.frame)
        pos = msgs.Point(*self.x)
        self.pose.write(msgs.PoseStamped(header=h, pose=msgs.Pose(position=pos)))
        self.sensed.write(msgs.WrenchStamped(header=h, wrench=msgs.Wrench(force=msgs.Vector3(*f_ext))))
        if self.clock:
            self.clock.write(msgs.Clock(clock=msgs.stamp(self.t)))
        if self.tf:
            from tf_msg import tf_message

            base, ee = self.a.tf.split(":")
            self.tf.write(tf_message(h, base, ee, self.x))

    def run(self):
        dt = 1.0 / self.a.rate
        began = time.perf_counter()
        n = 0
        while self.t < self.a.duration and not self.stopping:
            wall = time.time()
            self.hear(wall)
            # The peer's time is the wall clock's: a late period integrates the steps it missed.
            f_ext = [0.0, 0.0, 0.0]
            while self.t < time.perf_counter() - began:
                f_ext = self.step(dt) if not self.a.listen else f_ext
                if self.a.listen:
                    self.t += dt
            if not self.a.listen:
                self.publish(f_ext)
                self.log(kind="state", wall=wall, t=self.t, x=self.x, v=self.v, f=f_ext)
            n += 1
            left = began + n * dt - time.perf_counter()
            if left > 0:
                time.sleep(left)


def main(argv):
    a = arguments(argv)
    peer = Peer(a)

    def stop(*_):
        # The loop ends at its next period; the record is closed there, not here.
        peer.stopping = True

    signal.signal(signal.SIGTERM, stop)
    signal.signal(signal.SIGINT, stop)
    peer.log(kind="ready", wall=time.time())
    peer.out.flush()
    peer.run()
    peer.out.close()


if __name__ == "__main__":
    main(sys.argv[1:])

"""Reads an `ebt run --trace OUT.mcap` file with the PyPI `mcap` and
`mcap-protobuf-support` packages (a reader nobody here wrote) and checks it
against the CSV and JSON-lines traces of the same run.

usage: check_mcap.py TRACE.mcap TRACE.csv TRACE.jsonl
Exits 1 with a message on the first mismatch.
"""

import csv
import json
import sys
from collections import defaultdict

from mcap.reader import make_reader
from mcap_protobuf.decoder import DecoderFactory

SCHEMAS = {
    "/tf": "foxglove.FrameTransforms",
    "/ee/pose": "foxglove.PoseInFrame",
    "/ee/wrench": "wrench.Wrench",
    "/ee/twist": "twist.Twist",
    "/mg/config": "motionconfig.MotionConfig",
    "/tree/status": "treestatus.TreeStatus",
    "/scene": "foxglove.SceneUpdate",
}


def fail(msg):
    print(f"check_mcap: {msg}", file=sys.stderr)
    sys.exit(1)


def close(a, b, what, tol=2e-6):
    # The CSV rounds to six decimals.
    if abs(a - b) > tol:
        fail(f"{what}: MCAP {a!r} against the text trace's {b!r}")


def main(mcap_path, csv_path, jsonl_path):
    rows = list(csv.DictReader(open(csv_path)))
    lines = [json.loads(l) for l in open(jsonl_path)]
    if len(rows) != len(lines) or not rows:
        fail(f"{len(rows)} CSV rows but {len(lines)} JSON lines")
    by_topic = defaultdict(list)
    with open(mcap_path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        for schema, channel, message, proto in reader.iter_decoded_messages():
            want = SCHEMAS.get(channel.topic)
            if want is None:
                fail(f"unexpected channel {channel.topic}")
            if schema.name != want:
                fail(f"{channel.topic} has schema {schema.name}, not {want}")
            by_topic[channel.topic].append((message.log_time, proto))
    for topic in SCHEMAS:
        n = len(by_topic[topic])
        want = 1 if topic == "/scene" else len(rows)
        if n != want:
            fail(f"{topic}: {n} messages for {len(rows)} ticks (want {want})")
    for i, row in enumerate(rows):
        t = float(row["t"])
        for topic in SCHEMAS:
            if topic == "/scene":
                continue
            log_time = by_topic[topic][i][0]
            close(log_time / 1e9, t, f"{topic} log time at row {i}", 1e-9)
        pose = by_topic["/ee/pose"][i][1]
        if pose.frame_id != "world":
            fail(f"/ee/pose frame {pose.frame_id!r}")
        p, q = pose.pose.position, pose.pose.orientation
        for name, got in [("x", p.x), ("y", p.y), ("z", p.z), ("qw", q.w), ("qx", q.x), ("qy", q.y), ("qz", q.z)]:
            close(got, float(row[name]), f"/ee/pose {name} at t={t}")
        w = by_topic["/ee/wrench"][i][1]
        for name, got in [("fx", w.force.x), ("fy", w.force.y), ("fz", w.force.z), ("tx", w.torque.x), ("ty", w.torque.y), ("tz", w.torque.z), ("force_norm", w.force_norm)]:
            close(got, float(row[name]), f"/ee/wrench {name} at t={t}")
        v = by_topic["/ee/twist"][i][1]
        for name, got in [("vx", v.linear.x), ("vy", v.linear.y), ("vz", v.linear.z)]:
            close(got, float(row[name]), f"/ee/twist {name} at t={t}")
        status = by_topic["/tree/status"][i][1]
        nodes = lines[i]["nodes"]
        if [(n.path, n.status, n.condition) for n in status.nodes] != [
            (n["path"], n["status"], n.get("condition", "")) for n in nodes
        ]:
            fail(f"/tree/status at t={t} differs from the JSON line's nodes")
        for n in status.nodes:
            if n.condition and n.status not in ("skipped", "failure"):
                fail(f"{n.path} is {n.status} but names a false condition")
        tf = by_topic["/tf"][i][1]
        frames = {x.child_frame_id: x for x in tf.transforms}
        ee = frames.get("gripper")
        if ee is None:
            fail(f"/tf at t={t} has no gripper frame: {sorted(frames)}")
        close(ee.translation.x, float(row["x"]), f"/tf gripper x at t={t}")
        close(ee.translation.z, float(row["z"]), f"/tf gripper z at t={t}")
    # The believed target and the true one differ by the perception error.
    if "block/believed" not in frames or "block" not in frames:
        fail(f"/tf lacks the block's true or believed frame: {sorted(frames)}")
    scene = by_topic["/scene"][0][1]
    ids = {e.id for e in scene.entities}
    for body in ("block", "rod", "big_end", "table"):
        if body not in ids:
            fail(f"/scene has no {body}: {sorted(ids)}")
        if body not in frames:
            fail(f"/tf moves no {body} frame for the scene's shape")
    block = next(e for e in scene.entities if e.id == "block")
    if not (block.cubes and block.cylinders):
        fail("the bore is not drawn as walls and a hole")
    # Some node was skipped for a false condition, and says what it compared.
    explained = [n for s in by_topic["/tree/status"] for n in s[1].nodes if n.condition]
    if not explained or not all(n.explanation and n.values for n in explained if n.condition.startswith("relation")):
        fail("no skipped node names its false condition with the values it compared")
    config = by_topic["/mg/config"][-1][1]
    if config.f_max <= 0 or config.b <= 0:
        fail(f"/mg/config lacks F_max or b: {config}")
    if not any(len(m.force_excitation) == 2 for _, m in by_topic["/mg/config"]):
        fail("no tick carries Shake's two force excitation terms")
    print(f"check_mcap: {len(rows)} ticks, {sum(len(v) for v in by_topic.values())} messages on {len(by_topic)} channels agree with the text traces")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        fail(__doc__)
    main(*sys.argv[1:])

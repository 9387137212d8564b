"""Loads `ebt tree --format btcpp` exports into BehaviorTree.CPP (the PyPI
behaviortreepy package, BT.CPP 4.8.2) and ticks them.

usage: check_btcpp.py DIR
DIR holds insert.xml and tactics.xml (the exports of skills/insert.skill and of
the file tests/readers/btcpp.sh writes) and insert.txt, tactics.txt (`ebt tree`).

For each export: every custom node of the file's TreeNodesModel is registered
with the ports declared there (through the btports module btcpp.sh builds), the
file is loaded, the tree BT.CPP built is compared node for node with the file and
skill for skill with `ebt tree`'s drawing, and the tree is ticked: conditions
answer from a table of facts (an unknown one fails the check), actions as
scripted, and each tick's status, the custom nodes it ticked (with the values
their ports read through the blackboard) and the halts must be the ones that the
mapping of docs/btcpp.md predicts. Exits 1 with a message on the first mismatch.
"""

import re
import sys
import time
import xml.etree.ElementTree as ET

import behaviortreepy as bt
import btports

S, F, R = bt.NodeStatus.SUCCESS, bt.NodeStatus.FAILURE, bt.NodeStatus.RUNNING

# The custom nodes ebt writes, and the ports a fact is keyed by, in order.
CONDITIONS = {
    "IsType": ("x", "type"),
    "IsGrounded": ("x",),
    "HasProperty": ("x", "property"),
    "Property": ("x", "property", "op", "value"),
    "Relation": ("dst", "relation", "src"),
}
ACTIONS = ("ConfigMotion", "MotionCtrl", "Wait")
BUILTINS = set(ACTIONS)


def fail(msg):
    print(f"check_btcpp: {msg}", file=sys.stderr)
    sys.exit(1)


def expect(what, got, want):
    if got != want:
        fail(f"{what}:\n  BT.CPP: {got!r}\n  wanted: {want!r}")


def plain(path):
    # BT.CPP appends "::UID" to the path of a node named as its type.
    return re.sub(r"::\d+$", "", path)


class Script:
    """What the custom nodes return, and what they saw."""

    def __init__(self, ports):
        self.ports = ports
        self.facts = {}
        self.motion = R
        self.waits = {}  # a Wait's path -> the tick of its run at which it succeeds
        self.runs = {}
        self.conditions = []
        self.actions = []

    def inputs(self, node, names):
        values = {}
        for p in names:
            v = node.get_input_string(p)
            if v is not None:
                values[p] = v
        return values

    def condition(self, kind):
        def tick(node):
            v = self.inputs(node, CONDITIONS[kind])
            key = f"{kind}({' '.join(v.get(p, '?') for p in CONDITIONS[kind])})"
            if key not in self.facts:
                fail(f"{plain(node.full_path())} tests {key}, which the script does not know")
            self.conditions.append(key)
            return S if self.facts[key] else F

        return tick

    def action(self, kind):
        def tick(node):
            path = plain(node.full_path())
            v = self.inputs(node, self.ports[kind])
            args = ", ".join(f"{k}={v[k]}" for k in sorted(v))
            self.actions.append(f"{path}({args})")
            if kind == "ConfigMotion":
                return S
            if kind == "MotionCtrl":
                return self.motion
            # Wait: counts the ticks of this run; it starts when it was not running.
            self.runs[path] = 1 if node.status() != R else self.runs[path] + 1
            return S if self.runs[path] == self.waits.get(path) else R

        return tick


def load(text, blackboard_values):
    doc = ET.fromstring(text)
    expect("the format", doc.get("BTCPP_format"), "4")
    ports = {}
    for m in doc.find("TreeNodesModel"):
        if m.tag == "SubTree":
            continue
        kind = m.get("ID")
        want = "Condition" if kind in CONDITIONS else "Action" if kind in ACTIONS else None
        if want is None:
            fail(f"the model declares {m.tag} {kind}, which ebt does not write")
        expect(f"{kind} in the model", m.tag, want)
        ports[kind] = [p.get("name") for p in m.findall("input_port")]
    script = Script(ports)
    factory = bt.BehaviorTreeFactory()
    for kind, names in ports.items():
        if kind in CONDITIONS:
            btports.register_condition(factory, kind, names, script.condition(kind))
        else:
            btports.register_action(factory, kind, names, script.action(kind))
    ids = sorted(t.get("ID") for t in doc.findall("BehaviorTree"))
    factory.register_behavior_tree_from_text(text)
    expect("the trees BT.CPP registered", sorted(factory.registered_behavior_trees()), ids)
    # A second factory builds the tree from the text, by its main_tree_to_execute.
    builder = bt.BehaviorTreeFactory()
    for kind, names in ports.items():
        if kind in CONDITIONS:
            btports.register_condition(builder, kind, names, script.condition(kind))
        else:
            btports.register_action(builder, kind, names, script.action(kind))
    blackboard = bt.Blackboard.create()
    for k, v in blackboard_values.items():
        blackboard.set_string(k, v)
    tree = builder.create_tree_from_text(text, blackboard)
    return doc, tree, script, (factory, builder)


def file_nodes(doc):
    """The tree the file describes, SubTrees expanded: (depth, ID, name) in preorder."""
    trees = {t.get("ID"): t for t in doc.findall("BehaviorTree")}
    out = []

    def walk(el, depth):
        if el.tag == "SubTree":
            out.append((depth, "SubTree", el.get("name", el.get("ID"))))
            (body,) = list(trees[el.get("ID")])
            walk(body, depth + 1)
        else:
            out.append((depth, el.tag, el.get("name", el.tag)))
            for c in el:
                walk(c, depth + 1)

    (body,) = list(trees[doc.get("main_tree_to_execute")])
    walk(body, 0)
    return out


def skill_levels(nodes):
    """Skills (SubTrees) and built-ins with their level in the skill tree, as `ebt tree` draws them."""
    out, stack = [], []
    for depth, kind, name in nodes:
        while stack and stack[-1][0] >= depth:
            stack.pop()
        level = 1 + sum(1 for _, sub in stack if sub)
        if kind == "SubTree":
            out.append((level, re.sub(r"\.\d+$", "", name)))
        elif kind in BUILTINS:
            out.append((level, kind))
        stack.append((depth, kind == "SubTree"))
    return out


def drawn_levels(drawing):
    out = []
    for line in drawing.splitlines()[1:]:
        text = line.lstrip("│├└─  ")
        level = (len(line) - len(text)) // 4
        out.append((level, re.match(r"\w+", text).group()))
        primitive = re.search(r"  primitive (\w+)", text)
        if primitive:
            out.append((level + 1, primitive.group(1)))
    if "  primitive " in drawing.splitlines()[0]:
        out.insert(0, (1, re.search(r"  primitive (\w+)", drawing.splitlines()[0]).group(1)))
    return out


def check_structure(name, doc, tree, drawing):
    built = [(d, kind, n) for d, kind, n, _ in btports.nodes(tree)]
    expect(f"{name}: the tree BT.CPP built against the file", built, file_nodes(doc))
    expect(f"{name}: its skills and built-ins against `ebt tree`", skill_levels(built), drawn_levels(drawing))
    print(f"{name}: BT.CPP built {len(built)} nodes; skills and built-ins nest as `ebt tree` draws them")


def step(name, tree, script, what, status, conditions, actions, halted_before=(), halted_after=()):
    expect(f"{name}, {what}: halts before the tick", [plain(p) for p in btports.take_halted()], list(halted_before))
    script.conditions, script.actions = [], []
    got = tree.tick_exactly_once()
    expect(f"{name}, {what}: status", got, status)
    expect(f"{name}, {what}: conditions ticked", script.conditions, conditions)
    expect(f"{name}, {what}: actions ticked", script.actions, actions)
    expect(f"{name}, {what}: halts in the tick", [plain(p) for p in btports.take_halted()], list(halted_after))
    print(f"{name}, {what}: {bt.to_string(got)}")


def insert(directory):
    """skills/insert.skill, the paper's Fig. 6."""
    text = open(f"{directory}/insert.xml").read()
    grounded = {"gripper": "gripper", "target": "bore", "seat": "seat",
                "approach_zone": "approach_zone", "far_zone": "far_zone"}
    doc, tree, script, keep = load(text, grounded)
    check_structure("insert", doc, tree, open(f"{directory}/insert.txt").read())
    btports.take_halted()
    seat = [f"Relation(seat d{a} gripper)" for a in "xyz"]
    aligned = ["Relation(bore dx gripper)", "Relation(bore dy gripper)"]
    force, near, far = ("Property(gripper ForceNorm > 10)", "Relation(approach_zone dz gripper)",
                        "Relation(far_zone dz gripper)")
    grounded = ["IsGrounded(gripper)", "IsGrounded(bore)"]
    script.facts = dict.fromkeys(grounded, True) | dict.fromkeys(seat + aligned + [force, near, far], False)
    align = "behaviours/base/align/ConfigMotion(k_z=0, x_g=bore)"
    push = "behaviours/base/push/ConfigMotion(c_F_z=-80, k_z=0, x_g=bore)"
    shake = ("behaviours/shake/ConfigMotion(A_F_x=10, A_F_y=10, f_F_x=2, f_F_y=2, "
             "phi_F_y=1.5707963267948966)")
    retreat = "behaviours/check_collision/ConfigMotion(c_F_z=0, k_z=800, x_off=0;0;0.2)"
    wait = "behaviours/check_collision/Wait(duration=5)"
    motion = "MotionCtrl()"
    # Neither done's nor push's pre-conditions hold: the Selector falls through to
    # align; shake and check_collision are skipped, which the Parallel ignores.
    step("insert", tree, script, "tick 1", R, grounded + [seat[0], aligned[0], force, force], [align, motion])
    # Aligned now, but BT.CPP's Parallel does not tick a child that succeeded
    # again while it runs (ebt's cooperative Parallel would, and push would start).
    script.facts |= dict.fromkeys(aligned, True)
    step("insert", tree, script, "tick 2", R, [], [motion])
    script.motion = S
    step("insert", tree, script, "tick 3 (MotionCtrl succeeds)", S, [], [motion])
    # The next run starts over: push and shake contribute, check_collision is skipped.
    script.motion = R
    script.facts |= {force: True, near: True}
    step("insert", tree, script, "tick 4 (a new run)", R,
         grounded + [seat[0]] + aligned + [force, near, force, far], [push, shake, motion])
    tree.halt_tree()
    expect("insert: halts of halt_tree()", [plain(p) for p in btports.take_halted()], ["MotionCtrl"])
    # The rod strikes far above the bore: check_collision retreats and waits.
    script.facts |= {aligned[0]: False, near: False, far: True}
    script.waits["behaviours/check_collision/Wait"] = 3
    step("insert", tree, script, "tick 5 (after halt_tree)", R,
         grounded + [seat[0], aligned[0], force, near, force, far], [align, retreat, wait, motion])
    # The force drops: check_collision runs on without testing its pre-conditions again,
    # and its Serial* does not tick the ConfigMotion that succeeded; shake is skipped.
    script.facts[force] = False
    step("insert", tree, script, "tick 6", R, [force], [wait, motion])
    step("insert", tree, script, "tick 7 (the Wait ends)", R, [force], [wait, motion])
    del tree, keep


def tactics(directory):
    """Decorators, memory, a primitive with pre- and post-conditions, a value key, bindings."""
    text = open(f"{directory}/tactics.xml").read()
    # `target` is not on the blackboard: attempt and seat reach the root's `hole` by binding.
    doc, tree, script, keep = load(text, {"gripper": "gripper", "hole": "bore"})
    check_structure("tactics", doc, tree, open(f"{directory}/tactics.txt").read())
    btports.take_halted()
    touch, block, slow = ("Property(gripper ForceNorm > 5)", "IsType(bore Block)",
                          "Property(gripper Speed < 0.001)")
    script.facts = {touch: False, block: False, slow: False}
    script.waits["attempt/Wait"] = 2
    sleeping = ["attempt/probe/Sleep/Wait(duration=1)", "attempt/probe/Sleep/ConfigMotion(k=300;300;300)"]
    seat = "attempt/seat/ConfigMotion(stop=true, x_g=bore)"
    hold = "attempt/Wait(duration=2)"
    motion = "MotionCtrl()"
    # touch is skipped (made a failure for the Selector*), Sleep runs under the Timeout.
    step("tactics", tree, script, "tick 1", R, [touch], sleeping + [motion])
    # The Timeout (100 ms, on the wall clock) halts Sleep's Wait; NoFail turns the
    # failure into success; seat's post-condition fails, so the Serial* fails, and
    # RetryUntilSuccessful starts it again within the same tick.
    time.sleep(0.3)
    step("tactics", tree, script, "tick 2 (after 300 ms)", R, [block, slow, touch], [seat] + sleeping + [motion],
         halted_before=["attempt/probe/Sleep/Wait"])
    script.facts[slow] = True
    time.sleep(0.3)
    step("tactics", tree, script, "tick 3 (after 300 ms)", R, [block, slow], [seat, hold, motion],
         halted_before=["attempt/probe/Sleep/Wait"])
    # The Wait reads `hold` (2 s) from the root's initial values; it ends, attempt
    # succeeds, and the ParallelFs succeeds with it, halting MotionCtrl.
    step("tactics", tree, script, "tick 4", S, [], [hold], halted_after=["MotionCtrl"])
    del tree, keep


def main(directory):
    print(f"behaviortreepy {bt.__version__}")
    insert(directory)
    tactics(directory)
    print("check_btcpp: BehaviorTree.CPP loaded and ticked both exports as predicted")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        fail("usage: check_btcpp.py DIR")
    main(sys.argv[1])

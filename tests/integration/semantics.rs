//! docs/semantics.md, row by row: each processor's truth table, memory, pre- and
//! post-conditions, the blackboard and contributions, ticked through the library.

use ebt_exec::{BlackboardValue, Executor, Status, TickInput};
use ebt_motion::EeState;
use ebt_world::{State, World};
use nalgebra::{UnitQuaternion, Vector3};

const WORLD: &str =
    "robot: { ee: g }\nobjects:\n  g: { id: 0, type: Gripper, size: [0.01, 0.01, 0.01] }\n";

/// The four leaves: S succeeds, F fails (its post-condition is false), R runs
/// (a long wait), K is skipped (its pre-condition is false).
const LEAVES: &str = "
skill S { children { ConfigMotion(k.z: 0 N/m) } }
skill F { params { g: Gripper } post { isType(g, Nothing) } children { ConfigMotion(k.x: 0 N/m) } }
skill R { children { Wait(100 s) } }
skill K { params { g: Gripper } pre { isType(g, Nothing) } children { ConfigMotion(k.y: 0 N/m) } }
";

struct Tree {
    ex: Executor,
    world: World,
    state: State,
    t: f64,
}

impl Tree {
    fn new(skills: &str) -> Tree {
        Tree::with_world(skills, WORLD)
    }

    fn with_world(skills: &str, world: &str) -> Tree {
        let src = format!("{skills}\n{LEAVES}");
        let checked = ebt_lang::check_bytes(
            "t.skill",
            src.as_bytes(),
            &ebt_lang::Options {
                skill: Some("root".into()),
                ..Default::default()
            },
        );
        let errors: Vec<_> = checked
            .diags
            .iter()
            .filter(|d| d.is_error())
            .map(|d| d.message.clone())
            .collect();
        assert!(errors.is_empty(), "{errors:?}");
        let mut sources = ebt_lang::SourceMap::default();
        let file = sources.add("w.yaml".into(), world.into());
        let world =
            ebt_world::parse(file, world, &[]).unwrap_or_else(|d| panic!("{:?}", d[0].message));
        let ex = ebt_exec::build(&checked.program, checked.program.root.unwrap(), &world)
            .unwrap_or_else(|d| panic!("{}", d[0].message));
        let state = State::new(&world);
        Tree {
            ex,
            world,
            state,
            t: 0.0,
        }
    }

    fn tick(&mut self) -> Status {
        let ee = EeState {
            x: Vector3::zeros(),
            v: Vector3::zeros(),
            q: UnitQuaternion::identity(),
            w: Vector3::zeros(),
        };
        let ctx = TickInput {
            world: &self.world,
            state: &self.state,
            ee: &ee,
            t: self.t,
            tick_period: 0.05,
            settle_speed: 0.001,
            settle_time: 0.0,
        };
        let s = self.ex.tick(&ctx);
        self.t += 0.05;
        s
    }

    fn count(&self, path: &str) -> u64 {
        let i = self
            .ex
            .tree()
            .find(path)
            .unwrap_or_else(|| panic!("no node {path}"));
        self.ex.memory().times_ticked(i)
    }

    fn active(&self) -> Vec<String> {
        self.ex
            .active()
            .iter()
            .map(|&n| self.ex.tree().path(n).to_string())
            .collect()
    }
}

use Status::{Failure as F, Running as R, Skipped as K, Success as S};

fn leaf(s: Status) -> &'static str {
    match s {
        S => "S",
        F => "F",
        R => "R",
        K => "K",
    }
}

/// One row: two children of `processor`, the result, and whether the second was ticked.
/// A leaf of the given behaviour under another name.
fn leaf_as(name: &str, s: Status) -> String {
    let def = LEAVES
        .lines()
        .find(|l| l.starts_with(&format!("skill {} ", leaf(s))))
        .unwrap();
    def.replacen(&format!("skill {} ", leaf(s)), &format!("skill {name} "), 1)
}

fn row(processor: &str, a: Status, b: Status, want: Status, second_ticked: bool) {
    let mut t = Tree::new(&format!(
        "skill root {{ processor: {processor} children {{ x, y }} }}\n{}\n{}",
        leaf_as("x", a),
        leaf_as("y", b)
    ));
    let got = t.tick();
    assert_eq!(got, want, "{processor} [{a:?}, {b:?}]");
    assert_eq!(
        t.count("root/y") == 1,
        second_ticked,
        "{processor} [{a:?}, {b:?}]: second child ticked?"
    );
}

#[test]
fn serial_truth_table() {
    row("Serial", S, S, S, true);
    row("Serial", S, F, F, true);
    row("Serial", S, R, R, true);
    row("Serial", S, K, F, true);
    row("Serial", F, S, F, false);
    row("Serial", R, S, R, false);
    row("Serial", K, S, F, false);
}

#[test]
fn selector_truth_table() {
    row("Selector", F, S, S, true);
    row("Selector", F, F, F, true);
    row("Selector", F, R, R, true);
    row("Selector", K, S, S, true);
    row("Selector", F, K, F, true);
    row("Selector", S, F, S, false);
    row("Selector", R, F, R, false);
}

#[test]
fn parallel_ff_truth_table() {
    row("ParallelFf", S, S, S, true);
    row("ParallelFf", S, R, R, true);
    row("ParallelFf", R, R, R, true);
    row("ParallelFf", F, R, F, false);
    row("ParallelFf", R, F, F, true);
    row("ParallelFf", K, S, F, false);
}

#[test]
fn parallel_fs_truth_table() {
    row("ParallelFs", S, R, S, false);
    row("ParallelFs", R, S, S, true);
    row("ParallelFs", F, R, F, false);
    row("ParallelFs", R, F, F, true);
    row("ParallelFs", R, R, R, true);
    row("ParallelFs", K, R, F, false);
}

#[test]
fn cooperative_parallel_truth_table() {
    row("Parallel", S, S, S, true);
    row("Parallel", S, K, S, true);
    row("Parallel", K, S, S, true);
    row("Parallel", K, K, K, true);
    row("Parallel", R, K, R, true);
    row("Parallel", S, R, R, true);
    row("Parallel", F, R, F, false);
    row("Parallel", R, F, F, true);
}

#[test]
fn decorators_truth_table() {
    for (inner, want) in [(F, S), (R, R), (S, S)] {
        let mut t = Tree::new(&format!(
            "skill root {{ processor: NoFail(Serial) children {{ {} }} }}",
            leaf(inner)
        ));
        assert_eq!(t.tick(), want, "NoFail over {inner:?}");
    }
    // RetryOnFail(p, 3): two failures restart it, the third is final.
    let mut t = Tree::new("skill root { processor: RetryOnFail(Serial, 3) children { F } }");
    assert_eq!([t.tick(), t.tick(), t.tick()], [R, R, F]);
    assert_eq!(t.count("root/F"), 3);
    let mut t = Tree::new("skill root { processor: RetryOnFail(Serial, 3) children { S } }");
    assert_eq!(t.tick(), S);
    // Timeout(p, 0.1 s) at 20 Hz: running at 0 and 0.05 s, failed at 0.1 s, `p` not ticked then.
    let mut t = Tree::new("skill root { processor: Timeout(Serial, 0.1 s) children { R } }");
    assert_eq!([t.tick(), t.tick(), t.tick()], [R, R, F]);
    assert_eq!(t.count("root/R"), 2, "the timed-out tick does not tick p");
    assert!(t.active().is_empty());
    for (inner, want) in [(S, S), (F, F)] {
        let mut t = Tree::new(&format!(
            "skill root {{ processor: Timeout(Serial, 0.1 s) children {{ {} }} }}",
            leaf(inner)
        ));
        assert_eq!(t.tick(), want, "Timeout over {inner:?}");
    }
    // Each try of a retried Timeout gets its own clock.
    let mut t = Tree::new(
        "skill root { processor: RetryOnFail(Timeout(Serial, 0.1 s), 2) children { R } }",
    );
    let got: Vec<Status> = (0..6).map(|_| t.tick()).collect();
    assert_eq!(got, [R, R, R, R, R, F]);
}

#[test]
fn a_timed_out_child_takes_its_held_contributions_with_it() {
    // Serial* holds the finished ConfigMotion while the Wait runs; the timeout ends both.
    let mut t =
        Tree::new("skill root { processor: Timeout(Serial*, 0.1 s) children { S, Wait(10 s) } }");
    assert_eq!(t.tick(), R);
    assert_eq!(t.active(), ["root/S/ConfigMotion"]);
    assert_eq!(t.tick(), R);
    assert_eq!(t.active(), ["root/S/ConfigMotion"]);
    assert_eq!(t.tick(), F);
    assert!(t.active().is_empty(), "{:?}", t.active());
}

#[test]
fn serial_with_memory_skips_what_succeeded() {
    let mut t = Tree::new("skill root { processor: Serial* children { S, Wait(0.1 s) } }");
    assert_eq!([t.tick(), t.tick(), t.tick()], [R, R, S]);
    assert_eq!(
        t.count("root/S"),
        1,
        "Serial* does not tick a finished child again"
    );
    let mut t = Tree::new("skill root { processor: Serial children { S, Wait(0.1 s) } }");
    assert_eq!([t.tick(), t.tick(), t.tick()], [R, R, S]);
    assert_eq!(t.count("root/S"), 3, "Serial ticks every child each tick");
}

#[test]
fn selector_with_memory_skips_what_failed() {
    let mut t = Tree::new("skill root { processor: Selector* children { F, Wait(0.1 s) } }");
    assert_eq!([t.tick(), t.tick(), t.tick()], [R, R, S]);
    assert_eq!(t.count("root/F"), 1);
    let mut t = Tree::new("skill root { processor: Selector children { F, Wait(0.1 s) } }");
    assert_eq!([t.tick(), t.tick(), t.tick()], [R, R, S]);
    assert_eq!(t.count("root/F"), 3);
}

#[test]
fn a_reactive_selector_halts_a_running_lower_priority_child() {
    // y runs; then x's pre-condition comes true and x preempts it.
    let world = "robot: { ee: g }\nobjects:\n  g: { id: 0, type: Gripper, size: [0.01, 0.01, 0.01] }\nscript:\n  - { at: 0.1, object: g, property: ForceNorm, value: 20 }\n";
    let mut t = Tree::with_world(
        "skill root { processor: Selector children { x, y } }
         skill x { params { g: Gripper } pre { property(> g[ForceNorm] 10 N) } children { ConfigMotion(k.z: 0 N/m) } }
         skill y { children { Wait(10 s) } }",
        world,
    );
    assert_eq!(t.tick(), R);
    let wait = t.ex.tree().find("root/y/Wait").unwrap();
    assert!(t.ex.memory().is_running(wait));
    t.state
        .forced
        .push((0, ebt_lang::sensed::Sensed::ForceNorm, 20.0));
    assert_eq!(t.tick(), S);
    assert!(
        !t.ex.memory().is_running(wait),
        "the preempted wait is halted"
    );
}

#[test]
fn pre_conditions_are_checked_only_when_a_skill_starts() {
    let mut t = Tree::new(
        "skill root { processor: Parallel children { hold } }
         skill hold { params { g: Gripper } pre { property(> g[ForceNorm] 10 N) } processor: Serial* children { ConfigMotion(x_off.z: 0.2 m), Wait(0.2 s) } }",
    );
    assert_eq!(t.tick(), K, "no force: skipped");
    t.state
        .forced
        .push((0, ebt_lang::sensed::Sensed::ForceNorm, 20.0));
    assert_eq!(t.tick(), R, "force: it starts");
    t.state.forced.clear();
    // The force is gone, yet the running skill goes on and its retreat stays in force.
    assert_eq!(t.tick(), R);
    assert_eq!(t.active(), ["root/hold/ConfigMotion"]);
    assert_eq!(t.tick(), R);
    assert_eq!(t.active(), ["root/hold/ConfigMotion"]);
    assert_eq!(t.tick(), R);
    assert_eq!(
        t.active(),
        ["root/hold/ConfigMotion"],
        "in force for the wait's whole 0.2 s"
    );
    assert_eq!(t.tick(), S, "0.2 s after it started, the wait succeeds");
    assert!(
        t.active().is_empty(),
        "the contribution ends with the skill"
    );
    assert_eq!(t.tick(), K, "restarted: pre-conditions checked again");
}

#[test]
fn post_conditions_turn_success_into_failure() {
    let mut t = Tree::new("skill root { children { F } }");
    assert_eq!(t.tick(), F);
}

#[test]
fn the_blackboard_rightmost_skill_wins() {
    let mut t = Tree::new(
        "skill root { processor: Serial children { setter(force: 60 N), setter(force: 40 N), reader } }
         skill setter { params { force: 0 N } children { ConfigMotion(c_F.x: force) } }
         skill reader { params { force: 0 N } children { ConfigMotion(c_F.z: force) } }",
    );
    assert_eq!(t.tick(), S);
    let slot =
        t.ex.tree()
            .keys()
            .iter()
            .position(|k| k == "force")
            .unwrap();
    assert_eq!(
        t.ex.blackboard()[slot],
        BlackboardValue::Num(40.0),
        "the later push wins"
    );
}

#[test]
fn contributions_merge_in_tick_order() {
    use ebt_motion::Config;
    let mut t = Tree::new(
        "skill root { processor: Parallel children { a, b } }
         skill a { children { ConfigMotion(k.z: 100 N/m, c_F.z: -80 N, A_F.x: 10 N, f_F.x: 2 Hz) } }
         skill b { children { ConfigMotion(k.z: 0 N/m, c_F.z: -20 N, A_F.x: 5 N, f_F.x: 1 Hz) } }",
    );
    assert_eq!(t.tick(), S);
    let base = Config::defaults(
        &t.world.robot.impedance(),
        Vector3::zeros(),
        UnitQuaternion::identity(),
    );
    let mut cfg = base.clone();
    let ee = EeState {
        x: Vector3::zeros(),
        v: Vector3::zeros(),
        q: UnitQuaternion::identity(),
        w: Vector3::zeros(),
    };
    let ctx = TickInput {
        world: &t.world,
        state: &t.state,
        ee: &ee,
        t: 0.0,
        tick_period: 0.05,
        settle_speed: 0.001,
        settle_time: 0.0,
    };
    t.ex.merge(&base, &ctx, &mut cfg);
    assert_eq!(cfg.k.z, 0.0, "the same parameter twice: the later wins");
    assert_eq!(
        cfg.k.x, t.world.robot.stiffness.x,
        "untouched parameters keep their defaults"
    );
    assert_eq!(
        cfg.c_f.z, -20.0,
        "a constant wrench set twice: the later wins"
    );
    assert_eq!(
        cfg.force_osc.len(),
        2,
        "oscillations sum: one term per contribution"
    );
}

#[test]
fn scene_graph_relations_follow_the_world() {
    let world = std::fs::read_to_string(crate::binary::root().join("worlds/block.yaml")).unwrap();
    let tree = |pre: &str| {
        let mut t = Tree::with_world(
            &format!(
                "skill root {{ params {{ robot: Robot, gripper: Gripper, block: Block, target: Cylinder, peg: Peg }} pre {{ {pre} }} children {{ S }} }}"
            ),
            &world,
        );
        t.tick()
    };
    assert_eq!(tree("relation(robot, hasA, gripper)"), S);
    assert_eq!(tree("relation(block, contain, target)"), S);
    assert_eq!(tree("relation(gripper, contain, peg)"), S);
    assert_eq!(
        tree("relation(block, hasA, target)"),
        K,
        "the edge is contain, not hasA"
    );
    assert_eq!(
        tree("relation(target, contain, block)"),
        K,
        "containment has a direction"
    );
    assert_eq!(
        tree(
            "isGrounded(block) isType(target, Cylinder) hasProperty(block, Material) property(= block[Material] \"steel\")"
        ),
        S
    );
    assert_eq!(tree("property(= block[Material] \"wood\")"), K);
    // Allen on the believed cuboids: the peg hangs from the gripper, overlapping it on z.
    assert_eq!(
        tree("relation(gripper, oz, peg) relation(block, dx, target)"),
        S
    );
}

//! The executor's own tests: the halt routine and the memory it clears, a run's
//! state apart from its tree, the slack of elapsed time. docs/semantics.md's rows
//! are tested through the library in tests/integration/semantics.rs.

use ebt_motion::{Config, EeState};
use ebt_world::{State, World};
use nalgebra::{UnitQuaternion, Vector3};

use crate::executor::{Executor, TickInput};
use crate::memory::{Preempted, Status};
use crate::node_id::NodeId;

const WORLD: &str =
    "robot: { ee: g }\nobjects:\n  g: { id: 0, type: Gripper, size: [0.01, 0.01, 0.01] }\n";

/// The executor of `skills` (rooted at `root`) in the one-gripper world.
fn built(skills: &str) -> (Executor, World) {
    let checked = ebt_lang::check_bytes(
        "t.skill",
        skills.as_bytes(),
        &ebt_lang::Options {
            skill: Some("root".into()),
            ..Default::default()
        },
    );
    assert!(checked.is_valid(), "{:?}", checked.diags);
    let mut sources = ebt_lang::SourceMap::default();
    let file = sources.add("w.yaml".into(), WORLD.into());
    let world = ebt_world::parse(file, WORLD, &[]).unwrap_or_else(|d| panic!("{}", d[0].message));
    let root = checked.program.root.unwrap();
    let ex = crate::build(&checked.program, root, &world).unwrap_or_else(|d| panic!("{:?}", d));
    (ex, world)
}

/// Ticks `ex` at time `t`, the end effector at rest.
fn tick(ex: &mut Executor, world: &World, t: f64) -> Status {
    let state = State::new(world);
    let ee = EeState {
        x: Vector3::zeros(),
        v: Vector3::zeros(),
        q: UnitQuaternion::identity(),
        w: Vector3::zeros(),
    };
    let ctx = TickInput {
        world,
        state: &state,
        ee: &ee,
        t,
        tick_period: 0.05,
        settle_speed: 0.001,
        settle_time: 0.0,
    };
    ex.tick(&ctx)
}

/// `root` runs two branches side by side, each a memory serial of a motion and a long wait.
const TWO_BRANCHES: &str = "
skill root { processor: Parallel children { a, b } }
skill a { processor: Serial* children { ConfigMotion(k.z: 0 N/m), Wait(100 s) } }
skill b { processor: Serial* children { ConfigMotion(k.x: 0 N/m), Wait(100 s) } }
";

fn id(ex: &Executor, path: &str) -> NodeId {
    ex.tree()
        .find(path)
        .unwrap_or_else(|| panic!("no node {path}"))
}

#[test]
fn node_ids_are_preorder_positions() {
    let (ex, _) = built(TWO_BRANCHES);
    let ids: Vec<u32> = ex.tree().ids().map(NodeId::get).collect();
    assert_eq!(ids, (0..7).collect::<Vec<_>>());
    assert_eq!(ex.tree().path(NodeId::ROOT), "root");
    assert_eq!(id(&ex, "root/b"), NodeId::new(4));
    assert_eq!(ex.tree().subtree(id(&ex, "root/a")), 1..4);
    assert_eq!(ex.tree().subtree(NodeId::ROOT), 0..7);
}

#[test]
fn a_halt_clears_its_subtree_and_nothing_else() {
    let (mut ex, world) = built(TWO_BRANCHES);
    assert_eq!(tick(&mut ex, &world, 0.0), Status::Running);
    let (a, b) = (id(&ex, "root/a"), id(&ex, "root/b"));
    let wait_a = id(&ex, "root/a/Wait");
    let mem = &mut ex.memory;
    // Each memory serial resumes at its wait; give every node state to clear.
    assert_eq!((mem.index[a.index()], mem.index[b.index()]), (1, 1));
    mem.tries.iter_mut().for_each(|t| *t = 2);
    mem.done.iter_mut().for_each(|d| *d = true);
    mem.halt(&ex.tree, a);
    for i in ex.tree.subtree(a) {
        assert!(!mem.running[i] && mem.index[i] == 0 && mem.tries[i] == 0 && !mem.done[i]);
    }
    assert!(!ex.memory.is_running(wait_a));
    for i in [0].into_iter().chain(ex.tree.subtree(b)) {
        assert!(
            ex.memory.done[i] && ex.memory.tries[i] == 2,
            "node {i} is not a's"
        );
    }
    assert!(ex.memory.is_running(b) && ex.memory.index[b.index()] == 1);
}

#[test]
fn a_preempting_child_halts_only_the_running_children_after_it() {
    let (mut ex, world) = built(TWO_BRANCHES);
    tick(&mut ex, &world, 0.0);
    let (a, b) = (id(&ex, "root/a"), id(&ex, "root/b"));
    let mem = &mut ex.memory;
    mem.running[a.index()] = false;
    mem.done[a.index()] = true;
    mem.halt_children(&ex.tree, NodeId::ROOT, Preempted::RunningFrom(0));
    // `a` was not running: its state stays; `b` was, and halts.
    assert!(mem.done[a.index()] && mem.index[a.index()] == 1);
    assert!(!mem.running[b.index()] && mem.index[b.index()] == 0);
    mem.halt_children(&ex.tree, NodeId::ROOT, Preempted::All);
    assert!(!mem.done[a.index()] && mem.index[a.index()] == 0);
}

#[test]
fn a_finished_node_forgets_its_progress_but_not_its_descendants() {
    let (mut ex, world) = built(TWO_BRANCHES);
    tick(&mut ex, &world, 0.0);
    let (a, b) = (id(&ex, "root/a"), id(&ex, "root/b"));
    let mem = &mut ex.memory;
    mem.done.iter_mut().for_each(|d| *d = true);
    mem.tries[0] = 1;
    mem.finish(&ex.tree, NodeId::ROOT);
    assert_eq!(mem.tries[0], 0);
    assert!(!mem.done[a.index()] && !mem.done[b.index()]);
    assert!(mem.done[a.index() + 1], "a grandchild keeps its flag");
    assert!(mem.running[a.index()] && mem.index[a.index()] == 1);
}

#[test]
fn a_wait_of_half_a_second_ends_on_the_tenth_period_of_a_summed_clock() {
    let (mut ex, world) = built(
        "skill root { processor: Serial children { w } }\nskill w { children { Wait(0.5 s) } }",
    );
    let wait = id(&ex, "root/w/Wait");
    let mut t = 0.0;
    for _ in 0..10 {
        assert_eq!(tick(&mut ex, &world, t), Status::Running);
        assert!(ex.clocked(), "a running wait is clocked");
        t += 0.05;
    }
    assert!(t < 0.5, "ten periods of 0.05 s sum to less than 0.5: {t:?}");
    assert_eq!(tick(&mut ex, &world, t), Status::Success);
    assert_eq!(ex.memory().times_ticked(wait), 11);
    assert!(!ex.clocked() && ex.memory().started[wait.index()].is_some());
}

#[test]
fn a_new_run_of_the_same_tree_starts_from_nothing() {
    let (mut ex, world) = built(TWO_BRANCHES);
    let mut first = Vec::new();
    for k in 0..3 {
        first.push(tick(&mut ex, &world, f64::from(k) * 0.05));
    }
    assert_eq!(ex.tick_count(), 3);
    // The tree of a run that has ticked starts a new run from nothing: the run
    // changed only its memory.
    let mut again = Executor::new(ex.tree().clone());
    assert_eq!(again.tick_count(), 0);
    assert!(again.tree().ids().all(|n| again.last_status(n).is_none()));
    let second: Vec<Status> = (0..3)
        .map(|k| tick(&mut again, &world, f64::from(k) * 0.05))
        .collect();
    assert_eq!(first, second);
    assert_eq!(ex.active(), again.active());
}

#[test]
fn the_merge_of_the_active_set_is_the_merge_of_those_members() {
    let (mut ex, world) = built(TWO_BRANCHES);
    tick(&mut ex, &world, 0.0);
    let state = State::new(&world);
    let ee = EeState {
        x: Vector3::zeros(),
        v: Vector3::zeros(),
        q: UnitQuaternion::identity(),
        w: Vector3::zeros(),
    };
    let ctx = TickInput {
        world: &world,
        state: &state,
        ee: &ee,
        t: 0.0,
        tick_period: 0.05,
        settle_speed: 0.001,
        settle_time: 0.0,
    };
    let base = Config::defaults(
        &world.robot.impedance(),
        Vector3::zeros(),
        UnitQuaternion::identity(),
    );
    let (mut merged, mut of) = (base.clone(), base.clone());
    let active = ex.active().to_vec();
    assert_eq!(active.len(), 2);
    ex.merge(&base, &ctx, &mut merged);
    ex.merge_of(&active, &base, &ctx, &mut of);
    assert_eq!((merged.k.x, merged.k.z), (0.0, 0.0));
    assert_eq!((of.k, of.k.z), (merged.k, merged.k.z));
    let alone = [active[0]];
    ex.merge_of(&alone, &base, &ctx, &mut of);
    assert_eq!(of.k.z, 0.0);
    assert_ne!(of.k.x, 0.0, "the other member's setting is not in force");
}

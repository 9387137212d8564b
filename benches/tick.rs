//! Tick cost of the paper's Fig. 6 tree, physics excluded, with the synthetic
//! signal of shared/spec/performance.md; then tick cost against tree size, and
//! the heap allocations made while ticking.
//!
//! `cargo bench --bench tick` prints ns per tick for one process; run it five
//! times and take the median (docs/performance.md).

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

use ebt_exec::{Executor, NodeId, TickInput};
use ebt_motion::{Config, EeState};
use ebt_world::{State, World};
use nalgebra::{Isometry3, UnitQuaternion, Vector3};

/// Counts every allocation, to show that a tick in steady state makes none.
struct Counting;
static ALLOCATIONS: AtomicU64 = AtomicU64::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// The synthetic scene. The gripper is a point (no size); the windows' boxes are set
/// below to the signal's thresholds exactly, so the tree's Allen relations switch
/// where the peers' comparisons do (`z < 0.005`, `|x| < 0.001`, ...), to the last bit.
const WORLD: &str = "
robot: { ee: gripper, tolerance: 1e-300 }
objects:
  target: { id: 1, type: Cylinder }
  seat: { id: -1, type: Region }
  approach_zone: { id: -1, type: Region }
  far_zone: { id: -1, type: Region }
  gripper: { id: 2, type: Gripper, position: [0, 0, 0.2] }
";

/// The windows, per axis (min, max): Push when |x|, |y| < 1 mm; Done when z < 5 mm;
/// Shake when z < 4 cm; CheckCollision when z > 8 cm.
fn windows(world: &World, state: &mut State) {
    let wide = (-1.0, 1.0);
    for (name, z) in [
        ("target", wide),
        ("seat", (-1.0, 0.005)),
        ("approach_zone", (-1.0, 0.04)),
        ("far_zone", (0.08, 10.0)),
    ] {
        let o = world.find(name).expect("the bench world has it");
        let xy = if name == "target" {
            (-0.001, 0.001)
        } else {
            wide
        };
        state.boxes[o] = [xy, xy, z];
    }
}

fn load(skills: &str, skill: Option<&str>) -> (Executor, World) {
    let checked = ebt_lang::check_bytes(
        "bench.skill",
        skills.as_bytes(),
        &ebt_lang::Options {
            skill: skill.map(String::from),
            ..Default::default()
        },
    );
    assert!(
        checked.is_valid(),
        "{:?}",
        checked.diags.iter().map(|d| &d.message).collect::<Vec<_>>()
    );
    let mut sources = ebt_lang::SourceMap::default();
    let file = sources.add("bench.yaml".into(), WORLD.into());
    let world = ebt_world::parse(file, WORLD, &[]).unwrap_or_else(|d| panic!("{}", d[0].message));
    let root = checked.program.root.expect("a root");
    let ex = ebt_exec::build(&checked.program, root, &world)
        .unwrap_or_else(|d| panic!("{}", d[0].message));
    (ex, world)
}

fn node(ex: &Executor, path: &str) -> NodeId {
    ex.tree()
        .find(path)
        .unwrap_or_else(|| panic!("no node {path}"))
}

struct Signal {
    err: f64,
}

impl Signal {
    /// The world at tick `t`: gripper offset (x, y, z) and the contact force norm.
    fn at(&mut self, t: u64) -> (Vector3<f64>, f64) {
        let m = t % 1000;
        if m == 0 {
            self.err = 0.01;
        }
        let z = 0.2 * (1.0 - m as f64 / 1000.0);
        let f = if t % 300 < 20 {
            15.0
        } else {
            2.0 + 0.001 * (t % 7) as f64
        };
        (Vector3::new(self.err, -self.err, z), f)
    }
}

/// A tree ticked at 20 Hz under the synthetic signal, physics excluded: the scene
/// it senses, the configuration merged each tick.
struct Bench<'w> {
    world: &'w World,
    state: State,
    base: Config,
    cfg: Config,
    ee: EeState,
    signal: Signal,
}

impl<'w> Bench<'w> {
    fn new(world: &'w World) -> Bench<'w> {
        let mut state = State::new(world);
        windows(world, &mut state);
        let base = Config::defaults(
            &world.robot.impedance(),
            Vector3::zeros(),
            UnitQuaternion::identity(),
        );
        // The end effector never settles: MotionCtrl runs on every tick, as in the peers' runs.
        let ee = EeState {
            x: Vector3::zeros(),
            v: Vector3::new(0.0, 0.0, 1.0),
            q: UnitQuaternion::identity(),
            w: Vector3::zeros(),
        };
        Bench {
            world,
            state,
            cfg: base.clone(),
            base,
            ee,
            signal: Signal { err: 0.01 },
        }
    }

    /// Tick `t`: the signal moves the gripper and sets the force, then `ex` ticks and merges.
    fn tick(&mut self, ex: &mut Executor, t: u64) {
        let (p, f) = self.signal.at(t);
        self.state
            .move_ee(self.world, Isometry3::translation(p.x, p.y, p.z));
        self.state.force = Vector3::new(0.0, 0.0, f);
        let ctx = TickInput {
            world: self.world,
            state: &self.state,
            ee: &self.ee,
            t: t as f64 * 0.05,
            tick_period: 0.05,
            settle_speed: 0.001,
            settle_time: 0.0,
        };
        ex.tick(&ctx);
        ex.merge(&self.base, &ctx, &mut self.cfg);
    }
}

/// The Fig. 6 actions, by path, with how often the peers tick each in 1,000,000 ticks.
const FIG6_ACTIONS: [(&str, &str, u64); 7] = [
    (
        "done",
        "insert_piston/behaviours/base/done/ConfigMotion",
        24_000,
    ),
    (
        "push",
        "insert_piston/behaviours/base/push/ConfigMotion",
        972_000,
    ),
    (
        "align",
        "insert_piston/behaviours/base/align/ConfigMotion",
        4_000,
    ),
    (
        "shake",
        "insert_piston/behaviours/shake/ConfigMotion",
        13_340,
    ),
    (
        "retreat",
        "insert_piston/behaviours/check_collision/ConfigMotion",
        2_334,
    ),
    (
        "wait",
        "insert_piston/behaviours/check_collision/Wait",
        116_700,
    ),
    ("motion", "insert_piston/MotionCtrl", 1_000_000),
];

fn fig6() {
    // The shipped tree, with the signal's 50-tick hold: Wait(2.45 s) is ticked 50 times at 20 Hz.
    let src = std::fs::read_to_string("skills/insert.skill")
        .expect("run from the project root")
        .replace("Wait(5 s)", "Wait(2.45 s)");
    let (mut ex, world) = load(&src, None);
    let ids: Vec<NodeId> = FIG6_ACTIONS.iter().map(|(_, p, _)| node(&ex, p)).collect();
    let align = ids[2];
    let mut bench = Bench::new(&world);
    // Each tick that aligns halves the misalignment, as the peers' signal does.
    let mut run = |ex: &mut Executor, from: u64, to: u64| {
        for t in from..to {
            let before = ex.memory().times_ticked(align);
            bench.tick(ex, t);
            if ex.memory().times_ticked(align) > before {
                bench.signal.err /= 2.0;
            }
        }
    };
    run(&mut ex, 0, 30_000);
    let start_counts: Vec<u64> = ids.iter().map(|&i| ex.memory().times_ticked(i)).collect();
    let allocs = ALLOCATIONS.load(Ordering::Relaxed);
    let clock = Instant::now();
    run(&mut ex, 30_000, 1_030_000);
    let elapsed = clock.elapsed();
    let allocs = ALLOCATIONS.load(Ordering::Relaxed) - allocs;
    let mut same = true;
    let mut line = String::new();
    for (k, (name, _, want)) in FIG6_ACTIONS.iter().enumerate() {
        let got = ex.memory().times_ticked(ids[k]) - start_counts[k];
        same &= got == *want;
        line.push_str(&format!(" {name} {got}"));
    }
    println!(
        "fig6: {:.1} ns/tick over 1,000,000 ticks ({} nodes); heap allocations while ticking: {allocs}",
        elapsed.as_nanos() as f64 / 1e6,
        ex.tree().len()
    );
    println!(
        "fig6 counts:{line} ({})",
        if same {
            "the peers' counts"
        } else {
            "NOT the peers' counts"
        }
    );
    assert!(same, "a run with other counts is not the same work");
}

/// A cooperative parallel of `branches` optional motion branches, each a skill with
/// a pre-condition and a ConfigMotion: 2 nodes per branch, plus the root and MotionCtrl.
fn sized(branches: usize) {
    let mut src = String::from(
        "skill root { params { gripper: Gripper, approach_zone: Region } processor: Parallel children { ",
    );
    for i in 0..branches {
        src.push_str(&format!("b{i}, "));
    }
    src.push_str("MotionCtrl } }\n");
    for i in 0..branches {
        let rel = ["dz", "dx", "oz", "pz"][i % 4];
        src.push_str(&format!(
            "skill b{i} {{ params {{ gripper: Gripper, approach_zone: Region }} pre {{ relation(approach_zone, {rel}, gripper) }} children {{ ConfigMotion(k.z: {} N/m, A_F.x: 1 N, f_F.x: 1 Hz) }} }}\n",
            i % 500
        ));
    }
    let (mut ex, world) = load(&src, Some("root"));
    let mut bench = Bench::new(&world);
    let ticks = (2_000_000 / ex.tree().len()).max(200) as u64;
    let mut go = |ex: &mut Executor, n: u64| {
        for t in 0..n {
            bench.tick(ex, t);
        }
    };
    go(&mut ex, ticks / 10);
    let clock = Instant::now();
    go(&mut ex, ticks);
    let ns = clock.elapsed().as_nanos() as f64 / ticks as f64;
    println!(
        "size {:>6} nodes: {:>10.1} ns/tick, {:.2} ns/node",
        ex.tree().len(),
        ns,
        ns / ex.tree().len() as f64
    );
}

fn main() {
    // `cargo bench` passes `--bench`; this harness takes no options.
    fig6();
    for branches in [4, 49, 499, 4999] {
        sized(branches);
    }
}

//! The contact runtime on the block and piston worlds: real-time factor, and the cost of the
//! interpreter and motion generator over stepping the same rapier scene bare.
//! `cargo bench --bench physics`; run from the project root.

use std::time::Instant;

use ebt_motion::{Command, EeState};
use ebt_sim::{Runtime, Sensing};
use nalgebra::Vector3;

/// Passes steps through to rapier and keeps the commands, to replay them bare.
struct Recorder<R: Runtime> {
    inner: R,
    commands: Vec<(Command, Vector3<f64>, Vector3<f64>, f64)>,
}

impl<R: Runtime> Runtime for Recorder<R> {
    fn start(&self) -> EeState {
        self.inner.start()
    }
    fn at_rest(&self) -> bool {
        self.inner.at_rest()
    }
    fn pose_of(&self, object: usize) -> Option<nalgebra::Isometry3<f64>> {
        self.inner.pose_of(object)
    }
    fn step(&mut self, cmd: &Command, f_d: &Vector3<f64>, t_d: &Vector3<f64>, dt: f64) -> Sensing {
        self.commands.push((*cmd, *f_d, *t_d, dt));
        self.inner.step(cmd, f_d, t_d, dt)
    }
}

/// One measured scenario: a skill on a world, with overrides and a seed.
struct Scenario {
    name: &'static str,
    skill: &'static str,
    world: &'static str,
    sets: &'static [&'static str],
    seed: u64,
    max_time: f64,
    outcome: ebt_sim::Outcome,
}

fn main() {
    use ebt_sim::Outcome;
    let scenarios = [
        // The peg lands 6 mm off the hole and stays on the block: contact for the whole run.
        Scenario {
            name: "block world, peg resting on the block",
            skill: "skills/insert.skill",
            world: "worlds/block.yaml",
            sets: &["block.error.position.x=6mm"],
            seed: 0,
            max_time: 30.0,
            outcome: Outcome::Timeout,
        },
        // C inserts 1.5 mm off with the rod swinging 0.3 rad. Before the operating point
        // the rod struck the deck here; at its slower pace it no longer does.
        Scenario {
            name: "piston world, experiment C, the rod swinging",
            skill: "skills/insert_c.skill",
            world: "worlds/piston.yaml",
            sets: &["misalignment=1.5mm", "swing=0.3"],
            seed: 5,
            max_time: 40.0,
            outcome: Outcome::Success,
        },
        // The piston stands on the deck 3 mm off the bore for the whole run: contact all along.
        Scenario {
            name: "piston world, experiment A stuck on the deck",
            skill: "skills/insert_a.skill",
            world: "worlds/piston.yaml",
            sets: &["misalignment=3mm", "swing=0"],
            seed: 1,
            max_time: 30.0,
            outcome: Outcome::Timeout,
        },
        // The piston stands on the deck 6 mm off the bore under Push and Shake (a row-B
        // time-out), against the bore's wedges and against its round surface (issue 30;
        // the world's own surface is round since the operating point, so both are named).
        // It lands at about 10 s (Align's 2 s pace, then Push at 40 mm/s): 20 s in all.
        Scenario {
            name: "piston world, B landing, then on the deck under Shake, wedges",
            skill: "skills/insert_b.skill",
            world: "worlds/piston.yaml",
            sets: &["misalignment=6mm", "block.body.surface=wedges"],
            seed: 0,
            max_time: 20.0,
            outcome: Outcome::Timeout,
        },
        Scenario {
            name: "piston world, B landing, then on the deck under Shake, round bore",
            skill: "skills/insert_b.skill",
            world: "worlds/piston.yaml",
            sets: &["misalignment=6mm", "block.body.surface=round"],
            seed: 0,
            max_time: 20.0,
            outcome: Outcome::Timeout,
        },
    ];
    for s in &scenarios {
        measure(s);
    }
}

fn measure(s: &Scenario) {
    let sets: Vec<String> = s.sets.iter().map(ToString::to_string).collect();
    let text = std::fs::read_to_string(s.world).expect("run from the project root");
    let mut sources = ebt_lang::SourceMap::default();
    let file = sources.add(s.world.into(), text.clone().into());
    let world = ebt_world::parse_seeded(file, &text, &sets, s.seed)
        .unwrap_or_else(|d| panic!("{}", d[0].message));
    let checked = ebt_lang::check_path(std::path::Path::new(s.skill), &Default::default());
    let root = checked.program.root.expect("the skill has a root");
    let mut full = Vec::new();
    let mut bare = Vec::new();
    let mut simulated = 0.0;
    let mut steps = 0;
    for _ in 0..5 {
        let mut ex = ebt_exec::build(&checked.program, root, &world).expect("grounds");
        let mut rt = ebt_sim::Rapier::new(&world).expect("simulable");
        let t = Instant::now();
        let r = ebt_sim::run(&mut ex, &world, &mut rt, s.max_time, false, &mut |_| {});
        full.push(t.elapsed().as_secs_f64());
        assert_eq!(r.outcome, s.outcome, "{}: {}", s.name, r.reason);
        // Record the commands of one run, then replay them on a fresh scene: the same
        // contacts, the same steps, no tree and no motion generator.
        let mut rec = Recorder {
            inner: ebt_sim::Rapier::new(&world).expect("simulable"),
            commands: Vec::new(),
        };
        let mut ex = ebt_exec::build(&checked.program, root, &world).expect("grounds");
        ebt_sim::run(&mut ex, &world, &mut rec, s.max_time, false, &mut |_| {});
        let mut rt = ebt_sim::Rapier::new(&world).expect("simulable");
        let t = Instant::now();
        for (cmd, f, tq, dt) in &rec.commands {
            rt.step(cmd, f, tq, *dt);
        }
        bare.push(t.elapsed().as_secs_f64());
        steps = rec.commands.len();
        simulated = rec.commands.iter().map(|c| c.3).sum::<f64>();
    }
    full.sort_by(f64::total_cmp);
    bare.sort_by(f64::total_cmp);
    let (f, b) = (full[2], bare[2]);
    println!(
        "{}: {simulated:.2} s simulated, {steps} steps, median of 5:",
        s.name
    );
    println!(
        "  ebt run: {f:.3} s wall, real-time factor {:.1}",
        simulated / f
    );
    println!(
        "  bare rapier stepping: {b:.3} s wall, {:.0} steps/s",
        steps as f64 / b
    );
    println!("  overhead ratio run / bare: {:.3}", f / b);
}

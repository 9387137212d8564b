//! The contact runtime on the block world: real-time factor, and the cost of the
//! interpreter and motion generator over stepping the same rapier scene bare.
//! `cargo bench --bench physics`; run from the project root.

use std::time::Instant;

use ebt::motion::mg::{Command, EeState};
use ebt::runtime::{Runtime, Sensing};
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
    fn step(&mut self, cmd: &Command, f_d: &Vector3<f64>, t_d: &Vector3<f64>, dt: f64) -> Sensing {
        self.commands.push((*cmd, *f_d, *t_d, dt));
        self.inner.step(cmd, f_d, t_d, dt)
    }
}

fn main() {
    // The peg lands 6 mm off the hole and stays on the block: contact for the whole run.
    let sets = vec!["block.error.position.x=6mm".to_string()];
    let text = std::fs::read_to_string("worlds/block.yaml").expect("run from the project root");
    let mut sources = ebt::diag::SourceMap::default();
    let file = sources.add("block.yaml".into(), text.clone().into());
    let world =
        ebt::world::file::parse(file, &text, &sets).unwrap_or_else(|d| panic!("{}", d[0].message));
    let checked = ebt::check::check_path(
        std::path::Path::new("skills/insert.skill"),
        &Default::default(),
    );
    let root = checked.program.root.expect("insert.skill has a root");
    let sim_time = 30.0;
    let steps = (sim_time * world.robot.controller_rate) as usize;
    let mut full = Vec::new();
    let mut bare = Vec::new();
    for _ in 0..5 {
        let mut ex = ebt::exec::build(&checked.program, root, &world).expect("grounds");
        let mut rt = ebt::runtime::rapier::Rapier::new(&world).expect("simulable");
        let t = Instant::now();
        let r = ebt::sim::run(&mut ex, &world, &mut rt, sim_time, &mut |_| {});
        full.push(t.elapsed().as_secs_f64());
        assert_eq!(
            r.outcome,
            ebt::sim::Outcome::Timeout,
            "the peg must stay on the block"
        );
        // Record the commands of one run, then replay them on a fresh scene: the same
        // contacts, the same steps, no tree and no motion generator.
        let mut rec = Recorder {
            inner: ebt::runtime::rapier::Rapier::new(&world).expect("simulable"),
            commands: Vec::with_capacity(steps),
        };
        let mut ex = ebt::exec::build(&checked.program, root, &world).expect("grounds");
        ebt::sim::run(&mut ex, &world, &mut rec, sim_time, &mut |_| {});
        let mut rt = ebt::runtime::rapier::Rapier::new(&world).expect("simulable");
        let t = Instant::now();
        for (cmd, f, tq, dt) in &rec.commands {
            rt.step(cmd, f, tq, *dt);
        }
        bare.push(t.elapsed().as_secs_f64());
    }
    full.sort_by(f64::total_cmp);
    bare.sort_by(f64::total_cmp);
    let (f, b) = (full[2], bare[2]);
    println!("block world, {sim_time} s simulated, {steps} steps, median of 5:");
    println!(
        "  ebt run: {f:.3} s wall, real-time factor {:.1}",
        sim_time / f
    );
    println!(
        "  bare rapier stepping: {b:.3} s wall, {:.0} steps/s",
        steps as f64 / b
    );
    println!("  overhead ratio run / bare: {:.3}", f / b);
}

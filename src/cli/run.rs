//! `ebt run FILE --world W`: execute the root skill against a world.

use std::path::PathBuf;

use ebt_sim::{Outcome as RunOutcome, RunSummary, RuntimeKind};

use super::OutputFormat;
use super::error::{Exit, Outcome};
use super::output::{print_diagnostics, print_json};

#[derive(clap::Args, Debug)]
pub(crate) struct RunArgs {
    /// The skill file whose root skill runs.
    file: PathBuf,
    /// The world file (YAML): the scene, the robot, and what the script does.
    #[arg(long, value_name = "WORLD")]
    world: PathBuf,
    /// The root skill, when a file has several candidates.
    #[arg(long, value_name = "NAME")]
    skill: Option<String>,
    /// Override a world value: `--set robot.mass=2`, `--set block.error.position.x=1.5mm`.
    /// A bare number is SI (m, kg, rad, N, s); a unit must fit the key's dimension, and
    /// a bare number for a key the world writes in another unit (mm) is warned of.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    sets: Vec<String>,
    /// Seed of the world's `random:` values (the piston world's misalignment, start
    /// direction, swing), under either runtime; the runtimes draw nothing of their own.
    #[arg(long, value_name = "N", default_value_t = 0)]
    seed: u64,
    /// What moves the end effector.
    #[arg(long, value_enum, default_value_t = RuntimeKind::Rapier)]
    runtime: RuntimeKind,
    /// Simulated time before the run times out: a bare number is seconds (`40`), or
    /// give a unit (`40s`, `500ms`) (default: the world's `robot.max_time`).
    #[arg(long, value_name = "SECONDS", allow_hyphen_values = true, value_parser = super::seconds)]
    max_time: Option<f64>,
    /// Write one row per tick to OUT.csv, OUT.jsonl for JSON lines, or OUT.mcap for
    /// Foxglove and Rerun (poses, wrench, twist, the MG's configuration, node statuses, the scene).
    #[arg(long, value_name = "OUT")]
    trace: Option<PathBuf>,
    /// Decimals of the numbers of a CSV or JSON-lines trace (0 to 17); by default
    /// each is written in the shortest form that reads back as the same double.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u8).range(0..=17))]
    precision: Option<u8>,
    /// Draw the run as an SVG in the manner of the paper's Fig. 8: the x, y, z error to
    /// the goal's target and the force norm over time, the active primitives as bars.
    #[arg(long, value_name = "OUT.svg")]
    plot: Option<PathBuf>,
    /// How results are printed on stdout: for people, or one JSON document.
    #[arg(long, value_enum, default_value_t = OutputFormat::Human)]
    pub(crate) format: OutputFormat,
}

pub(crate) fn run(a: &RunArgs, limit: u64) -> Outcome {
    // The warnings go to stderr before the run starts, as the checker found them.
    let print_warnings = &mut |w: &ebt_api::Diagnostics| print_diagnostics(&w.sources, &w.diags);
    let request = ebt_api::RunRequest {
        file: a.file.clone(),
        world: a.world.clone(),
        skill: a.skill.clone(),
        sets: a.sets.clone(),
        warn_bare_numbers: true,
        seed: a.seed,
        runtime: a.runtime,
        max_time: a.max_time,
        trace: a.trace.clone(),
        precision: a.precision,
        plot: a.plot.clone(),
        max_file_bytes: limit,
    };
    let run = ebt_api::run(&request, print_warnings)?;
    let report = &run.report;
    match a.format {
        OutputFormat::Human => print_human(report),
        OutputFormat::Json => print_json(&RunSummary::new(report, a.runtime, a.seed), false),
    }
    Ok(match report.outcome {
        RunOutcome::Success => Exit::Success,
        _ => Exit::Failed,
    })
}

/// The outcome line, the goal's verdict and each contact's first touch.
fn print_human(report: &ebt_sim::Report) {
    let p = report.final_position;
    outln!(
        "{}: {} after {:.3} s ({} ticks); final position [{:.4}, {:.4}, {:.4}] m; max force {:.2} N",
        report.outcome.name(),
        report.explanation(),
        report.sim_time,
        report.ticks,
        p.x,
        p.y,
        p.z,
        report.max_force
    );
    if let Some(v) = &report.goal {
        let met = if v.met { "met" } else { "not met" };
        outln!("goal {met}: {v} (true poses)");
    }
    for (name, when) in &report.contacts {
        match when {
            Some(t) => outln!("contact {name}: first at {t:.3} s"),
            None => outln!("contact {name}: never"),
        }
    }
}

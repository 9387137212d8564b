//! `ebt run FILE --world W`: execute the root skill against a world.

use std::path::PathBuf;

use ebt_sim::{Outcome as RunOutcome, RunSummary, RuntimeKind};

use super::OutputFormat;
use super::error::{Error, Exit, Outcome};
use super::output::{print_diagnostics, print_json};
use super::robot::{RobotArgs, Signals, signal_name};

/// What moves the end effector: a simulation, or a robot over ROS 2.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum RuntimeArg {
    /// Contact physics (rapier3d-f64): the MG drives a body that holds the workpiece.
    Rapier,
    /// The motion generator in free space, without contacts.
    Free,
    /// A robot's Cartesian compliance controller over ROS 2 (docs/ros2.md).
    Ros2,
}

impl RuntimeArg {
    /// The simulation it names; none for a robot.
    fn simulated(self) -> Option<RuntimeKind> {
        match self {
            RuntimeArg::Rapier => Some(RuntimeKind::Rapier),
            RuntimeArg::Free => Some(RuntimeKind::Free),
            RuntimeArg::Ros2 => None,
        }
    }
}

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
    /// What moves the end effector: contact physics, free space, or a robot over ROS 2.
    #[arg(long, value_enum, default_value_t = RuntimeArg::Rapier)]
    runtime: RuntimeArg,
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
    #[command(flatten)]
    robot: RobotArgs,
}

pub(crate) fn run(a: &RunArgs, limit: u64) -> Outcome {
    let simulated = a.runtime.simulated();
    if let (Some(_), Some(flag)) = (simulated, a.robot.given()) {
        return Err(Error::invalid(format!(
            "{flag} sets how ebt reaches a robot: it applies to `--runtime ros2` only"
        )));
    }
    let request = ebt_api::RunRequest {
        file: a.file.clone(),
        world: a.world.clone(),
        skill: a.skill.clone(),
        sets: a.sets.clone(),
        warn_bare_numbers: true,
        seed: a.seed,
        runtime: simulated.unwrap_or_default(),
        robot: match simulated {
            Some(_) => None,
            None => Some(a.robot.options().map_err(Error::invalid)?),
        },
        max_time: a.max_time,
        trace: a.trace.clone(),
        precision: a.precision,
        plot: a.plot.clone(),
        max_file_bytes: limit,
    };
    let run = match simulated {
        Some(_) => {
            // The warnings go to stderr before the run starts, as the checker found them.
            let print_warnings =
                &mut |w: &ebt_api::Diagnostics| print_diagnostics(&w.sources, &w.diags);
            ebt_api::run(&request, print_warnings)?
        }
        None => on_robot(&request)?,
    };
    let report = &run.report;
    let name = simulated.map_or("ros2", RuntimeKind::name);
    match a.format {
        OutputFormat::Human => print_human(report, run.timing.as_ref()),
        OutputFormat::Json => match &run.timing {
            Some(t) => print_json(&ebt_api::RobotRun::new(report, a.seed, t), false),
            None => print_json(&RunSummary::named(report, name, a.seed), false),
        },
    }
    Ok(match report.outcome {
        RunOutcome::Success => Exit::Success,
        _ => Exit::Failed,
    })
}

/// The run on a robot: SIGINT and SIGTERM stop it with a hold (exit 130, 143); a
/// robot that cannot be reached or goes silent ends it with exit 3.
fn on_robot(request: &ebt_api::RunRequest) -> Result<ebt_api::RunReport, Error> {
    let signals = Signals::listen()
        .map_err(|e| Error::invalid(format!("cannot listen for SIGINT and SIGTERM: {e}")))?;
    let mut observer = Observer(signals.clone());
    match ebt_api::run_observed(request, &mut observer) {
        Err(ebt_api::Error::Stopped) => {
            let sig = signals.heard().unwrap_or(signal_hook::consts::SIGINT);
            Err(Error::robot(
                format!(
                    "stopped by {}: the robot, once reached, was left holding at its measured pose with zero wrench",
                    signal_name(sig)
                ),
                128 + sig,
            ))
        }
        Err(e @ ebt_api::Error::Robot(_)) => Err(Error::robot(e.to_string(), 3)),
        Err(e) => Err(e.into()),
        Ok(run) => {
            eprintln!(
                "ebt: the run ended ({}): the robot holds at its measured pose with zero wrench",
                run.report.outcome.name()
            );
            Ok(run)
        }
    }
}

/// Prints the warnings before the run, and stops it on a signal.
struct Observer(Signals);

impl ebt_api::RunObserver for Observer {
    fn warnings(&mut self, w: &ebt_api::Diagnostics) {
        print_diagnostics(&w.sources, &w.diags);
    }

    fn stop(&self) -> bool {
        self.0.heard().is_some()
    }
}

/// The outcome line, the goal's verdict and each contact's first touch.
fn print_human(report: &ebt_sim::Report, timing: Option<&ebt_ros2::Timing>) {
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
    if let Some(t) = timing {
        let us = |q: f64| t.quantile(q).map_or(0.0, |d| d.as_secs_f64() * 1e6);
        outln!(
            "targets: {} published, latency median {:.0} us, p99 {:.0} us, {} late",
            t.count(),
            us(0.5),
            us(0.99),
            t.late()
        );
    }
}

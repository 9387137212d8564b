//! `ebt run`: the root skill executed against a world.

use std::path::PathBuf;

use ebt_sim::RuntimeKind;

use crate::error::{Diagnostics, Error};
use crate::load::{build_exec, checked_root, load_world, refuse_max_time, runtime};
use crate::trace::Outputs;

/// What to run.
#[derive(Debug, Clone)]
pub struct RunRequest {
    /// The skill file whose root skill runs.
    pub file: PathBuf,
    /// The world file (YAML).
    pub world: PathBuf,
    /// The root skill, when the file has several candidates.
    pub skill: Option<String>,
    /// World overrides, `KEY=VALUE` as `--set` takes them.
    pub sets: Vec<String>,
    /// Warn of a bare number in `sets` for a key the world writes in another unit
    /// (a person typed `misalignment=2` and may have meant mm). A program that
    /// passes SI on purpose (the Python bindings) turns it off.
    pub warn_bare_numbers: bool,
    /// Seed of the world's random values.
    pub seed: u64,
    /// What moves the end effector in simulation.
    pub runtime: RuntimeKind,
    /// Drive a robot over ROS 2 instead of simulating (`--runtime ros2`): its settings.
    pub robot: Option<ebt_ros2::Options>,
    /// Simulated seconds before the run times out (default: the world's `robot.max_time`).
    pub max_time: Option<f64>,
    /// Write one row per tick here: `.csv`, `.jsonl` or `.mcap`.
    pub trace: Option<PathBuf>,
    /// Decimals of a CSV or JSON-lines trace's numbers; `None`: every bit (the
    /// shortest decimal that reads back as the same double).
    pub precision: Option<u8>,
    /// Draw the run here as an SVG (the paper's Fig. 8).
    pub plot: Option<PathBuf>,
    /// The largest input file read, in bytes.
    pub max_file_bytes: u64,
}

/// A run's account.
#[derive(Debug)]
pub struct RunReport {
    /// How the run went.
    pub report: ebt_sim::Report,
    /// The input's warnings (the checker's and the world's).
    pub warnings: Diagnostics,
    /// On a robot: how punctually the targets went out.
    pub timing: Option<ebt_ros2::Timing>,
}

/// Checks the file, loads the world, builds the tree in it and runs it, writing
/// the trace and the plot if asked for. `on_warnings` hears the input's warnings
/// (the checker's and the world's) as soon as the tree is built, before the run:
/// a long run, or one on a robot, should not keep them until it ends.
pub fn run(
    request: &RunRequest,
    on_warnings: &mut dyn FnMut(&Diagnostics),
) -> Result<RunReport, Error> {
    run_observed(request, &mut Warnings(on_warnings))
}

/// What a caller of [`run_observed`] hears while the run goes, and how it stops it.
pub trait RunObserver {
    /// The input's warnings, as soon as the tree is built, before the run.
    fn warnings(&mut self, warnings: &Diagnostics) {
        let _ = warnings;
    }
    /// Each tick's row, after the trace file (if any) has it.
    fn row(&mut self, row: &ebt_sim::Row<'_>) {
        let _ = row;
    }
    /// Asked before every tick: `true` ends the run there, as [`Error::Stopped`].
    fn stop(&self) -> bool {
        false
    }
}

/// [`run`]'s observer: only the warnings.
struct Warnings<'a>(&'a mut dyn FnMut(&Diagnostics));

impl RunObserver for Warnings<'_> {
    fn warnings(&mut self, warnings: &Diagnostics) {
        (self.0)(warnings);
    }
}

/// [`run`], with an observer that sees every row and may stop the run (a Python
/// caller collecting the trace in memory, Ctrl-C).
pub fn run_observed(
    request: &RunRequest,
    observer: &mut dyn RunObserver,
) -> Result<RunReport, Error> {
    refuse_outputs(request)?;
    refuse_max_time(request.max_time)?;
    let limit = request.max_file_bytes;
    let (mut checked, root) = checked_root(&request.file, &request.skill, limit)?;
    let world = load_world(
        &request.world,
        &request.sets,
        request.seed,
        limit,
        request.warn_bare_numbers,
        &mut checked,
    )?;
    if let Some(opts) = &request.robot {
        return on_robot(request, opts, world, checked, root, observer);
    }
    let runtime = runtime(request.runtime, &world, &mut checked)?;
    let (mut exec, warnings) = build_exec(&mut checked, root, &world)?;
    observer.warnings(&warnings);
    let report = simulate(request, &mut exec, &world, runtime, observer)?;
    Ok(RunReport {
        report,
        warnings,
        timing: None,
    })
}

/// The run on a robot: the tree built in the world's scene, the robot reached
/// before the run, each tick's statuses published, the run stopped as soon as
/// the robot goes silent.
fn on_robot(
    request: &RunRequest,
    opts: &ebt_ros2::Options,
    mut world: ebt_world::World,
    mut checked: ebt_lang::Checked,
    root: ebt_lang::SkillId,
    observer: &mut dyn RunObserver,
) -> Result<RunReport, Error> {
    // The robot's controller steps at the bridge's rate; the tree at the world's tick rate.
    world.robot.controller_rate = opts.rate;
    let (mut exec, warnings) = build_exec(&mut checked, root, &world)?;
    observer.warnings(&warnings);
    let stop = || observer.stop();
    let (ros2, bridge) = ebt_ros2::Ros2::connect(&world, opts, &stop).map_err(|e| match e {
        ebt_ros2::Ros2Error::Interrupted => Error::Stopped,
        e if e.is_usage() => Error::refused(e.to_string()),
        e => Error::Robot(e),
    })?;
    let mut watched = Watched {
        inner: observer,
        bridge: &bridge,
    };
    let ran = simulate(request, &mut exec, &world, Box::new(ros2), &mut watched);
    if let Some(lost) = bridge.lost() {
        return Err(Error::Robot(lost));
    }
    Ok(RunReport {
        report: ran?,
        warnings,
        timing: Some(bridge.timing()),
    })
}

/// `ebt run --runtime ros2 --format json`: the run's summary and its targets' timing.
#[derive(Debug, serde::Serialize)]
pub struct RobotRun {
    #[serde(flatten)]
    run: ebt_sim::RunSummary,
    targets: TargetTiming,
}

/// How punctually the targets went out (microseconds).
#[derive(Debug, serde::Serialize)]
struct TargetTiming {
    published: u64,
    late: u64,
    median_us: f64,
    p99_us: f64,
}

impl RobotRun {
    /// The summary of `report`, a run on a robot with world seed `seed`, and its timing.
    pub fn new(report: &ebt_sim::Report, seed: u64, timing: &ebt_ros2::Timing) -> RobotRun {
        let us = |q: f64| timing.quantile(q).map_or(0.0, |d| d.as_secs_f64() * 1e6);
        RobotRun {
            run: ebt_sim::RunSummary::named(report, "ros2", seed),
            targets: TargetTiming {
                published: timing.count(),
                late: timing.late(),
                median_us: us(0.5),
                p99_us: us(0.99),
            },
        }
    }
}

/// The caller's observer, with the robot's silence as a reason to stop and each
/// row's statuses published.
struct Watched<'a> {
    inner: &'a mut dyn RunObserver,
    bridge: &'a ebt_ros2::Bridge,
}

impl RunObserver for Watched<'_> {
    fn row(&mut self, row: &ebt_sim::Row<'_>) {
        self.bridge.publish_status(row);
        self.inner.row(row);
    }

    fn stop(&self) -> bool {
        self.bridge.lost().is_some() || self.inner.stop()
    }
}

/// Refuses, before the run, outputs it could not write as asked: a plot is SVG,
/// whatever else the file name says; `precision` is a text trace's.
fn refuse_outputs(request: &RunRequest) -> Result<(), Error> {
    if let Some(path) = &request.plot
        && path.extension().and_then(|e| e.to_str()) != Some("svg")
    {
        return Err(Error::refused(format!(
            "--plot {}: a plot is written as `.svg`",
            path.display()
        )));
    }
    let text_trace = request
        .trace
        .as_deref()
        .and_then(ebt_report::TraceFormat::from_path)
        .is_some();
    if let Some(n) = request.precision
        && !text_trace
    {
        return Err(Error::refused(format!(
            "--precision {n} sets the decimals of a `.csv` or `.jsonl` --trace, and this run writes none"
        )));
    }
    Ok(())
}

/// Runs the built tree in its runtime, with the request's outputs.
fn simulate(
    request: &RunRequest,
    exec: &mut ebt_exec::Executor,
    world: &ebt_world::World,
    mut runtime: Box<dyn ebt_sim::Runtime>,
    observer: &mut dyn RunObserver,
) -> Result<ebt_sim::Report, Error> {
    let max_time = request.max_time.unwrap_or(world.robot.max_time);
    let mut outputs = Outputs::open(
        request.trace.as_deref(),
        request.precision,
        request.plot.is_some(),
        world,
    )?;
    // The loop asks one closure and tells the other, never both at once.
    let observer = std::cell::RefCell::new(observer);
    let stop = || observer.borrow().stop();
    let mut rows = |row: &ebt_sim::Row<'_>| {
        outputs.row(row);
        observer.borrow_mut().row(row);
    };
    let ran = ebt_sim::run_until(
        exec,
        world,
        runtime.as_mut(),
        max_time,
        false,
        &mut rows,
        &stop,
    );
    // The runtime goes first: a robot's holds as it is dropped, before any file is written.
    drop(runtime);
    // A stopped run's trace and plot are written too, as far as it went: on a robot
    // they are the record of what happened before the hold.
    let (report, stopped) = match ran {
        Ok(report) => (report, false),
        Err(ebt_sim::Stopped { report }) => (*report, true),
    };
    let title = format!(
        "{} on {}: {} after {:.2} s",
        request.file.display(),
        request.world.display(),
        if stopped {
            "stopped"
        } else {
            report.outcome.name()
        },
        report.sim_time
    );
    outputs.finish(request.plot.as_deref(), &title, world.goal.is_some())?;
    if stopped {
        return Err(Error::Stopped);
    }
    Ok(report)
}

//! `ebt run FILE --world W`: execute the root skill against a world.

use std::path::PathBuf;

use ebt_sim::{Outcome as RunOutcome, RunSummary, RuntimeKind};

use super::OutputFormat;
use super::error::{Error, Exit, Outcome};
use super::load::{build_exec, checked_root, load_world};
use super::output::print_json;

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
    #[arg(long = "set", value_name = "KEY=VALUE")]
    sets: Vec<String>,
    /// Seed of the world's random values (the free runtime has none).
    #[arg(long, value_name = "N", default_value_t = 0)]
    seed: u64,
    /// What moves the end effector.
    #[arg(long, value_enum, default_value_t = RuntimeKind::Rapier)]
    runtime: RuntimeKind,
    /// Simulated time before the run times out, `40` or `40s` (default: the world's `robot.max_time`).
    #[arg(long, value_name = "SECONDS", allow_hyphen_values = true, value_parser = super::seconds)]
    max_time: Option<f64>,
    /// Write one row per tick to OUT.csv, OUT.jsonl for JSON lines, or OUT.mcap for
    /// Foxglove and Rerun (poses, wrench, twist, the MG's configuration, node statuses, the scene).
    #[arg(long, value_name = "OUT")]
    trace: Option<PathBuf>,
    /// Draw the run as an SVG in the manner of the paper's Fig. 8: the x, y, z error to
    /// the goal's target and the force norm over time, the active primitives as bars.
    #[arg(long, value_name = "OUT.svg")]
    plot: Option<PathBuf>,
    /// How results are printed on stdout: for people, or one JSON document.
    #[arg(long, value_enum, default_value_t = OutputFormat::Human)]
    pub(crate) format: OutputFormat,
}

/// A trace being written: text rows, or an MCAP file.
enum TraceOut {
    Text(ebt_report::Trace<std::io::BufWriter<std::fs::File>>),
    Mcap(ebt_report::McapTrace),
}

impl TraceOut {
    fn row(&mut self, row: &ebt_sim::Row) -> std::io::Result<()> {
        match self {
            TraceOut::Text(t) => t.row(row),
            TraceOut::Mcap(m) => {
                m.row(row);
                Ok(())
            }
        }
    }

    fn finish(self) -> Result<(), TraceError> {
        match self {
            TraceOut::Text(t) => t.finish().map_err(TraceError::Io),
            TraceOut::Mcap(m) => m.finish().map_err(TraceError::Mcap),
        }
    }
}

/// Why writing a trace failed.
#[derive(Debug)]
enum TraceError {
    Io(std::io::Error),
    Mcap(ebt_report::McapError),
}

impl std::fmt::Display for TraceError {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        match self {
            TraceError::Io(e) => e.fmt(f),
            TraceError::Mcap(e) => e.fmt(f),
        }
    }
}

/// Opens the trace file in the format its extension names.
fn open_trace(path: &std::path::Path) -> Result<TraceOut, Error> {
    let cannot = |e: &dyn std::fmt::Display| {
        Error::invalid(format!("cannot write the trace `{}`: {e}", path.display()))
    };
    let mcap = path.extension().and_then(|e| e.to_str()) == Some("mcap");
    let format = ebt_report::TraceFormat::from_path(path);
    if format.is_none() && !mcap {
        return Err(Error::invalid(format!(
            "--trace {}: a trace is written as `.csv`, `.jsonl` or `.mcap`",
            path.display()
        )));
    }
    let file = std::fs::File::create(path).map_err(|e| cannot(&e))?;
    match format {
        Some(format) => ebt_report::Trace::new(std::io::BufWriter::new(file), format)
            .map(TraceOut::Text)
            .map_err(|e| cannot(&e)),
        None => ebt_report::McapTrace::new(file)
            .map(TraceOut::Mcap)
            .map_err(|e| cannot(&e)),
    }
}

pub(crate) fn run(a: &RunArgs, limit: u64) -> Outcome {
    // Refused before the run: a plot is SVG, whatever else the file name says.
    if let Some(path) = &a.plot
        && path.extension().and_then(|e| e.to_str()) != Some("svg")
    {
        return Err(Error::invalid(format!(
            "--plot {}: a plot is written as `.svg`",
            path.display()
        )));
    }
    let (mut checked, root) = checked_root(&a.file, &a.skill, limit)?;
    let world = load_world(&a.world, &a.sets, a.seed, limit, &mut checked)?;
    let mut exec = build_exec(&mut checked, root, &world)?;
    let max_time = a.max_time.unwrap_or(world.robot.max_time);
    let mut runtime = a
        .runtime
        .build(&world)
        .map_err(|why| Error::invalid(format!("the world cannot be simulated: {why}")))?;
    let mut trace = a.trace.as_deref().map(open_trace).transpose()?;
    let mut write_error = None;
    // The plot measures the error from the goal's target as the robot believes it.
    let reference = world.goal.as_ref().map_or(nalgebra::Vector3::zeros(), |g| {
        let mut poses = Vec::new();
        world.poses(None, &mut poses);
        poses[g.target].translation.vector
    });
    let mut recording = a.plot.as_ref().map(|_| ebt_report::Recording::default());
    let report = ebt_sim::run(
        &mut exec,
        &world,
        runtime.as_mut(),
        max_time,
        false,
        &mut |row| {
            if let Some(t) = &mut trace
                && let Err(e) = t.row(row)
            {
                write_error.get_or_insert(e);
            }
            if let Some(r) = &mut recording {
                r.push(row, &reference);
            }
        },
    );
    if let (Some(path), Some(r)) = (&a.plot, &recording) {
        let title = format!(
            "{} on {}: {} after {:.2} s",
            a.file.display(),
            a.world.display(),
            report.outcome.name(),
            report.sim_time
        );
        let of = if world.goal.is_some() {
            "target"
        } else {
            "origin"
        };
        r.svg(path, &title, of).map_err(|e| {
            Error::invalid(format!("cannot write the plot `{}`: {e}", path.display()))
        })?;
    }
    let mut write_error = write_error.map(TraceError::Io);
    if let Some(t) = trace
        && let Err(e) = t.finish()
    {
        write_error.get_or_insert(e);
    }
    if let Some(e) = write_error {
        return Err(Error::invalid(format!("writing the trace failed: {e}")));
    }
    match a.format {
        OutputFormat::Human => {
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
            if let Some(v) = report.goal {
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
        OutputFormat::Json => print_json(&RunSummary::new(&report, a.runtime, a.seed), false),
    }
    Ok(match report.outcome {
        RunOutcome::Success => Exit::Success,
        _ => Exit::Failed,
    })
}

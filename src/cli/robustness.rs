//! `ebt robustness FILE --world W --draw KEY=FROM..TO...`: the success rate with
//! every drawn key uniform over its range at once, and each key's first-order
//! Sobol index.

use std::path::PathBuf;

use ebt_sim::RuntimeKind;

use super::OutputFormat;
use super::error::{Error, Exit, Outcome};
use super::output::print_json;

#[derive(clap::Args, Debug)]
pub(crate) struct RobustnessArgs {
    /// The skill file whose root skill each trial runs.
    file: PathBuf,
    /// The world file (YAML) every trial starts from.
    #[arg(long, value_name = "WORLD")]
    world: PathBuf,
    /// A key drawn per trial, uniformly over its range and independently of the
    /// others: `piston.body.friction=0.02..0.3`, `block.body.chamfer=0.2..1mm`. Once
    /// per key; any `--set` key. A bare number is SI; a unit on one end applies to both.
    #[arg(
        long,
        value_name = "KEY=FROM..TO",
        required = true,
        allow_hyphen_values = true
    )]
    draw: Vec<String>,
    /// Trials (at least 20: the indices cut each range into 10 equal-count bins).
    #[arg(long, value_name = "N", default_value_t = 200)]
    trials: usize,
    /// Seed: every trial's draws derive from it, so two skills run with one seed meet the same worlds.
    #[arg(long, value_name = "N", default_value_t = 0)]
    seed: u64,
    /// Threads, at least 1; the result does not depend on it (default: the machine's cores).
    #[arg(long, value_name = "N")]
    jobs: Option<std::num::NonZeroUsize>,
    /// The root skill, when a file has several candidates.
    #[arg(long, value_name = "NAME")]
    skill: Option<String>,
    /// Fixed overrides for every trial, as `ebt run --set` takes them.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    sets: Vec<String>,
    /// What moves the end effector.
    #[arg(long, value_enum, default_value_t = RuntimeKind::Rapier)]
    runtime: RuntimeKind,
    /// Simulated time before a trial times out (default: the world's `robot.max_time`).
    #[arg(long, value_name = "SECONDS", allow_hyphen_values = true, value_parser = super::seconds)]
    max_time: Option<f64>,
    /// Simulate every trial to its end (as `ebt sweep --no-early-end`).
    #[arg(long)]
    no_early_end: bool,
    /// Estimate again from the trials of an earlier study of the same file, world,
    /// seed, settings, draws and trial count, without running them (another
    /// estimator, the same worlds); its runs are checked against the draws.
    #[arg(long, value_name = "STUDY.json")]
    reuse: Option<PathBuf>,
    /// Write the JSON result to this file instead of stdout.
    #[arg(long, short, value_name = "OUT.json")]
    out: Option<PathBuf>,
    /// How results are printed on stdout: for people, or one JSON document (every trial's draws included).
    #[arg(long, value_enum, default_value_t = OutputFormat::Human)]
    pub(crate) format: OutputFormat,
}

pub(crate) fn run(a: &RobustnessArgs, limit: u64) -> Outcome {
    // Each draw is a one-bin `--vary`: its range's two ends are the bin's edges.
    let bins = a
        .draw
        .iter()
        .map(|d| match d.split_once('=') {
            Some((key, range)) => Ok(format!("{key}={}", range.replacen("..", ",", 1))),
            None => Err(Error::invalid(format!(
                "--draw takes KEY=FROM..TO (`block.body.chamfer=0.2..1mm`), not `{d}`"
            ))),
        })
        .collect::<Result<Vec<_>, _>>()?;
    let (draws, warnings) = ebt_api::axes(&a.draw, &bins, &a.world, &a.sets, limit, true)?;
    super::output::print_diagnostics(&warnings.sources, &warnings.diags);
    let started = std::time::Instant::now();
    let study = ebt_api::robustness(
        &ebt_api::RobustnessRequest {
            file: a.file.clone(),
            world: a.world.clone(),
            draws,
            trials: a.trials,
            seed: a.seed,
            jobs: a.jobs,
            skill: a.skill.clone(),
            sets: a.sets.clone(),
            runtime: a.runtime,
            max_time: a.max_time,
            early_end: !a.no_early_end,
            max_file_bytes: limit,
            reuse: a.reuse.clone(),
        },
        &super::sweep::Bar::default(),
    )?;
    if let Some(path) = &a.out {
        let value = serde_json::to_value(&study).expect("typed reports always serialise");
        std::fs::write(path, format!("{value}\n"))
            .map_err(|e| Error::invalid(format!("cannot write `{}`: {e}", path.display())))?;
    }
    match (a.format, &a.out) {
        (OutputFormat::Human, _) => print_human(&study, started.elapsed().as_secs_f64()),
        (OutputFormat::Json, None) => print_json(&study, false),
        (OutputFormat::Json, Some(_)) => {}
    }
    Ok(Exit::Success)
}

/// The success rate, then one line per key: its range, its index and interval,
/// and the success where it is lowest and highest.
fn print_human(s: &ebt_api::Robustness, seconds: f64) {
    let pct = |x: f64| format!("{:.0} %", 100.0 * x);
    outln!(
        "{}: {} trials, {} keys drawn at once, seed {}, {:.1} s",
        s.file,
        s.trials,
        s.draws.len(),
        s.seed,
        seconds
    );
    outln!(
        "success: {}/{} ({}, 95 % interval {}-{})",
        s.successes,
        s.trials,
        pct(s.successes as f64 / s.trials as f64),
        pct(s.interval[0]),
        pct(s.interval[1])
    );
    let Some(indices) = &s.indices else {
        outln!("every trial ended alike: no parameter explains a difference");
        return;
    };
    outln!(
        "{:<28} {:>22} {:>8} {:>16} {:>14} {:>14}",
        "key",
        "range (SI)",
        "index",
        "95 % interval",
        "lowest fifth",
        "highest fifth"
    );
    let rate = |c: [usize; 2]| format!("{}/{}", c[1], c[0]);
    let si = |x: f64| ebt_report::Unit::PLAIN.number(x);
    for (d, k) in s.draws.iter().zip(indices) {
        outln!(
            "{:<28} {:>22} {:>8.3} {:>16} {:>14} {:>14}",
            k.key,
            format!("{}..{}", si(d.from), si(d.to)),
            k.first_order,
            format!("{:.3}..{:.3}", k.interval[0], k.interval[1]),
            rate(k.lowest_fifth),
            rate(k.highest_fifth)
        );
    }
    let sum = s.explained.unwrap_or_default();
    outln!(
        "the indices sum to {sum:.2}: the rest of the outcome's variance is interactions and the world's own random values"
    );
}

//! `ebt failures SWEEP.json...`: a sweep's failed trials replayed, grouped by how they ended.

use std::path::PathBuf;

use ebt_api::Failures;
use ebt_sim::RuntimeKind;

use super::OutputFormat;
use super::error::{Exit, Outcome};
use super::output::print_json;

#[derive(clap::Args, Debug)]
pub(crate) struct FailuresArgs {
    /// A sweep result (`ebt sweep --format json`) over one key, or several: the same
    /// sweep with other seeds, pooled.
    #[arg(value_name = "SWEEP.json", required = true)]
    sweeps: Vec<PathBuf>,
    /// The sweep's root skill, when its file has several candidates (the result does not record it).
    #[arg(long, value_name = "NAME")]
    skill: Option<String>,
    /// The sweep's `--set` overrides, in its order (the result does not record them).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    sets: Vec<String>,
    /// The sweep's `--max-time`, if it had one.
    #[arg(long, value_name = "SECONDS", allow_hyphen_values = true, value_parser = super::seconds)]
    max_time: Option<f64>,
    /// The sweep's runtime.
    #[arg(long, value_enum, default_value_t = RuntimeKind::Rapier)]
    runtime: RuntimeKind,
    /// Replays at a time, at least 1 (default: the machine's cores).
    #[arg(long, value_name = "N")]
    jobs: Option<std::num::NonZeroUsize>,
    /// How results are printed on stdout: for people, or one JSON document.
    #[arg(long, value_enum, default_value_t = OutputFormat::Human)]
    pub(crate) format: OutputFormat,
}

pub(crate) fn run(a: &FailuresArgs, limit: u64) -> Outcome {
    let failures = ebt_api::failures(&ebt_api::FailuresRequest {
        sweeps: a.sweeps.clone(),
        skill: a.skill.clone(),
        sets: a.sets.clone(),
        max_time: a.max_time,
        runtime: a.runtime,
        jobs: a.jobs,
        max_file_bytes: limit,
    })?;
    match a.format {
        OutputFormat::Human => print_human(&failures),
        OutputFormat::Json => print_json(&failures, false),
    }
    Ok(Exit::Success)
}

/// Per bin: its failures, then a line per class with the command that replays one.
fn print_human(f: &Failures) {
    let seeds: Vec<String> = f.seeds.iter().map(u64::to_string).collect();
    outln!(
        "{}: the failures of {} by how they ended (seeds {})",
        f.key,
        f.file,
        seeds.join(", ")
    );
    for bin in &f.bins {
        outln!(
            "{} {}-{}: {} of {} trials failed",
            f.unit.label(&f.key),
            f.unit.number(bin.from),
            f.unit.number(bin.to),
            bin.failures,
            bin.trials
        );
        for c in &bin.classes {
            let mm = |x: Option<f64>| x.map_or("-".to_string(), |v| format!("{:.2} mm", v * 1e3));
            outln!(
                "  {:>4}  {} (median {} above the seat depth, {} off the axis)",
                c.count,
                c.class,
                mm(c.depth),
                mm(c.radial)
            );
            outln!("        {}", c.replay);
        }
    }
}

//! `ebt sweep FILE --world W --vary KEY=FROM..TO --bins EDGES`: Monte-Carlo success
//! rates per bin, or per cell of a grid when `--vary` is given for several keys.

use std::io::IsTerminal;
use std::path::PathBuf;

use ebt_sim::{RuntimeKind, Shard};

use super::OutputFormat;
use super::error::{Error, Exit, Outcome};
use super::output::print_json;

#[derive(clap::Args, Debug)]
pub(crate) struct SweepArgs {
    /// The skill file whose root skill each trial runs.
    file: PathBuf,
    /// The world file (YAML) every trial starts from.
    #[arg(long, value_name = "WORLD")]
    world: PathBuf,
    /// A world value to vary and its range: `block.error.position.x=0..5mm`, or a
    /// skill's setting: `skill.push.c_F.z=-120N..-40N`. Give it once per key for a
    /// grid over several keys. A bare number is SI (m, rad, N, s); a unit on one end
    /// applies to both (`1..5mm`) and must fit the key's dimension.
    #[arg(long, value_name = "KEY=FROM..TO", required = true)]
    vary: Vec<String>,
    /// Bin edges within the range, comma-separated: `0,1mm,2mm,5mm`; with several
    /// `--vary`, once per key as `KEY=EDGES`. A bare number is SI; a unit written on
    /// one edge applies to the bare ones (`0,1,5mm`).
    #[arg(
        long,
        value_name = "[KEY=]EDGES",
        required = true,
        allow_hyphen_values = true
    )]
    bins: Vec<String>,
    /// Trials per bin (per cell of a grid).
    #[arg(long, value_name = "N", default_value_t = 20)]
    trials: usize,
    /// Seed of the sweep: every trial's value and world seed derive from it.
    #[arg(long, value_name = "N", default_value_t = 0)]
    seed: u64,
    /// Threads, at least 1; the result does not depend on it (default: the machine's cores).
    #[arg(long, value_name = "N")]
    jobs: Option<std::num::NonZeroUsize>,
    /// The root skill, when a file has several candidates.
    #[arg(long, value_name = "NAME")]
    skill: Option<String>,
    /// Fixed overrides for every trial, as `ebt run --set` takes them: a bare number
    /// is SI (`misalignment=0.002` is 2 mm), or give a unit (`misalignment=2mm`).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    sets: Vec<String>,
    /// What moves the end effector.
    #[arg(long, value_enum, default_value_t = RuntimeKind::Rapier)]
    runtime: RuntimeKind,
    /// Run only shard I of N, counting from 0 (`0/8` to `7/8`): the trials whose global
    /// index k has k mod N = I, with their seeds of the whole sweep; prints a partial
    /// result for `ebt merge`. `auto` reads a Slurm array's SLURM_ARRAY_TASK_ID
    /// (I = (ID - MIN) / STEP) and SLURM_ARRAY_TASK_COUNT, or JOB_COMPLETION_INDEX
    /// with `--shards N` (Kubernetes Indexed Jobs).
    #[arg(long, value_name = "I/N|auto")]
    shard: Option<String>,
    /// With `--shard auto` under JOB_COMPLETION_INDEX: how many shards there are.
    #[arg(long, value_name = "N")]
    shards: Option<u64>,
    /// Write the JSON result to this file; a shard keeps it up to date while it runs
    /// (every second), so that `--resume` can finish an interrupted shard.
    #[arg(long, short, value_name = "OUT.json")]
    out: Option<PathBuf>,
    /// Finish an interrupted shard from its file: only the trials it lacks run, and the
    /// file is brought up to date (unless `--out` names another).
    #[arg(long, value_name = "PARTIAL.json")]
    resume: Option<PathBuf>,
    /// Simulated time before a trial times out: a bare number is seconds (`40`), or
    /// give a unit (`40s`, `500ms`) (default: the world's `robot.max_time`).
    #[arg(long, value_name = "SECONDS", allow_hyphen_values = true, value_parser = super::seconds)]
    max_time: Option<f64>,
    /// Simulate every trial to its end. By default a trial that has come to a fixed
    /// point or a cycle of up to 2 s (its state repeating once a period for 1 s,
    /// nothing that changes with time alone but an excitation's whole turns) ends
    /// there as the time-out it would become (docs/cli.md, "Ending at rest").
    #[arg(long)]
    no_early_end: bool,
    /// Run only bin N (from 0; in a grid, cell N, the first key's bins varying slowest)
    /// with the seeds its trials have in the whole sweep; the others report no trials.
    /// Re-checks one bin of a published result.
    #[arg(long, value_name = "N", alias = "only-cell")]
    only_bin: Option<usize>,
    /// How results are printed on stdout: for people, or one JSON document.
    #[arg(long, value_enum, default_value_t = OutputFormat::Human)]
    pub(crate) format: OutputFormat,
}

/// The shard to run, from `--shard` and, for `auto`, the scheduler's environment.
fn shard(a: &SweepArgs) -> Result<Option<Shard>, Error> {
    let Some(text) = a.shard.as_deref() else {
        return Ok(None);
    };
    let var = |name: &str| {
        std::env::var(name)
            .ok()
            .and_then(|v| v.trim().parse::<u64>().ok())
    };
    let (index, count) = if text == "auto" {
        match (
            var("SLURM_ARRAY_TASK_ID"),
            var("SLURM_ARRAY_TASK_COUNT"),
            var("JOB_COMPLETION_INDEX"),
        ) {
            (Some(id), Some(count), _) => slurm_shard(id, count, &var)?,
            (_, _, Some(index)) => match a.shards {
                Some(count) => (index, count),
                None => {
                    return Err(Error::invalid(
                        "--shard auto under JOB_COMPLETION_INDEX needs --shards N",
                    ));
                }
            },
            _ => {
                return Err(Error::invalid(
                    "--shard auto needs SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT (a Slurm array job) or JOB_COMPLETION_INDEX (a Kubernetes Indexed Job)",
                ));
            }
        }
    } else {
        let parsed = text.split_once('/').and_then(|(i, n)| {
            Some((i.trim().parse::<u64>().ok()?, n.trim().parse::<u64>().ok()?))
        });
        match parsed {
            Some(p) => p,
            None => {
                return Err(Error::invalid(format!(
                    "--shard takes I/N (`0/4`) or `auto`, not `{text}`"
                )));
            }
        }
    };
    if count == 0 || index >= count {
        return Err(Error::invalid(format!(
            "--shard {index}/{count}: the index must be below the count, which must be at least 1"
        )));
    }
    Ok(Some(Shard { index, count }))
}

/// Task `id` of a Slurm array of `count` tasks as a shard: the array is the range
/// SLURM_ARRAY_TASK_MIN to _MAX by _STEP (`--array=1-9:2`: tasks 1, 3, .., 9 are
/// shards 0 to 4 of 5); an array that is not one such range is refused.
fn slurm_shard(
    id: u64,
    count: u64,
    var: &dyn Fn(&str) -> Option<u64>,
) -> Result<(u64, u64), Error> {
    let min = var("SLURM_ARRAY_TASK_MIN").unwrap_or(0);
    let step = var("SLURM_ARRAY_TASK_STEP").unwrap_or(1).max(1);
    let last = min.saturating_add((count.max(1) - 1).saturating_mul(step));
    let max = var("SLURM_ARRAY_TASK_MAX").unwrap_or(last);
    let off_step = id < min || id > max || !(id - min).is_multiple_of(step);
    let range = max.checked_sub(min).map(|d| d / step + 1);
    if off_step || range != Some(count) {
        return Err(Error::invalid(format!(
            "--shard auto: SLURM_ARRAY_TASK_ID {id} is not on the array {min}-{max}:{step} of SLURM_ARRAY_TASK_COUNT {count} tasks (an array given as a list?); give --shard I/N"
        )));
    }
    Ok(((id - min) / step, count))
}

pub(crate) fn run(a: &SweepArgs, limit: u64) -> Outcome {
    let (axes, warnings) = ebt_api::axes(&a.vary, &a.bins, &a.world, &a.sets, limit, true)?;
    super::output::print_diagnostics(&warnings.sources, &warnings.diags);
    let shard = shard(a)?;
    let bar = Bar(std::sync::OnceLock::new());
    let sweep = ebt_api::sweep(
        &ebt_api::SweepRequest {
            file: a.file.clone(),
            world: a.world.clone(),
            axes,
            trials: a.trials,
            seed: a.seed,
            jobs: a.jobs,
            skill: a.skill.clone(),
            sets: a.sets.clone(),
            runtime: a.runtime,
            shard,
            out: a.out.clone(),
            resume: a.resume.clone(),
            max_time: a.max_time,
            early_end: !a.no_early_end,
            only_cell: a.only_bin,
            max_file_bytes: limit,
        },
        &bar,
    )?;
    match a.format {
        OutputFormat::Human => {
            let result = &sweep.result;
            let part =
                shard.map_or_else(String::new, |s| format!(" (shard {}/{})", s.index, s.count));
            let per = if result.keys.len() == 1 {
                "bin"
            } else {
                "cell"
            };
            let title = format!(
                "{}: {} trials per {per}{part}, seed {}, {} jobs, {:.1} s",
                result.keys.join(" x "),
                a.trials,
                a.seed,
                sweep.jobs,
                sweep.wall_seconds
            );
            super::sweep_table::print(result, &title, &sweep.units);
        }
        OutputFormat::Json if sweep.written.is_none() => print_json(&sweep.result, false),
        OutputFormat::Json => {}
    }
    Ok(Exit::Success)
}

/// A progress bar on stderr, drawn only on a terminal.
#[derive(Default)]
pub(crate) struct Bar(std::sync::OnceLock<indicatif::ProgressBar>);

impl ebt_api::SweepProgress for Bar {
    fn start(&self, total: u64) {
        let bar = if std::io::stderr().is_terminal() {
            indicatif::ProgressBar::new(total)
        } else {
            indicatif::ProgressBar::hidden()
        };
        let _ = self.0.set(bar);
    }

    fn advance(&self, trials: u64) {
        if let Some(bar) = self.0.get() {
            bar.inc(trials);
        }
    }

    fn finish(&self) {
        if let Some(bar) = self.0.get() {
            bar.finish_and_clear();
        }
    }
}

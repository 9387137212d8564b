//! `ebt sweep FILE --world W --vary KEY=FROM..TO --bins EDGES`: Monte-Carlo success
//! rates per bin, or per cell of a grid when `--vary` is given for several keys.

use std::io::IsTerminal;
use std::path::PathBuf;

use ebt_sim::{RuntimeKind, Shard, SweepResult};

use super::OutputFormat;
use super::error::{Error, Exit, Outcome};
use super::load::{checked_root, load_world};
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
    /// grid over several keys.
    #[arg(long, value_name = "KEY=FROM..TO", required = true)]
    vary: Vec<String>,
    /// Bin edges within the range, comma-separated: `0,1mm,2mm,5mm`; with several
    /// `--vary`, once per key as `KEY=EDGES`.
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
    /// Fixed overrides for every trial.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    sets: Vec<String>,
    /// What moves the end effector.
    #[arg(long, value_enum, default_value_t = RuntimeKind::Rapier)]
    runtime: RuntimeKind,
    /// Run only shard I of N (`3/8`): the trials whose global index k has k mod N = I,
    /// with their seeds of the whole sweep; prints a partial result for `ebt merge`.
    /// `auto` reads SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT, or
    /// JOB_COMPLETION_INDEX with `--shards N` (Kubernetes Indexed Jobs).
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
    /// Simulated time before a trial times out, `40` or `40s` (default: the world's `robot.max_time`).
    #[arg(long, value_name = "SECONDS", allow_hyphen_values = true, value_parser = super::seconds)]
    max_time: Option<f64>,
    /// Simulate every trial to its end. By default a trial that has come to a fixed
    /// point (every body at rest for 1 s, nothing that changes with time alone) ends
    /// there as the time-out it would become (docs/cli.md).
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
            (Some(id), Some(count), _) => {
                (id - var("SLURM_ARRAY_TASK_MIN").unwrap_or(0).min(id), count)
            }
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

pub(crate) fn run(a: &SweepArgs, limit: u64) -> Outcome {
    let axes = super::vary::axes(&a.vary, &a.bins)?;
    let cells = ebt_sim::cell_count(&axes);
    let shard = shard(a)?;
    if a.trials == 0 {
        return Err(Error::invalid("--trials must be at least 1"));
    }
    if let Some(b) = a.only_bin
        && b >= cells
    {
        let what = if axes.len() == 1 { "bin" } else { "cell" };
        return Err(Error::invalid(format!(
            "--only-bin {b} names no {what}: the {cells} {what}s are 0 to {}",
            cells - 1
        )));
    }
    if a.only_bin.is_some() && shard.is_some() {
        return Err(Error::invalid("--only-bin and --shard do not combine"));
    }
    let (mut checked, root) = checked_root(&a.file, &a.skill, limit)?;
    // Load once to report a broken world with positions; trials re-parse the same text.
    load_world(&a.world, &a.sets, a.seed, limit, &mut checked)?;
    let file = ebt_lang::FileId(checked.sources.len() as u32 - 1);
    let text = checked.sources.get(file).text.clone();
    let plan = ebt_sim::Plan {
        program: &checked.program,
        root,
        world_text: &text,
        world_file: file,
        sets: &a.sets,
        axes: &axes,
        trials: a.trials,
        seed: a.seed,
        runtime: a.runtime,
        shard,
        max_time: a.max_time,
        early_end: !a.no_early_end,
        only_cell: a.only_bin,
    };
    if let Err(mut d) = ebt_sim::template(&plan) {
        // The varied keys are applied as `--set`s; say they are `--vary`'s.
        for axis in &axes {
            let as_set = format!("cannot apply `--set {}={}`", axis.key, axis.edges[0]);
            for x in d.iter_mut().filter(|x| x.code == ebt_lang::Code::BadSet) {
                x.message = x
                    .message
                    .replacen(&as_set, &format!("--vary {}", axis.key), 1);
            }
        }
        checked.diags = d;
        return Err(Error::diagnosed(&checked, None));
    }
    let jobs = a
        .jobs
        .or_else(|| std::thread::available_parallelism().ok())
        .map_or(1, std::num::NonZero::get);
    let total = shard
        .unwrap_or(Shard::WHOLE)
        .len((cells as u64).saturating_mul(a.trials as u64));
    let bar = if std::io::stderr().is_terminal() {
        indicatif::ProgressBar::new(total)
    } else {
        indicatif::ProgressBar::hidden()
    };
    // The sweep a partial result belongs to: the skill files (every source but the
    // world, loaded last), the world and its overrides.
    let skills = (0..checked.sources.len() - 1)
        .map(|i| &*checked.sources.get(ebt_lang::FileId(i as u32)).text);
    let file_hash = ebt_sim::content_hash(skills);
    let world_hash =
        ebt_sim::content_hash(std::iter::once(&*text).chain(a.sets.iter().map(String::as_str)));
    let result = |progress: &ebt_sim::Progress| SweepResult {
        keys: axes.iter().map(|x| x.key.clone()).collect(),
        file: a.file.display().to_string(),
        world: a.world.display().to_string(),
        seed: a.seed,
        trials: a.trials,
        cells: progress.cells.clone(),
        shard: shard.map(|shard| {
            ebt_sim::shard_info(shard, file_hash.clone(), world_hash.clone(), &progress.done)
        }),
    };
    let resume = match (&a.resume, shard) {
        (None, _) => None,
        (Some(path), Some(shard)) => {
            let this = result(&ebt_sim::Progress {
                cells: Vec::new(),
                done: ebt_sim::Done::default(),
            });
            let mine = ebt_sim::shard_info(
                shard,
                file_hash.clone(),
                world_hash.clone(),
                &ebt_sim::Done::default(),
            );
            Some(checkpoint(path, limit, &this, &mine, &axes)?)
        }
        (Some(_), None) => {
            return Err(Error::invalid(
                "--resume continues a shard: give its --shard I/N",
            ));
        }
    };
    if let Some(p) = &resume {
        bar.inc(p.done.len());
    }
    let out = a.out.as_ref().or(a.resume.as_ref());
    // A shard written to a file keeps it up to date: the file is its checkpoint.
    let save = |p: &ebt_sim::Progress| {
        if let Some(path) = out {
            let _ = write_json(path, &result(p));
        }
    };
    let every = std::time::Duration::from_secs(1);
    let started = std::time::Instant::now();
    let progress = ebt_sim::sweep(
        &plan,
        jobs,
        resume,
        &|| bar.inc(1),
        (shard.is_some() && out.is_some()).then_some(ebt_sim::Checkpoints { save: &save, every }),
    )
    .map_err(|why| Error::invalid(format!("a trial could not run: {why}")))?;
    bar.finish_and_clear();
    let wall = started.elapsed().as_secs_f64();
    if let Some(path) = out {
        write_json(path, &result(&progress))
            .map_err(|e| Error::invalid(format!("cannot write `{}`: {e}", path.display())))?;
    }
    match a.format {
        OutputFormat::Human => {
            let part =
                shard.map_or_else(String::new, |s| format!(" (shard {}/{})", s.index, s.count));
            let keys: Vec<&str> = axes.iter().map(|x| x.key.as_str()).collect();
            let per = if axes.len() == 1 { "bin" } else { "cell" };
            let title = format!(
                "{}: {} trials per {per}{part}, seed {}, {jobs} jobs, {wall:.1} s",
                keys.join(" x "),
                a.trials,
                a.seed
            );
            let units: Vec<ebt_report::Unit> = keys
                .iter()
                .map(|k| ebt_report::Unit::person(super::load::key_dimension(&a.world, k, limit)))
                .collect();
            super::sweep_table::print(&result(&progress), &title, &units);
        }
        OutputFormat::Json if out.is_none() => print_json(&result(&progress), false),
        OutputFormat::Json => {}
    }
    Ok(Exit::Success)
}

/// Writes a sweep result as `ebt sweep --format json` prints it, atomically: a
/// reader (or a resumed shard) never sees half a file.
fn write_json(path: &std::path::Path, result: &SweepResult) -> std::io::Result<()> {
    let value = serde_json::to_value(result).expect("typed reports always serialise");
    let tmp = path.with_extension("json.part");
    std::fs::write(&tmp, format!("{value}\n"))?;
    std::fs::rename(&tmp, path)
}

/// A shard's checkpoint to resume: it must be this very shard of this very sweep.
fn checkpoint(
    path: &std::path::Path,
    limit: u64,
    this: &SweepResult,
    mine: &ebt_sim::ShardInfo,
    axes: &[ebt_sim::Axis],
) -> Result<ebt_sim::Progress, Error> {
    let name = path.display();
    let bad = |why: String| Error::invalid(format!("cannot resume from `{name}`: {why}"));
    let bytes = ebt_lang::read_file(path, limit).map_err(|e| bad(e.to_string()))?;
    let part: SweepResult = serde_json::from_slice(&bytes).map_err(|e| bad(e.to_string()))?;
    let Some(info) = &part.shard else {
        return Err(bad("it is not a shard's result".into()));
    };
    let same = info.index == mine.index
        && info.count == mine.count
        && info.file_hash == mine.file_hash
        && info.world_hash == mine.world_hash
        && part.keys == this.keys
        && part.seed == this.seed
        && part.trials == this.trials
        && part
            .cells
            .iter()
            .map(|c| &c.bounds)
            .eq(ebt_sim::cell_bounds(axes).iter())
        && part.file == this.file
        && part.world == this.world;
    if !same {
        return Err(bad(format!(
            "it is a checkpoint of another sweep or shard (shard {}/{}, seed {}, keys `{}`)",
            info.index,
            info.count,
            part.seed,
            part.keys.join("`, `")
        )));
    }
    let done = ebt_sim::Done::from_ranges(info.done.clone())
        .ok_or_else(|| bad("its `done` ranges overlap".into()))?;
    Ok(ebt_sim::Progress {
        cells: part.cells,
        done,
    })
}

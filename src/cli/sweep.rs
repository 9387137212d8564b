//! `ebt sweep FILE --world W --vary KEY=FROM..TO --bins EDGES`: Monte-Carlo success rates per bin.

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
    /// The world value to vary and its range: `block.error.position.x=0..5mm`.
    #[arg(long, value_name = "KEY=FROM..TO")]
    vary: String,
    /// Bin edges within the range, comma-separated: `0,1mm,2mm,5mm`.
    #[arg(long, value_name = "EDGES")]
    bins: String,
    /// Trials per bin.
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
    /// Run only bin N (from 0) with the seeds its trials have in the whole sweep; the
    /// other bins report no trials. Re-checks one bin of a published result.
    #[arg(long, value_name = "N")]
    only_bin: Option<usize>,
    /// How results are printed on stdout: for people, or one JSON document.
    #[arg(long, value_enum, default_value_t = OutputFormat::Human)]
    pub(crate) format: OutputFormat,
}

/// The varied key, its range and the bin edges, from `--vary` and `--bins`.
fn bins(a: &SweepArgs) -> Result<(&str, Vec<f64>), Error> {
    let usage = || Error::invalid(format!("--vary takes KEY=FROM..TO, not `{}`", a.vary));
    let (key, range) = a.vary.split_once('=').ok_or_else(usage)?;
    let (from, to) = range.split_once("..").ok_or_else(usage)?;
    let ((from, d1), (to, d2)) = match (
        ebt_world::parse_quantity(from),
        ebt_world::parse_quantity(to),
    ) {
        (Ok(f), Ok(t)) if f.0 < t.0 => (f, t),
        _ => {
            return Err(Error::invalid(format!(
                "--vary: `{range}` is not a range FROM..TO with FROM < TO"
            )));
        }
    };
    let range_dim = d1.or(d2);
    let mut edges = Vec::new();
    for text in a.bins.split(',') {
        let Ok((edge, dim)) = ebt_world::parse_quantity(text) else {
            edges.clear();
            break;
        };
        if let (Some(d), Some(r)) = (dim, range_dim)
            && d != r
        {
            return Err(Error::invalid(format!(
                "--bins: `{}` is {}, but the range `{range}` is {}",
                text.trim(),
                d.describe(),
                r.describe()
            )));
        }
        edges.push(edge);
    }
    if edges.len() < 2 || edges.windows(2).any(|w| w[0] >= w[1]) {
        return Err(Error::invalid(format!(
            "--bins takes at least two increasing edges, not `{}`",
            a.bins
        )));
    }
    if edges[0] < from - 1e-12 || edges[edges.len() - 1] > to + 1e-12 {
        return Err(Error::invalid(format!(
            "--bins {} lie outside the range {from}..{to}",
            a.bins
        )));
    }
    Ok((key, edges))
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
    let (key, edges) = bins(a)?;
    let shard = shard(a)?;
    if a.trials == 0 {
        return Err(Error::invalid("--trials must be at least 1"));
    }
    if let Some(b) = a.only_bin
        && b + 1 >= edges.len()
    {
        return Err(Error::invalid(format!(
            "--only-bin {b} names no bin: the {} bins are 0 to {}",
            edges.len() - 1,
            edges.len() - 2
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
        key,
        edges: &edges,
        trials: a.trials,
        seed: a.seed,
        runtime: a.runtime,
        shard,
        max_time: a.max_time,
        early_end: !a.no_early_end,
        only_bin: a.only_bin,
    };
    if let Err(mut d) = ebt_sim::template(&plan) {
        // The varied key is applied as a `--set`; say it is `--vary`'s.
        let as_set = format!("cannot apply `--set {key}={}`", edges[0]);
        for x in d.iter_mut().filter(|x| x.code == ebt_lang::Code::BadSet) {
            x.message = x.message.replacen(&as_set, &format!("--vary {key}"), 1);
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
        .len((edges.len() as u64 - 1).saturating_mul(a.trials as u64));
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
        key: key.to_string(),
        file: a.file.display().to_string(),
        world: a.world.display().to_string(),
        seed: a.seed,
        trials: a.trials,
        bins: progress.bins.clone(),
        shard: shard.map(|shard| {
            ebt_sim::shard_info(shard, file_hash.clone(), world_hash.clone(), &progress.done)
        }),
    };
    let resume = match (&a.resume, shard) {
        (None, _) => None,
        (Some(path), Some(shard)) => {
            let this = result(&ebt_sim::Progress {
                bins: Vec::new(),
                done: ebt_sim::Done::default(),
            });
            let mine = ebt_sim::shard_info(
                shard,
                file_hash.clone(),
                world_hash.clone(),
                &ebt_sim::Done::default(),
            );
            Some(checkpoint(path, limit, &this, &mine, &edges)?)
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
    let bins = &progress.bins;
    match a.format {
        OutputFormat::Human => {
            let part =
                shard.map_or_else(String::new, |s| format!(" (shard {}/{})", s.index, s.count));
            outln!(
                "{key}: {} trials per bin{part}, seed {}, {jobs} jobs, {wall:.1} s",
                a.trials,
                a.seed
            );
            let names: Vec<&str> = bins
                .first()
                .map(|b| b.contacts.keys().map(String::as_str).collect())
                .unwrap_or_default();
            let mut head = format!(
                "{:>12} {:>12} {:>7} {:>10} {:>6} {:>9}",
                "from", "to", "trials", "successes", "rate", "timeouts"
            );
            for n in &names {
                head.push_str(&format!(" {n:>w$}", w = n.len().max(12)));
            }
            outln!("{head}");
            for b in bins {
                let mut line = format!(
                    "{:>12} {:>12} {:>7} {:>10} {:>5.0}% {:>9}",
                    format!("{}", b.from),
                    format!("{}", b.to),
                    b.trials,
                    b.successes,
                    100.0 * b.successes as f64 / b.trials as f64,
                    b.timeouts
                );
                for (n, c) in names.iter().zip(b.contacts.values()) {
                    line.push_str(&format!(" {:>w$}", c.trials, w = n.len().max(12)));
                }
                outln!("{line}");
            }
            if !names.is_empty() {
                outln!(
                    "(contact columns: trials in which the pair touched; `--format json` adds how many of those succeeded)"
                );
            }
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
    edges: &[f64],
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
        && part.key == this.key
        && part.seed == this.seed
        && part.trials == this.trials
        && part.bins.len() + 1 == edges.len()
        && part
            .bins
            .iter()
            .zip(edges.windows(2))
            .all(|(b, w)| b.from == w[0] && b.to == w[1])
        && part.file == this.file
        && part.world == this.world;
    if !same {
        return Err(bad(format!(
            "it is a checkpoint of another sweep or shard (shard {}/{}, seed {}, key `{}`)",
            info.index, info.count, part.seed, part.key
        )));
    }
    let done = ebt_sim::Done::from_ranges(info.done.clone())
        .ok_or_else(|| bad("its `done` ranges overlap".into()))?;
    Ok(ebt_sim::Progress {
        bins: part.bins,
        done,
    })
}

//! `ebt sweep FILE --world W --vary KEY=FROM..TO --bins EDGES`: Monte-Carlo success rates per bin.

use std::io::IsTerminal;
use std::path::PathBuf;

use ebt_sim::{RuntimeKind, SweepResult};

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
    /// Simulated time before a trial times out, `40` or `40s` (default: the world's `robot.max_time`).
    #[arg(long, value_name = "SECONDS", allow_hyphen_values = true, value_parser = super::seconds)]
    max_time: Option<f64>,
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

pub(crate) fn run(a: &SweepArgs, limit: u64) -> Outcome {
    let (key, edges) = bins(a)?;
    if a.trials == 0 {
        return Err(Error::invalid("--trials must be at least 1"));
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
        max_time: a.max_time,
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
    let total = (edges.len() - 1) * a.trials;
    let bar = if std::io::stderr().is_terminal() {
        indicatif::ProgressBar::new(total as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    let started = std::time::Instant::now();
    let bins = ebt_sim::sweep(&plan, jobs, &|| bar.inc(1))
        .map_err(|why| Error::invalid(format!("a trial could not run: {why}")))?;
    bar.finish_and_clear();
    let wall = started.elapsed().as_secs_f64();
    match a.format {
        OutputFormat::Human => {
            outln!(
                "{key}: {} trials per bin, seed {}, {jobs} jobs, {wall:.1} s",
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
            for b in &bins {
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
        OutputFormat::Json => print_json(
            &SweepResult {
                key: key.to_string(),
                file: a.file.display().to_string(),
                world: a.world.display().to_string(),
                seed: a.seed,
                trials: a.trials,
                bins,
            },
            false,
        ),
    }
    Ok(Exit::Success)
}

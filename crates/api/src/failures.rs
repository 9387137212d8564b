//! `ebt failures SWEEP.json...`: every failed trial of a sweep (of repetitions of one
//! with other seeds, pooled) replayed and classified
//! by how it ended, from its trace: the motion primitives in force in its last ticks,
//! whether they kept switching, whether the end effector was still moving, the
//! contacts that touched and the referee's reading of the goal.

use std::collections::{BTreeMap, BTreeSet};
use std::num::NonZeroUsize;
use std::path::PathBuf;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use ebt_sim::{FailureResult, Outcome, RuntimeKind, SweepResult};
use serde::Serialize;

use crate::error::Error;
use crate::run::{RunObserver, RunRequest, run_observed};
use crate::sweep_file::read_sweep;

/// The last stretch of a run its class reads (s): four circles of Shake at 2 Hz,
/// forty ticks at 20 Hz.
const LAST: f64 = 2.0;
/// Changes of the primitives in force within [`LAST`] that make a run "switching".
const SWITCHES: usize = 4;
/// Below this mean speed over [`LAST`] (m/s) the end effector is "still": its path
/// there is under 2 mm long (Shake's circle on the deck is about 3 mm/s).
const STILL: f64 = 1e-3;

/// Which sweeps, and how they were run (what their result files do not record).
#[derive(Debug, Clone)]
pub struct FailuresRequest {
    /// Sweep results (`ebt sweep --format json`) of one skill, world, key and bins:
    /// one, or the same sweep with other seeds.
    pub sweeps: Vec<PathBuf>,
    /// The sweep's root skill (`--skill`), which its result does not record ...
    pub skill: Option<String>,
    /// ... nor its `--set` overrides ...
    pub sets: Vec<String>,
    /// ... its `--max-time`, if it had one ...
    pub max_time: Option<f64>,
    /// ... and its runtime.
    pub runtime: RuntimeKind,
    /// Replays at a time (default: the machine's cores).
    pub jobs: Option<NonZeroUsize>,
    /// The largest input file read, in bytes.
    pub max_file_bytes: u64,
}

/// The failures of a sweep by class, as `ebt failures --format json` prints them.
#[derive(Debug, Clone, Serialize)]
pub struct Failures {
    /// The skill file, as the sweep records it.
    pub file: String,
    /// The world file.
    pub world: String,
    /// The varied key.
    pub key: String,
    /// The unit the bins are shown in (the JSON's edges stay SI).
    #[serde(skip)]
    pub unit: ebt_report::Unit,
    /// The sweeps' seeds.
    pub seeds: Vec<u64>,
    /// Per bin, its failures by class.
    pub bins: Vec<FailureBin>,
}

/// One bin's failures.
#[derive(Debug, Clone, Serialize)]
pub struct FailureBin {
    /// The bin's lower edge (SI).
    pub from: f64,
    /// Its upper edge (SI).
    pub to: f64,
    /// Trials in the bin, over every sweep.
    pub trials: usize,
    /// Of them, failures.
    pub failures: usize,
    /// The classes, most failures first.
    pub classes: Vec<FailureClass>,
}

/// Failures that ended the same way.
#[derive(Debug, Clone, Serialize)]
pub struct FailureClass {
    /// How they ended, in words: `still under push`, `moving under push+shake`,
    /// `switching between align, push`, with `, after rod_strike` when a contact
    /// monitor's pair touched.
    pub class: String,
    /// How many.
    pub count: usize,
    /// The referee's median reading (the upper one of an even count): how far above the
    /// goal's seat depth (m) ...
    pub depth: Option<f64>,
    /// ... and off its axis (m).
    pub radial: Option<f64>,
    /// The command that replays the first of them.
    pub replay: String,
}

/// How one replay ended.
struct Ending {
    class: String,
    depth: Option<f64>,
    radial: Option<f64>,
}

/// Replays every failure of the sweeps and groups them by how they ended.
pub fn failures(request: &FailuresRequest) -> Result<Failures, Error> {
    let sweeps = (request.sweeps.iter())
        .map(|p| read_sweep(p, request.max_file_bytes))
        .collect::<Result<Vec<_>, _>>()?;
    let Some(sweep) = sweeps.first() else {
        return Err(Error::refused(
            "`ebt failures` takes at least one sweep result",
        ));
    };
    poolable(&sweeps, &request.sweeps)?;
    let key = sweep.keys[0].clone();
    let jobs: Vec<(usize, &FailureResult)> = (sweeps.iter())
        .flat_map(|s| s.cells.iter().enumerate())
        .flat_map(|(c, cell)| cell.failures.iter().map(move |f| (c, f)))
        .collect();
    let endings = replay_all(request, sweep, &key, &jobs)?;
    let mut bins: Vec<FailureBin> = (0..sweep.cells.len())
        .map(|c| FailureBin {
            from: sweep.cells[c].bounds[0][0],
            to: sweep.cells[c].bounds[0][1],
            trials: sweeps.iter().map(|s| s.cells[c].trials).sum(),
            failures: sweeps
                .iter()
                .map(|s| s.cells[c].trials - s.cells[c].successes)
                .sum(),
            classes: Vec::new(),
        })
        .collect();
    let mut grouped: BTreeMap<(usize, String), Vec<(usize, Ending)>> = BTreeMap::new();
    for (i, ending) in endings.into_iter().enumerate() {
        grouped
            .entry((jobs[i].0, ending.class.clone()))
            .or_default()
            .push((i, ending));
    }
    for ((c, class), members) in grouped {
        let median = |f: &dyn Fn(&Ending) -> Option<f64>| {
            let mut v: Vec<f64> = members.iter().filter_map(|(_, e)| f(e)).collect();
            v.sort_by(f64::total_cmp);
            v.get(v.len() / 2).copied()
        };
        let first = jobs[members[0].0].1;
        bins[c].classes.push(FailureClass {
            class,
            count: members.len(),
            depth: median(&|e| e.depth),
            radial: median(&|e| e.radial),
            replay: replay_line(request, sweep, &key, first),
        });
    }
    for b in &mut bins {
        b.classes
            .sort_by(|x, y| y.count.cmp(&x.count).then(x.class.cmp(&y.class)));
    }
    let world = std::path::Path::new(&sweep.world);
    Ok(Failures {
        file: sweep.file.clone(),
        world: sweep.world.clone(),
        unit: crate::unit::key_unit(world, &key, request.max_file_bytes),
        key,
        seeds: sweeps.iter().map(|s| s.seed).collect(),
        bins,
    })
}

/// The sweeps can be pooled: each a whole sweep over one key with every failure
/// listed, all of one skill file, world, key and bins, each with its own seed.
fn poolable(sweeps: &[SweepResult], paths: &[PathBuf]) -> Result<(), Error> {
    let sweep = &sweeps[0];
    let edges = |s: &SweepResult| s.cells.iter().map(|c| c.bounds.clone()).collect::<Vec<_>>();
    for (s, path) in sweeps.iter().zip(paths) {
        if s.keys.len() != 1 || s.shard.is_some() {
            return Err(Error::refused(format!(
                "`{}` is a grid or a shard: classify the failures of a whole sweep over one key",
                path.display()
            )));
        }
        if let Some(c) = s.cells.iter().find(|c| c.failures_omitted > 0) {
            return Err(Error::refused(format!(
                "`{}` leaves {} failures of a bin out, which cannot be replayed: sweep at most {} \
                 trials a bin",
                path.display(),
                c.failures_omitted,
                ebt_sim::FAILURES_KEPT
            )));
        }
        if sweeps.iter().filter(|o| o.seed == s.seed).count() > 1 {
            return Err(Error::refused(format!(
                "`{}` repeats seed {}: the same trials would count twice; pool sweeps of other seeds",
                path.display(),
                s.seed
            )));
        }
        if (&s.file, &s.world, &s.keys, edges(s))
            != (&sweep.file, &sweep.world, &sweep.keys, edges(sweep))
        {
            return Err(Error::refused(format!(
                "`{}` is not the sweep `{}` is with another seed: the same skill file, world, key \
                 and bins pool",
                path.display(),
                paths[0].display()
            )));
        }
    }
    Ok(())
}

/// Every failure replayed, on `request.jobs` threads, in the order given.
fn replay_all(
    request: &FailuresRequest,
    sweep: &SweepResult,
    key: &str,
    jobs: &[(usize, &FailureResult)],
) -> Result<Vec<Ending>, Error> {
    let threads = request
        .jobs
        .or_else(|| std::thread::available_parallelism().ok())
        .map_or(1, NonZeroUsize::get);
    let next = AtomicUsize::new(0);
    // The first refusal stops the others: with the wrong settings every replay would fail.
    let refused = std::sync::atomic::AtomicBool::new(false);
    let results: Mutex<Vec<Option<Result<Ending, Error>>>> =
        Mutex::new((0..jobs.len()).map(|_| None).collect());
    let work = || {
        loop {
            let i = next.fetch_add(1, Ordering::Relaxed);
            let Some((_, f)) = jobs.get(i) else { break };
            if refused.load(Ordering::Relaxed) {
                break;
            }
            let r = replay(request, sweep, key, f);
            if r.is_err() {
                refused.store(true, Ordering::Relaxed);
            }
            results
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner)[i] = Some(r);
        }
    };
    std::thread::scope(|s| {
        for _ in 0..threads.min(jobs.len()) {
            // A thread that cannot start leaves its share to the others, or to this one.
            let _ = crate::big_stack().spawn_scoped(s, work);
        }
    });
    work();
    let results = results
        .into_inner()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    // Replays left undone after a refusal are `None`; the refusal is among the rest.
    let done: Result<Vec<Ending>, Error> = results.into_iter().flatten().collect();
    match done {
        Ok(e) if e.len() < jobs.len() => Err(Error::refused("a replay was refused")),
        other => other,
    }
}

/// One failure replayed: it must fail as the sweep recorded, or the sweep was run
/// with settings the request does not repeat.
fn replay(
    request: &FailuresRequest,
    sweep: &SweepResult,
    key: &str,
    f: &FailureResult,
) -> Result<Ending, Error> {
    let mut sets = request.sets.clone();
    sets.push(format!("{key}={:?}", f.values[0]));
    let run = RunRequest {
        file: PathBuf::from(&sweep.file),
        world: PathBuf::from(&sweep.world),
        skill: request.skill.clone(),
        sets,
        warn_bare_numbers: false,
        seed: f.seed,
        runtime: request.runtime,
        robot: None,
        max_time: request.max_time,
        trace: None,
        precision: None,
        plot: None,
        max_file_bytes: request.max_file_bytes,
    };
    let mut last = LastTicks::default();
    let report = run_observed(&run, &mut last)?.report;
    if report.outcome == Outcome::Success || report.outcome != f.outcome {
        return Err(Error::refused(format!(
            "the trial with seed {} ({key} = {:?}) gave {} on replay, where the sweep recorded \
             {}: give `ebt failures` the sweep's --skill, --set, --max-time and --runtime (or the sweep \
             ended it early at a rest it would have left)",
            f.seed,
            f.values[0],
            report.outcome.name(),
            f.outcome.name()
        )));
    }
    let touched: Vec<&str> = (report.contacts.iter())
        .filter(|(_, t)| t.is_some())
        .map(|(n, _)| n.as_str())
        .collect();
    let mut class = last.class();
    if !touched.is_empty() {
        class = format!("{class}, after {}", touched.join(", "));
    }
    Ok(Ending {
        class,
        depth: report.goal.map(|v| v.depth),
        radial: report.goal.map(|v| v.radial),
    })
}

/// The command line that replays failure `f`.
fn replay_line(
    request: &FailuresRequest,
    sweep: &SweepResult,
    key: &str,
    f: &FailureResult,
) -> String {
    let mut line = format!(
        "ebt run {} --world {} --seed {}",
        sweep.file, sweep.world, f.seed
    );
    if let Some(skill) = &request.skill {
        line.push_str(&format!(" --skill {skill}"));
    }
    for s in request
        .sets
        .iter()
        .chain([&format!("{key}={:?}", f.values[0])])
    {
        line.push_str(&format!(" --set {s}"));
    }
    if let Some(t) = request.max_time {
        line.push_str(&format!(" --max-time {t}"));
    }
    if request.runtime != RuntimeKind::Rapier {
        line.push_str(&format!(" --runtime {}", request.runtime.name()));
    }
    line
}

/// What a run's last [`LAST`] seconds showed: the primitives in force at each tick.
#[derive(Default)]
struct LastTicks {
    /// (time, the end effector's position, the skills whose `ConfigMotion` was in
    /// force), the last stretch only.
    ticks: Vec<(f64, nalgebra::Vector3<f64>, BTreeSet<String>)>,
}

impl RunObserver for LastTicks {
    fn row(&mut self, row: &ebt_sim::Row<'_>) {
        let skills = (row.active.split(';'))
            .filter_map(|p| p.strip_suffix("/ConfigMotion"))
            .map(|p| p.rsplit('/').next().unwrap_or(p).to_string())
            .collect();
        self.ticks.push((row.t, row.ee.x, skills));
        let since = row.t - LAST;
        let old = self.ticks.iter().take_while(|(t, ..)| *t < since).count();
        self.ticks.drain(..old);
    }
}

impl LastTicks {
    /// `switching between ...` when what was in force changed [`SWITCHES`] times or
    /// more; otherwise `still` or `moving` `under` what was in force at the end.
    fn class(&self) -> String {
        let changes = self.ticks.windows(2).filter(|w| w[0].2 != w[1].2).count();
        let names = |s: &BTreeSet<String>| match s.is_empty() {
            true => "nothing".to_string(),
            false => s.iter().cloned().collect::<Vec<_>>().join("+"),
        };
        if changes >= SWITCHES {
            let seen: BTreeSet<String> = self.ticks.iter().map(|(.., s)| names(s)).collect();
            return format!(
                "switching between {}",
                seen.into_iter().collect::<Vec<_>>().join(", ")
            );
        }
        let end = self
            .ticks
            .last()
            .map(|(.., s)| names(s))
            .unwrap_or_default();
        let path: f64 = self
            .ticks
            .windows(2)
            .map(|w| (w[1].1 - w[0].1).norm())
            .sum();
        let span = match (self.ticks.first(), self.ticks.last()) {
            (Some(a), Some(b)) if b.0 > a.0 => b.0 - a.0,
            _ => LAST,
        };
        let motion = if path / span < STILL {
            "still"
        } else {
            "moving"
        };
        format!("{motion} under {end}")
    }
}

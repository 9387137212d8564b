//! Monte-Carlo sweeps: many runs of one tree with world values drawn per trial,
//! in parallel, counted per cell (a bin of each varied key). The result depends only on the inputs and the
//! seed: each trial's random numbers come from its own seed, derived from the
//! sweep's seed and the trial's place, never from the order threads take them.

use std::sync::{Mutex, PoisonError};
use std::time::{Duration, Instant};

use rayon::prelude::*;

use crate::done::Done;
use crate::record::Record;
use crate::run;
use crate::runtime::{RuntimeKind, SceneError};
use crate::shard::Shard;
use crate::sweep_result::CellResult;
use crate::tally::{Tally, Trial};
use ebt_exec::Executor;
use ebt_lang::{Diagnostic, FileId};
use ebt_lang::{Program, SkillId};
use ebt_world::random::{splitmix, unit};

/// A varied world key (as `--set` writes it) and its bin edges, increasing: bin i
/// is [edges[i], edges[i+1]).
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// The world key.
    pub key: String,
    /// The bin edges.
    pub edges: Vec<f64>,
}

impl Axis {
    fn bins(&self) -> usize {
        self.edges.len() - 1
    }
}

/// The cells of a grid over `axes`, the first axis's bins varying slowest: each
/// cell's bin index per axis.
fn cell_bins(axes: &[Axis], mut cell: usize) -> Vec<usize> {
    let mut bins = vec![0; axes.len()];
    for (i, a) in axes.iter().enumerate().rev() {
        bins[i] = cell % a.bins();
        cell /= a.bins();
    }
    bins
}

/// How many cells a grid over `axes` has.
pub fn cell_count(axes: &[Axis]) -> usize {
    axes.iter().map(Axis::bins).product()
}

/// Each cell's bounds, one `[from, to)` per axis, in cell order.
pub fn cell_bounds(axes: &[Axis]) -> Vec<Vec<[f64; 2]>> {
    (0..cell_count(axes))
        .map(|c| {
            cell_bins(axes, c)
                .iter()
                .zip(axes)
                .map(|(&b, a)| [a.edges[b], a.edges[b + 1]])
                .collect()
        })
        .collect()
}

/// What a sweep runs: one tree, one world file, varied keys over bins, a seed.
pub struct Plan<'a> {
    /// The checked program.
    pub program: &'a Program,
    /// Its root skill.
    pub root: SkillId,
    /// The world file's text and its id in the caller's source map.
    pub world_text: &'a str,
    /// The world file's id in the caller's source map.
    pub world_file: FileId,
    /// Fixed overrides, applied before the varied one.
    pub sets: &'a [String],
    /// The varied keys: one, or several for a grid of cells.
    pub axes: &'a [Axis],
    /// Trials per cell.
    pub trials: usize,
    /// The sweep's seed: every trial's value and world seed derive from it.
    pub seed: u64,
    /// What moves the end effector.
    pub runtime: RuntimeKind,
    /// Which trials to run: all (`None`), or one shard's, whose result keeps each
    /// failure's trial index for `merge`.
    pub shard: Option<Shard>,
    /// Simulated seconds before a trial times out (default: the world's).
    pub max_time: Option<f64>,
    /// End a trial at a fixed point or a cycle as the time-out it would become (see [`run`]).
    pub early_end: bool,
    /// Run only this cell's trials (from 0), with the seeds they have in the whole
    /// sweep: the other cells stay empty. Re-checks one cell of a published sweep.
    pub only_cell: Option<usize>,
}

/// Why a sweep could not run its trials.
#[derive(Debug)]
pub enum SweepError {
    /// A trial's world or tree was refused (its first diagnostic).
    World(Diagnostic),
    /// A trial's world could not become a contact scene.
    Scene(SceneError),
    /// The thread pool could not start.
    Threads(rayon::ThreadPoolBuildError),
    /// The caller stopped the sweep ([`TrialObserver::stop`]).
    Stopped,
}

impl SweepError {
    fn world(mut diags: Vec<Diagnostic>) -> SweepError {
        SweepError::World(diags.swap_remove(0))
    }
}

impl std::fmt::Display for SweepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SweepError::World(d) => f.write_str(&d.message),
            SweepError::Scene(e) => e.fmt(f),
            SweepError::Threads(e) => e.fmt(f),
            SweepError::Stopped => f.write_str("the sweep was stopped by its caller"),
        }
    }
}

impl std::error::Error for SweepError {}

/// The seed of trial `t` of cell `c`.
pub fn trial_seed(seed: u64, c: usize, t: usize) -> u64 {
    splitmix(splitmix(seed ^ splitmix(c as u64)) ^ t as u64)
}

/// The varied values of the trial with seed `seed` in a cell with these bounds (one
/// `[from, to)` per axis), and the seed its world's own random values draw from.
pub fn trial_values(bounds: &[[f64; 2]], seed: u64) -> (Vec<f64>, u64) {
    let values = (bounds.iter().enumerate())
        .map(|(i, &[lo, hi])| lo + (hi - lo) * draw(seed, i))
        .collect();
    (values, splitmix(seed))
}

/// Where in `[0, 1)` axis `i`'s value of the trial with seed `seed` lies: axis 0
/// draws from the seed itself (one-key sweeps keep their published values), the
/// others each from a stream of their own.
fn draw(seed: u64, i: usize) -> f64 {
    if i == 0 {
        unit(seed)
    } else {
        unit(splitmix(
            seed ^ 0x9E37_79B9_7F4A_7C15u64.wrapping_mul(i as u64),
        ))
    }
}

/// The `--set` overrides a trial with these values adds to the fixed ones.
fn with_values(plan: &Plan, values: &[f64]) -> Vec<String> {
    let mut sets = plan.sets.to_vec();
    for (a, v) in plan.axes.iter().zip(values) {
        sets.push(format!("{}={v}", a.key));
    }
    sets
}

/// Builds the executor once, to find grounding problems before any trial runs.
pub fn template(plan: &Plan) -> Result<Executor, Vec<Diagnostic>> {
    let firsts: Vec<f64> = plan.axes.iter().map(|a| a.edges[0]).collect();
    let world = ebt_world::parse(
        plan.world_file,
        plan.world_text,
        &with_values(plan, &firsts),
    )?;
    ebt_exec::build(plan.program, plan.root, &world)
}

/// One trial: the world with the drawn values, a run, its outcome; `stop` is
/// asked before every tick.
fn trial(
    plan: &Plan,
    values: &[f64],
    seed: u64,
    stop: &dyn Fn() -> bool,
) -> Result<run::Report, SweepError> {
    let sets = with_values(plan, values);
    let world = ebt_world::parse_seeded(plan.world_file, plan.world_text, &sets, seed)
        .map_err(SweepError::world)?;
    // Each trial expands its own executor: it is cheap, and executors stay single-threaded.
    let mut exec = ebt_exec::build(plan.program, plan.root, &world).map_err(SweepError::world)?;
    let mut runtime = plan.runtime.build(&world).map_err(SweepError::Scene)?;
    let max_time = plan.max_time.unwrap_or(world.robot.max_time);
    let early_end = plan.early_end;
    run::run_until(
        &mut exec,
        &world,
        runtime.as_mut(),
        max_time,
        early_end,
        &mut |_| {},
        stop,
    )
    .map_err(|_| SweepError::Stopped)
}

/// Told of each trial as it finishes, and asked whether to stop (a progress bar,
/// a Python caller's records and Ctrl-C); `()` is told nothing and never stops.
pub trait TrialObserver: Sync {
    /// `trial` has finished (in any order: trials run in parallel).
    fn finished(&self, trial: &Trial<'_>) {
        let _ = trial;
    }
    /// Asked before every trial and every tick of one: `true` ends the sweep as
    /// [`SweepError::Stopped`], within a tick of each running trial.
    fn stop(&self) -> bool {
        false
    }
}

impl TrialObserver for () {}

/// A sweep's state while it runs, and what a checkpoint holds: the cells counted so
/// far (failures with their trial indices), the shard-local trials done and, in a
/// shard, what each gave.
#[derive(Clone, Debug, PartialEq)]
pub struct Progress {
    /// The cells as counted so far.
    pub cells: Vec<CellResult>,
    /// The trials counted.
    pub done: Done,
    /// In a shard: each trial's outcome, that its counts are checked against.
    pub record: Option<Record>,
}

/// Where a running sweep saves its progress, and how often.
#[derive(Clone, Copy)]
pub struct Checkpoints<'a> {
    /// Called with the progress so far.
    pub save: &'a (dyn Fn(&Progress) + Sync),
    /// At most this often.
    pub every: Duration,
}

/// Runs the trials of `plan.shard` on `jobs` threads, skipping those `resume` has
/// done and counting on from its cells. `observer` hears of each finished trial,
/// `checkpoints.save` with the progress at most every `checkpoints.every`. The
/// trials stream: memory holds the counts, the failures kept and the trials in
/// flight, whatever the trial count.
pub fn sweep(
    plan: &Plan,
    jobs: usize,
    resume: Option<Progress>,
    observer: &dyn TrialObserver,
    checkpoints: Option<Checkpoints>,
) -> Result<Progress, SweepError> {
    template(plan).map_err(SweepError::world)?;
    let per_bin = plan.trials as u64;
    let total = (cell_count(plan.axes) as u64).saturating_mul(per_bin);
    let shard = plan.shard.unwrap_or(Shard::WHOLE);
    let len = usize::try_from(shard.len(total)).unwrap_or(usize::MAX);
    let (tally, done, record) = match resume {
        Some(p) => (Tally::resume(p.cells), p.done, p.record),
        None => (Tally::new(cell_bounds(plan.axes)), Done::default(), None),
    };
    let record = record.or_else(|| plan.shard.map(|_| Record::new(len as u64)));
    let skip = done.clone();
    let bounds = cell_bounds(plan.axes);
    let state = Mutex::new((tally, done, record, Instant::now()));
    // The number of the last checkpoint written: an older one never replaces it.
    let written = Mutex::new(0u64);
    let taken = std::sync::atomic::AtomicU64::new(0);
    on_joined_pool(jobs, || {
        // A range of indices, split lazily: no list of trials is ever made.
        (0..len)
            .into_par_iter()
            .with_max_len(1)
            .filter(|&j| !skip.contains(j as u64))
            .filter(|&j| {
                plan.only_cell
                    .is_none_or(|c| shard.nth(j as u64) / per_bin == c as u64)
            })
            .try_for_each(|j| {
                let k = shard.nth(j as u64);
                let (c, t) = ((k / per_bin) as usize, (k % per_bin) as usize);
                // The world's own random values draw from a seed of their own.
                let (values, world_seed) = trial_values(&bounds[c], trial_seed(plan.seed, c, t));
                if observer.stop() {
                    return Err(SweepError::Stopped);
                }
                let report = trial(plan, &values, world_seed, &|| observer.stop())?;
                let finished = Trial {
                    index: k,
                    cell: c,
                    values,
                    seed: world_seed,
                    report: &report,
                };
                let mut s = state.lock().unwrap_or_else(PoisonError::into_inner);
                let (tally, done, record, saved) = &mut *s;
                tally.add(&finished);
                done.insert(j as u64);
                if let Some(r) = record {
                    r.set(j as u64, &report);
                }
                // Taken under the lock (clones of the counts and the runs), written outside it.
                let snapshot = (checkpoints.filter(|c| saved.elapsed() >= c.every)).map(|_| {
                    *saved = Instant::now();
                    let n = taken.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
                    let p = Progress {
                        cells: tally.snapshot(),
                        done: done.clone(),
                        record: record.clone(),
                    };
                    (n, p)
                });
                drop(s);
                if let (Some(c), Some((n, p))) = (checkpoints, snapshot) {
                    let mut last = written.lock().unwrap_or_else(PoisonError::into_inner);
                    if n > *last {
                        (c.save)(&p);
                        *last = n;
                    }
                }
                observer.finished(&finished);
                Ok::<(), SweepError>(())
            })
    })??;
    let (tally, done, record, _) = state.into_inner().unwrap_or_else(PoisonError::into_inner);
    Ok(Progress {
        cells: tally.finish(plan.shard.is_some()),
        done,
        record,
    })
}

/// Runs `f` on a pool of `jobs` threads, every one joined before it returns: a
/// dropped rayon pool's threads would linger after the sweep.
fn on_joined_pool<R: Send>(jobs: usize, f: impl FnOnce() -> R + Send) -> Result<R, SweepError> {
    let handles = Mutex::new(Vec::new());
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.max(1))
        .spawn_handler(|t| {
            let h = std::thread::Builder::new().spawn(move || t.run())?;
            handles
                .lock()
                .unwrap_or_else(PoisonError::into_inner)
                .push(h);
            Ok(())
        })
        .build()
        .map_err(SweepError::Threads)?;
    let ran = pool.install(f);
    drop(pool);
    for h in handles.into_inner().unwrap_or_else(PoisonError::into_inner) {
        // A worker's panic reached `install`'s caller already; nothing more to take.
        let _ = h.join();
    }
    Ok(ran)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trial_seeds_are_distinct_and_draws_uniform() {
        let mut seen = std::collections::HashSet::new();
        let mut sum = 0.0;
        for b in 0..10 {
            for t in 0..1000 {
                let s = trial_seed(7, b, t);
                assert!(seen.insert(s));
                let u = unit(s);
                assert!((0.0..1.0).contains(&u));
                sum += u;
            }
        }
        assert!((sum / 10_000.0 - 0.5).abs() < 0.01);
    }

    #[test]
    fn cells_run_through_the_last_axis_fastest() {
        let axes = [
            Axis {
                key: "a".into(),
                edges: vec![0.0, 1.0, 2.0],
            },
            Axis {
                key: "b".into(),
                edges: vec![0.0, 10.0, 20.0, 30.0],
            },
        ];
        assert_eq!(cell_count(&axes), 6);
        let bounds = cell_bounds(&axes);
        assert_eq!(bounds[0], vec![[0.0, 1.0], [0.0, 10.0]]);
        assert_eq!(bounds[2], vec![[0.0, 1.0], [20.0, 30.0]]);
        assert_eq!(bounds[3], vec![[1.0, 2.0], [0.0, 10.0]]);
        assert_eq!(bounds[5], vec![[1.0, 2.0], [20.0, 30.0]]);
    }

    #[test]
    fn the_axes_draw_independent_values() {
        // Correlated draws would sample a diagonal of the grid, not its cells.
        let n = 20_000;
        let (mut sxy, mut sx, mut sy) = (0.0, 0.0, 0.0);
        for t in 0..n {
            let s = trial_seed(3, 0, t);
            let (x, y) = (draw(s, 0), draw(s, 1));
            assert!((0.0..1.0).contains(&y));
            sxy += x * y;
            sx += x;
            sy += y;
        }
        let n = n as f64;
        let cov = sxy / n - (sx / n) * (sy / n);
        // Uniform variance 1/12; independent draws give |corr| ~ 1/sqrt(n) = 0.007.
        assert!((cov * 12.0).abs() < 0.03, "correlation {}", cov * 12.0);
        assert!((sy / n - 0.5).abs() < 0.01);
    }
}

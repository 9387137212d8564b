//! Monte-Carlo sweeps: many runs of one tree with a world value drawn per trial,
//! in parallel, counted per bin. The result depends only on the inputs and the
//! seed: each trial's random numbers come from its own seed, derived from the
//! sweep's seed and the trial's place, never from the order threads take them.

use std::sync::{Mutex, PoisonError};
use std::time::{Duration, Instant};

use rayon::prelude::*;

use crate::done::Done;
use crate::reports::BinResult;
use crate::run;
use crate::runtime::{RuntimeKind, SceneError};
use crate::shard::Shard;
use crate::tally::{Tally, Trial};
use ebt_exec::Executor;
use ebt_lang::{Diagnostic, FileId};
use ebt_lang::{Program, SkillId};
use ebt_world::random::{splitmix, unit};

/// What a sweep runs: one tree, one world file, a varied key over bins, a seed.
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
    /// The varied world key (as `--set` writes it).
    pub key: &'a str,
    /// Bin edges, increasing: bin i is [edges[i], edges[i+1]).
    pub edges: &'a [f64],
    /// Trials per bin.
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
    /// End a trial at a fixed point as the time-out it would become (see [`run`]).
    pub early_end: bool,
    /// Run only this bin's trials (from 0), with the seeds they have in the whole
    /// sweep: the other bins stay empty. Re-checks one bin of a published sweep.
    pub only_bin: Option<usize>,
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
        }
    }
}

impl std::error::Error for SweepError {}

/// The seed of trial `t` of bin `b`.
pub fn trial_seed(seed: u64, b: usize, t: usize) -> u64 {
    splitmix(splitmix(seed ^ splitmix(b as u64)) ^ t as u64)
}

/// Builds the executor once, to find grounding problems before any trial runs.
pub fn template(plan: &Plan) -> Result<Executor, Vec<Diagnostic>> {
    let mut sets = plan.sets.to_vec();
    sets.push(format!("{}={}", plan.key, plan.edges[0]));
    let world = ebt_world::parse(plan.world_file, plan.world_text, &sets)?;
    ebt_exec::build(plan.program, plan.root, &world)
}

/// One trial: the world with the drawn value, a run, its outcome.
fn trial(plan: &Plan, value: f64, seed: u64) -> Result<run::Report, SweepError> {
    let mut sets = plan.sets.to_vec();
    sets.push(format!("{}={value}", plan.key));
    let world = ebt_world::parse_seeded(plan.world_file, plan.world_text, &sets, seed)
        .map_err(SweepError::world)?;
    // Each trial expands its own executor: it is cheap, and executors stay single-threaded.
    let mut exec = ebt_exec::build(plan.program, plan.root, &world).map_err(SweepError::world)?;
    let mut runtime = plan.runtime.build(&world).map_err(SweepError::Scene)?;
    let max_time = plan.max_time.unwrap_or(world.robot.max_time);
    Ok(run(
        &mut exec,
        &world,
        runtime.as_mut(),
        max_time,
        plan.early_end,
        &mut |_| {},
    ))
}

/// A sweep's state while it runs, and what a checkpoint holds: the bins counted so
/// far (failures with their trial indices) and the shard-local trials done.
#[derive(Clone, Debug, PartialEq)]
pub struct Progress {
    /// The bins as counted so far.
    pub bins: Vec<BinResult>,
    /// The trials counted.
    pub done: Done,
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
/// done and counting on from its bins. `tick` is called once per finished trial,
/// `checkpoints.save` with the progress at most every `checkpoints.every`. The
/// trials stream: memory holds the counts, the failures kept and the trials in
/// flight, whatever the trial count.
pub fn sweep(
    plan: &Plan,
    jobs: usize,
    resume: Option<Progress>,
    tick: &(dyn Fn() + Sync),
    checkpoints: Option<Checkpoints>,
) -> Result<Progress, SweepError> {
    template(plan).map_err(SweepError::world)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.max(1))
        .build()
        .map_err(SweepError::Threads)?;
    let per_bin = plan.trials as u64;
    let total = (plan.edges.len() as u64 - 1).saturating_mul(per_bin);
    let shard = plan.shard.unwrap_or(Shard::WHOLE);
    let (tally, done) = match resume {
        Some(p) => (Tally::resume(p.bins), p.done),
        None => (Tally::new(plan.edges), Done::default()),
    };
    let skip = done.clone();
    let state = Mutex::new((tally, done, Instant::now()));
    pool.install(|| {
        // A range of indices, split lazily: no list of trials is ever made.
        (0..usize::try_from(shard.len(total)).unwrap_or(usize::MAX))
            .into_par_iter()
            .with_max_len(1)
            .filter(|&j| !skip.contains(j as u64))
            .filter(|&j| {
                plan.only_bin
                    .is_none_or(|b| shard.nth(j as u64) / per_bin == b as u64)
            })
            .try_for_each(|j| {
                let k = shard.nth(j as u64);
                let (b, t) = ((k / per_bin) as usize, (k % per_bin) as usize);
                let (lo, hi) = (plan.edges[b], plan.edges[b + 1]);
                let seed = trial_seed(plan.seed, b, t);
                let value = lo + (hi - lo) * unit(seed);
                // The world's own random values draw from a seed of their own.
                let world_seed = splitmix(seed);
                let report = trial(plan, value, world_seed)?;
                let mut s = state.lock().unwrap_or_else(PoisonError::into_inner);
                let (tally, done, saved) = &mut *s;
                tally.add(&Trial {
                    index: k,
                    bin: b,
                    value,
                    seed: world_seed,
                    report: &report,
                });
                done.insert(j as u64);
                if let Some(c) = checkpoints
                    && saved.elapsed() >= c.every
                {
                    // Written under the lock: checkpoints reach the file in order.
                    (c.save)(&Progress {
                        bins: tally.snapshot(),
                        done: done.clone(),
                    });
                    *saved = Instant::now();
                }
                drop(s);
                tick();
                Ok::<(), SweepError>(())
            })
    })?;
    let (tally, done, _) = state.into_inner().unwrap_or_else(PoisonError::into_inner);
    Ok(Progress {
        bins: tally.finish(plan.shard.is_some()),
        done,
    })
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
}

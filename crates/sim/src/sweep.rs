//! Monte-Carlo sweeps: many runs of one tree with a world value drawn per trial,
//! in parallel, counted per bin. The result depends only on the inputs and the
//! seed: each trial's random numbers come from its own seed, derived from the
//! sweep's seed and the trial's place, never from the order threads take them.

use std::collections::BTreeMap;

use rayon::prelude::*;

use crate::reports::{BinResult, FailureResult};
use crate::run::{self, Outcome};
use crate::runtime::{RuntimeKind, SceneError};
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
    /// Simulated seconds before a trial times out (default: the world's).
    pub max_time: Option<f64>,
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
    Ok(run::run(
        &mut exec,
        &world,
        runtime.as_mut(),
        max_time,
        &mut |_| {},
    ))
}

/// Runs every trial on `jobs` threads; `progress` is called once per finished trial.
pub fn sweep(
    plan: &Plan,
    jobs: usize,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<BinResult>, SweepError> {
    template(plan).map_err(SweepError::world)?;
    let cells: Vec<(usize, usize)> = (0..plan.edges.len() - 1)
        .flat_map(|b| (0..plan.trials).map(move |t| (b, t)))
        .collect();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.max(1))
        .build()
        .map_err(SweepError::Threads)?;
    let outcomes: Vec<Result<(f64, u64, run::Report), SweepError>> = pool.install(|| {
        cells
            .par_iter()
            .with_max_len(1)
            .map(|&(b, t)| {
                let (lo, hi) = (plan.edges[b], plan.edges[b + 1]);
                let seed = trial_seed(plan.seed, b, t);
                let value = lo + (hi - lo) * unit(seed);
                // The world's own random values draw from a seed of their own.
                let world_seed = splitmix(seed);
                let r = trial(plan, value, world_seed).map(|r| (value, world_seed, r));
                progress();
                r
            })
            .collect()
    });
    let mut bins: Vec<BinResult> = plan
        .edges
        .windows(2)
        .map(|w| BinResult {
            from: w[0],
            to: w[1],
            trials: 0,
            successes: 0,
            timeouts: 0,
            contacts: BTreeMap::new(),
            failures: Vec::new(),
        })
        .collect();
    for (&(b, _), r) in cells.iter().zip(outcomes) {
        let (value, seed, r) = r?;
        let bin = &mut bins[b];
        let ok = r.outcome == Outcome::Success;
        bin.trials += 1;
        bin.successes += usize::from(ok);
        bin.timeouts += usize::from(r.outcome == Outcome::Timeout);
        if !ok {
            bin.failures.push(FailureResult {
                value,
                seed,
                outcome: r.outcome,
                reason: r.reason.clone(),
            });
        }
        for (name, when) in &r.contacts {
            let count = bin.contacts.entry(name.clone()).or_default();
            if when.is_some() {
                count.trials += 1;
                count.successes += usize::from(ok);
            }
        }
    }
    Ok(bins)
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

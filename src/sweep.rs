//! Monte-Carlo sweeps: many runs of one tree with a world value drawn per trial,
//! in parallel, counted per bin. The result depends only on the inputs and the
//! seed: each trial's random numbers come from its own seed, derived from the
//! sweep's seed and the trial's place, never from the order threads take them.

use rayon::prelude::*;

use crate::check::{Program, SkillId};
use crate::diag::{Diagnostic, FileId};
use crate::exec::Executor;
use crate::runtime::Runtime;
use crate::sim::{self, Outcome};

/// Which runtime each trial runs on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RuntimeKind {
    Rapier,
    Free,
}

pub struct Plan<'a> {
    pub program: &'a Program,
    pub root: SkillId,
    /// The world file's text and its id in the caller's source map.
    pub world_text: &'a str,
    pub world_file: FileId,
    /// Fixed overrides, applied before the varied one.
    pub sets: &'a [String],
    pub key: &'a str,
    /// Bin edges, increasing: bin i is [edges[i], edges[i+1]).
    pub edges: &'a [f64],
    pub trials: usize,
    pub seed: u64,
    pub runtime: RuntimeKind,
    pub max_time: Option<f64>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Bin {
    pub from: f64,
    pub to: f64,
    pub trials: usize,
    pub successes: usize,
    pub timeouts: usize,
}

/// SplitMix64: a small, well-mixed generator, enough to draw one value per trial.
fn splitmix(mut x: u64) -> u64 {
    x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    x = (x ^ (x >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    x = (x ^ (x >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    x ^ (x >> 31)
}

/// The seed of trial `t` of bin `b`.
pub fn trial_seed(seed: u64, b: usize, t: usize) -> u64 {
    splitmix(splitmix(seed ^ splitmix(b as u64)) ^ t as u64)
}

/// A uniform draw in [0, 1) from a seed.
fn unit(seed: u64) -> f64 {
    (splitmix(seed) >> 11) as f64 / (1u64 << 53) as f64
}

/// Builds the executor once, to find grounding problems before any trial runs.
pub fn template(plan: &Plan) -> Result<Executor, Vec<Diagnostic>> {
    let world = crate::world::file::parse(plan.world_file, plan.world_text, plan.sets)?;
    crate::exec::build(plan.program, plan.root, &world)
}

/// One trial: the world with the drawn value, a run, its outcome.
fn trial(plan: &Plan, value: f64) -> Result<Outcome, String> {
    let mut sets = plan.sets.to_vec();
    sets.push(format!("{}={value}", plan.key));
    let world = crate::world::file::parse(plan.world_file, plan.world_text, &sets)
        .map_err(|d| d[0].message.clone())?;
    // Each trial expands its own executor: it is cheap, and executors stay single-threaded.
    let mut exec =
        crate::exec::build(plan.program, plan.root, &world).map_err(|d| d[0].message.clone())?;
    let mut runtime: Box<dyn Runtime> = match plan.runtime {
        RuntimeKind::Free => Box::new(crate::runtime::free::Free::new(&world)),
        RuntimeKind::Rapier => Box::new(crate::runtime::rapier::Rapier::new(&world)?),
    };
    let max_time = plan.max_time.unwrap_or(world.robot.max_time);
    Ok(sim::run(&mut exec, &world, runtime.as_mut(), max_time, &mut |_| {}).outcome)
}

/// Runs every trial on `jobs` threads; `progress` is called once per finished trial.
pub fn run(plan: &Plan, jobs: usize, progress: &(dyn Fn() + Sync)) -> Result<Vec<Bin>, String> {
    template(plan).map_err(|d| d[0].message.clone())?;
    let cells: Vec<(usize, usize)> = (0..plan.edges.len() - 1)
        .flat_map(|b| (0..plan.trials).map(move |t| (b, t)))
        .collect();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.max(1))
        .build()
        .map_err(|e| e.to_string())?;
    let outcomes: Vec<Result<Outcome, String>> = pool.install(|| {
        cells
            .par_iter()
            .map(|&(b, t)| {
                let (lo, hi) = (plan.edges[b], plan.edges[b + 1]);
                let value = lo + (hi - lo) * unit(trial_seed(plan.seed, b, t));
                let r = trial(plan, value);
                progress();
                r
            })
            .collect()
    });
    let mut bins: Vec<Bin> = plan
        .edges
        .windows(2)
        .map(|w| Bin {
            from: w[0],
            to: w[1],
            trials: 0,
            successes: 0,
            timeouts: 0,
        })
        .collect();
    for (&(b, _), o) in cells.iter().zip(outcomes) {
        let o = o?;
        bins[b].trials += 1;
        bins[b].successes += usize::from(o == Outcome::Success);
        bins[b].timeouts += usize::from(o == Outcome::Timeout);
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

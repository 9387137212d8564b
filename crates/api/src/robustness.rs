//! `ebt robustness`: a task's success with every uncertain parameter drawn at
//! once, each uniformly and independently over its range, and which of them
//! explain the outcome (first-order Sobol indices, `ebt_report::first_order`).
//!
//! The trials are a sweep's over one cell whose bins are the parameters' whole
//! ranges, so a trial's draws depend only on the seed and its index: two skills
//! run with one seed meet the same worlds, trial by trial, and the first n
//! trials of a run are those of a run of n.

use std::num::NonZeroUsize;
use std::path::PathBuf;
use std::sync::{Mutex, PoisonError};

use ebt_report::{SobolSettings, first_order, wilson};
use ebt_sim::{Axis, Outcome, RuntimeKind};
use serde::{Deserialize, Serialize};

use crate::error::Error;
use crate::sweep::{SweepProgress, SweepRequest, sweep};

/// What to run.
#[derive(Debug, Clone)]
pub struct RobustnessRequest {
    /// The skill file whose root skill each trial runs.
    pub file: PathBuf,
    /// The world file every trial starts from.
    pub world: PathBuf,
    /// The drawn keys, each with its range as the two edges of one bin.
    pub draws: Vec<Axis>,
    /// Trials; at least twice the bins of the indices (20).
    pub trials: usize,
    /// The seed every trial's draws derive from.
    pub seed: u64,
    /// Threads (default: the machine's cores); the result does not depend on it.
    pub jobs: Option<NonZeroUsize>,
    /// The root skill, when the file has several candidates.
    pub skill: Option<String>,
    /// Fixed overrides for every trial, `KEY=VALUE`.
    pub sets: Vec<String>,
    /// What moves the end effector.
    pub runtime: RuntimeKind,
    /// Simulated seconds before a trial times out (default: the world's).
    pub max_time: Option<f64>,
    /// End a trial at a fixed point or a cycle as the time-out it would become.
    pub early_end: bool,
    /// The largest input file read, in bytes.
    pub max_file_bytes: u64,
    /// Estimate from this earlier study's trials instead of running them: it must
    /// be this study's (the same file, world, seed, settings, draws and trials).
    pub reuse: Option<PathBuf>,
}

/// A study's result, as `--format json` prints it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Robustness {
    /// The skill file.
    pub file: String,
    /// The world file.
    pub world: String,
    /// The seed.
    pub seed: u64,
    /// The fixed overrides.
    pub sets: Vec<String>,
    /// The root skill that ran (absent in the first studies' files, as the next three).
    #[serde(default)]
    pub skill: Option<String>,
    /// A hash of the skill files' contents (the entry file and those it uses).
    #[serde(default)]
    pub file_hash: Option<String>,
    /// A hash of the world file's contents.
    #[serde(default)]
    pub world_hash: Option<String>,
    /// What moved the end effector (absent in the first studies' files).
    #[serde(default)]
    pub runtime: Option<String>,
    /// The time limit given, if one (else the world's).
    #[serde(default)]
    pub max_time: Option<f64>,
    /// Whether the request let a trial end early at rest (a noisy sensor never
    /// does; absent in the first studies' files).
    #[serde(default)]
    pub early_end: Option<bool>,
    /// The drawn keys and their ranges (SI).
    pub draws: Vec<Draw>,
    /// Trials run.
    pub trials: usize,
    /// Trials that succeeded.
    pub successes: usize,
    /// The success rate's 95 % Wilson interval, `[low, high]`.
    pub interval: [f64; 2],
    /// Equal-count bins per key of the indices' estimator.
    pub bins: usize,
    /// The bootstrap's resamples.
    pub resamples: usize,
    /// Each key's first-order index, in the order of `draws`; none when every
    /// trial ended alike (nothing to explain).
    pub indices: Option<Vec<KeyIndex>>,
    /// The indices' sum: what single keys explain (the rest is their
    /// interactions and the values not drawn); none without indices.
    #[serde(default)]
    pub explained: Option<f64>,
    /// Each trial, in trial order: its draws, its world's seed (a string: readers
    /// that hold numbers as doubles round it) and its outcome.
    pub runs: Vec<RunRecord>,
}

/// A drawn key and its range.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Draw {
    /// The key, as `--set` writes it.
    pub key: String,
    /// The range's lower end (SI).
    pub from: f64,
    /// The range's upper end (SI).
    pub to: f64,
}

/// One key's share of the outcome's variance, and the success where it is low and high.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct KeyIndex {
    /// The key.
    pub key: String,
    /// The first-order Sobol index.
    pub first_order: f64,
    /// Its 95 % bootstrap interval, `[low, high]`.
    pub interval: [f64; 2],
    /// The trials whose value lies in the lowest fifth of the range, and their successes.
    pub lowest_fifth: [usize; 2],
    /// The same in the highest fifth.
    pub highest_fifth: [usize; 2],
}

/// One trial: what it drew and how it ended (`ebt run --seed SEED --set KEY=VALUE...` replays it).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunRecord {
    /// Its value of each drawn key (SI), in the order of `draws`.
    pub values: Vec<f64>,
    /// Its world's seed.
    pub seed: String,
    /// How it ended.
    pub outcome: Outcome,
}

/// The trials as they finish, passed on to the caller's progress.
struct Collect<'a> {
    progress: &'a dyn SweepProgress,
    runs: Mutex<Vec<(u64, RunRecord)>>,
}

impl SweepProgress for Collect<'_> {
    fn start(&self, total: u64) {
        self.progress.start(total);
    }
    fn advance(&self, trials: u64) {
        self.progress.advance(trials);
    }
    fn finish(&self) {
        self.progress.finish();
    }
    fn trial(&self, trial: &ebt_sim::Trial<'_>) {
        let record = RunRecord {
            values: trial.values.clone(),
            seed: trial.seed.to_string(),
            outcome: trial.report.outcome,
        };
        let mut runs = self.runs.lock().unwrap_or_else(PoisonError::into_inner);
        runs.push((trial.index, record));
        drop(runs);
        self.progress.trial(trial);
    }
    fn stop(&self) -> bool {
        self.progress.stop()
    }
}

/// Runs the trials and estimates each key's first-order index.
pub fn robustness(
    request: &RobustnessRequest,
    progress: &dyn SweepProgress,
) -> Result<Robustness, Error> {
    let settings = SobolSettings::default();
    if request.draws.is_empty() {
        return Err(Error::refused("give at least one --draw KEY=FROM..TO"));
    }
    if let Some(a) = request.draws.iter().find(|a| a.edges.len() != 2) {
        return Err(Error::refused(format!(
            "`{}` is drawn over one range, not {} bins",
            a.key,
            a.edges.len().saturating_sub(1)
        )));
    }
    if request.trials < 2 * settings.bins {
        return Err(Error::refused(format!(
            "--trials {} is too few: the indices cut each range into {} bins of at least 2 trials",
            request.trials, settings.bins
        )));
    }
    let inputs = Inputs::of(request)?;
    if let Some(path) = &request.reuse {
        let runs = reused_runs(request, &inputs, path)?;
        return Ok(summarise(request, &inputs, runs, settings));
    }
    let collect = Collect {
        progress,
        runs: Mutex::new(Vec::with_capacity(request.trials)),
    };
    sweep(&sweep_request(request), &collect)?;
    let mut runs = collect
        .runs
        .into_inner()
        .unwrap_or_else(PoisonError::into_inner);
    runs.sort_by_key(|r| r.0);
    let runs: Vec<RunRecord> = runs.into_iter().map(|r| r.1).collect();
    Ok(summarise(request, &inputs, runs, settings))
}

/// What a study's trials depend on besides the request's flags: the root skill
/// and the contents of the skill files and the world.
struct Inputs {
    skill: String,
    file_hash: String,
    world_hash: String,
}

impl Inputs {
    fn of(r: &RobustnessRequest) -> Result<Inputs, Error> {
        let (checked, root) = crate::load::checked_root(&r.file, &r.skill, r.max_file_bytes)?;
        let skills = (0..checked.sources.len())
            .map(|i| &*checked.sources.get(ebt_lang::FileId(i as u32)).text);
        let world = ebt_lang::read_file(&r.world, r.max_file_bytes)
            .map_err(|e| Error::refused(format!("`{}`: {e}", r.world.display())))?;
        Ok(Inputs {
            skill: checked.program.skill(root).name.clone(),
            file_hash: ebt_sim::content_hash(skills),
            world_hash: ebt_sim::content_hash([&*String::from_utf8_lossy(&world)]),
        })
    }
}

/// The trials of the earlier study at `path`, if it is this request's: the same
/// inputs, and every run's draws and world seed those its trial index gives.
fn reused_runs(
    r: &RobustnessRequest,
    inputs: &Inputs,
    path: &std::path::Path,
) -> Result<Vec<RunRecord>, Error> {
    let refuse = |why: String| {
        Error::refused(format!(
            "--reuse `{}` cannot stand for this study: {why}",
            path.display()
        ))
    };
    let bytes = ebt_lang::read_file(path, r.max_file_bytes).map_err(|e| refuse(e.to_string()))?;
    let old: Robustness = serde_json::from_slice(&bytes).map_err(|e| refuse(e.to_string()))?;
    let bounds: Vec<[f64; 2]> = r.draws.iter().map(|a| [a.edges[0], a.edges[1]]).collect();
    let drawn: Vec<[f64; 2]> = old.draws.iter().map(|d| [d.from, d.to]).collect();
    let keys: Vec<&str> = r.draws.iter().map(|a| a.key.as_str()).collect();
    let old_keys: Vec<&str> = old.draws.iter().map(|d| d.key.as_str()).collect();
    let given = (
        old.file == r.file.display().to_string(),
        old.world == r.world.display().to_string(),
        old.seed == r.seed && old.sets == r.sets && old.trials == r.trials,
    );
    let how = (
        (old.runtime.as_deref()).is_none_or(|x| x == r.runtime.name()),
        old.early_end.is_none_or(|x| x == r.early_end),
        old.max_time == r.max_time,
    );
    if given != (true, true, true) || how != (true, true, true) {
        return Err(refuse(format!(
            "it ran {} on {} with seed {}, {} trials, --set {:?}, runtime {:?}, --max-time {:?} \
             and early end {:?}",
            old.file,
            old.world,
            old.seed,
            old.trials,
            old.sets,
            old.runtime,
            old.max_time,
            old.early_end
        )));
    }
    if keys != old_keys || drawn != bounds {
        return Err(refuse(format!("it drew {old_keys:?} over {drawn:?}")));
    }
    // A file of the first studies has no hashes: it is taken on its paths.
    let same = |old: &Option<String>, now: &str| old.as_deref().is_none_or(|x| x == now);
    if !same(&old.skill, &inputs.skill)
        || !same(&old.file_hash, &inputs.file_hash)
        || !same(&old.world_hash, &inputs.world_hash)
    {
        return Err(refuse(
            "its root skill, skill files or world differ from this one's (edited since?)".into(),
        ));
    }
    for (t, run) in old.runs.iter().enumerate() {
        let (values, seed) = ebt_sim::trial_values(&bounds, ebt_sim::trial_seed(r.seed, 0, t));
        if run.values != values || run.seed != seed.to_string() {
            return Err(refuse(format!(
                "its trial {t} drew other values than this study's (was the study's file edited?)"
            )));
        }
    }
    if old.runs.len() != r.trials {
        return Err(refuse(format!(
            "it lists {} runs of {}",
            old.runs.len(),
            r.trials
        )));
    }
    Ok(old.runs)
}

/// The one-cell sweep the study's trials are.
fn sweep_request(r: &RobustnessRequest) -> SweepRequest {
    SweepRequest {
        file: r.file.clone(),
        world: r.world.clone(),
        axes: r.draws.clone(),
        trials: r.trials,
        seed: r.seed,
        jobs: r.jobs,
        skill: r.skill.clone(),
        sets: r.sets.clone(),
        runtime: r.runtime,
        shard: None,
        out: None,
        resume: None,
        max_time: r.max_time,
        early_end: r.early_end,
        only_cell: None,
        max_file_bytes: r.max_file_bytes,
    }
}

/// The success rate, the indices and the conditional rates of the trials `runs`.
fn summarise(
    r: &RobustnessRequest,
    inputs: &Inputs,
    runs: Vec<RunRecord>,
    settings: SobolSettings,
) -> Robustness {
    let passed: Vec<bool> = runs.iter().map(|x| x.outcome == Outcome::Success).collect();
    let values: Vec<Vec<f64>> = runs.iter().map(|x| x.values.clone()).collect();
    let successes = passed.iter().filter(|&&p| p).count();
    let (low, high) = wilson(successes, runs.len());
    let indices: Option<Vec<KeyIndex>> = first_order(&values, &passed, settings).map(|found| {
        (r.draws.iter().enumerate().zip(found))
            .map(|((k, axis), s)| {
                let (from, to) = (axis.edges[0], axis.edges[1]);
                let fifth = (to - from) / 5.0;
                let count = |inside: &dyn Fn(f64) -> bool| {
                    let mut c = [0, 0];
                    for (v, &p) in values.iter().zip(&passed) {
                        if inside(v[k]) {
                            c[0] += 1;
                            c[1] += usize::from(p);
                        }
                    }
                    c
                };
                KeyIndex {
                    key: axis.key.clone(),
                    first_order: s.index,
                    interval: [s.interval.0, s.interval.1],
                    lowest_fifth: count(&|v| v < from + fifth),
                    highest_fifth: count(&|v| v >= to - fifth),
                }
            })
            .collect()
    });
    Robustness {
        file: r.file.display().to_string(),
        world: r.world.display().to_string(),
        seed: r.seed,
        sets: r.sets.clone(),
        skill: Some(inputs.skill.clone()),
        file_hash: Some(inputs.file_hash.clone()),
        world_hash: Some(inputs.world_hash.clone()),
        runtime: Some(r.runtime.name().to_owned()),
        max_time: r.max_time,
        early_end: Some(r.early_end),
        draws: (r.draws.iter())
            .map(|a| Draw {
                key: a.key.clone(),
                from: a.edges[0],
                to: a.edges[1],
            })
            .collect(),
        trials: runs.len(),
        successes,
        interval: [low, high],
        bins: settings.bins,
        resamples: settings.resamples,
        explained: (indices.as_ref()).map(|ix| ix.iter().map(|k| k.first_order).sum::<f64>()),
        indices,
        runs,
    }
}

impl Robustness {
    /// The study as a one-bin sweep over the joint draw (its failures listed by
    /// world seed), so that `ebt compare` pairs two studies of the same worlds.
    pub(crate) fn as_sweep(&self) -> Result<ebt_sim::SweepResult, String> {
        let mut cell = ebt_sim::CellResult::empty(vec![[0.0, 1.0]]);
        cell.trials = self.runs.len();
        for r in &self.runs {
            match r.outcome {
                Outcome::Success => cell.successes += 1,
                failed => {
                    cell.timeouts += usize::from(failed == Outcome::Timeout);
                    let seed = (r.seed.parse())
                        .map_err(|_| format!("a run's seed `{}` is not a number", r.seed))?;
                    cell.failures.push(ebt_sim::FailureResult {
                        values: vec![0.0],
                        seed,
                        outcome: failed,
                        reason: String::new(),
                        trial: None,
                    });
                }
            }
        }
        Ok(ebt_sim::SweepResult {
            // The draws name the key, so that studies of other ranges do not pair.
            keys: vec![format!("{JOINT_DRAW} ({})", self.draw_list())],
            file: self.file.clone(),
            world: self.world.clone(),
            seed: self.seed,
            trials: self.trials,
            cells: vec![cell],
            shard: None,
        })
    }

    /// `KEY=FROM..TO` of every draw, SI, comma-separated.
    fn draw_list(&self) -> String {
        let each = self
            .draws
            .iter()
            .map(|d| format!("{}={}..{}", d.key, d.from, d.to));
        each.collect::<Vec<_>>().join(", ")
    }
}

/// The one "key" a study compares over: every drawn key at once.
pub(crate) const JOINT_DRAW: &str = "joint draw";

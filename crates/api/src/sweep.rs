//! `ebt sweep`: Monte-Carlo success rates per bin, or per cell of a grid over
//! several keys; a shard of one, checkpointed and resumed.

use std::num::NonZeroUsize;
use std::path::PathBuf;

use ebt_lang::{FileId, SourceMap};
use ebt_sim::{Axis, Progress, RuntimeKind, Shard, ShardInfo, SweepIdentity, SweepResult};

use crate::checkpoint::checkpoint;
use crate::error::Error;
use crate::load::{checked_root, load_world};
use crate::sweep_file::write_atomically;
use crate::unit::key_unit;

/// What to sweep.
#[derive(Debug, Clone)]
pub struct SweepRequest {
    /// The skill file whose root skill each trial runs.
    pub file: PathBuf,
    /// The world file every trial starts from.
    pub world: PathBuf,
    /// The varied keys, each with its bins' edges (several: a grid).
    pub axes: Vec<Axis>,
    /// Trials per bin (per cell of a grid); at least 1.
    pub trials: usize,
    /// Seed of the sweep: every trial's value and world seed derive from it.
    pub seed: u64,
    /// Threads (default: the machine's cores); the result does not depend on it.
    pub jobs: Option<NonZeroUsize>,
    /// The root skill, when the file has several candidates.
    pub skill: Option<String>,
    /// Fixed overrides for every trial, `KEY=VALUE`.
    pub sets: Vec<String>,
    /// What moves the end effector.
    pub runtime: RuntimeKind,
    /// Run only this shard's trials; the result is a partial one for `merge`.
    pub shard: Option<Shard>,
    /// Write the result here; a shard keeps it up to date while it runs.
    pub out: Option<PathBuf>,
    /// Finish an interrupted shard from this checkpoint (kept up to date unless `out` is given).
    pub resume: Option<PathBuf>,
    /// Simulated seconds before a trial times out (default: the world's `robot.max_time`).
    pub max_time: Option<f64>,
    /// End a trial at a fixed point or a cycle of up to 2 s as the time-out it would become.
    pub early_end: bool,
    /// Run only this bin (cell) with the seeds its trials have in the whole sweep.
    pub only_cell: Option<usize>,
    /// The largest input file read, in bytes.
    pub max_file_bytes: u64,
}

/// Told how a sweep advances (a progress bar); `()` is told nothing.
pub trait SweepProgress: Sync {
    /// The sweep is about to run `total` trials (a resumed shard's count among them).
    fn start(&self, total: u64) {
        let _ = total;
    }
    /// `trials` more are done.
    fn advance(&self, trials: u64) {
        let _ = trials;
    }
    /// Every trial is done.
    fn finish(&self) {}
    /// `trial` has finished (told before [`advance`](Self::advance) counts it).
    fn trial(&self, trial: &ebt_sim::Trial<'_>) {
        let _ = trial;
    }
    /// Asked before every trial and every tick: `true` stops the sweep, as
    /// [`Error::Stopped`], within a tick of each running trial.
    fn stop(&self) -> bool {
        false
    }
}

/// A [`SweepProgress`] as the trial loop hears it.
struct Told<'a>(&'a dyn SweepProgress);

impl ebt_sim::TrialObserver for Told<'_> {
    fn finished(&self, trial: &ebt_sim::Trial<'_>) {
        self.0.trial(trial);
        self.0.advance(1);
    }

    fn stop(&self) -> bool {
        self.0.stop()
    }
}

impl SweepProgress for () {}

/// A sweep's account.
#[derive(Debug)]
pub struct SweepReport {
    /// The result, as `--format json` prints it.
    pub result: SweepResult,
    /// The threads it ran on.
    pub jobs: usize,
    /// Wall-clock seconds the trials took.
    pub wall_seconds: f64,
    /// The unit each key reads in for people (mm, deg, N), in the order of the axes.
    pub units: Vec<ebt_report::Unit>,
    /// Where the result was written (`out`, else `resume`), if anywhere.
    pub written: Option<PathBuf>,
}

/// Checks the file and the world, then runs the sweep's trials (a shard's, one
/// cell's), saving a shard's checkpoint as it goes and the result at the end.
pub fn sweep(request: &SweepRequest, progress: &dyn SweepProgress) -> Result<SweepReport, Error> {
    let axes = &request.axes;
    let cells = ebt_sim::cell_count(axes);
    refuse_selection(request, cells)?;
    crate::load::refuse_max_time(request.max_time)?;
    let limit = request.max_file_bytes;
    let (mut checked, root) = checked_root(&request.file, &request.skill, limit)?;
    // Load once to report a broken world with positions; trials re-parse the same text.
    let world = load_world(
        &request.world,
        &request.sets,
        request.seed,
        limit,
        false,
        &mut checked,
    )?;
    // A world no runtime can build is refused at its line, not by every trial.
    crate::load::runtime(request.runtime, &world, &mut checked)?;
    let file = FileId(checked.sources.len() as u32 - 1);
    let text = checked.sources.get(file).text.clone();
    let plan = ebt_sim::Plan {
        program: &checked.program,
        root,
        world_text: &text,
        world_file: file,
        sets: &request.sets,
        axes,
        trials: request.trials,
        seed: request.seed,
        runtime: request.runtime,
        shard: request.shard,
        max_time: request.max_time,
        early_end: request.early_end,
        only_cell: request.only_cell,
    };
    if let Err(mut d) = ebt_sim::template(&plan) {
        name_vary(&mut d, axes);
        checked.diags = d;
        return Err(Error::diagnosed(&mut checked, None));
    }
    let jobs = request
        .jobs
        .or_else(|| std::thread::available_parallelism().ok())
        .map_or(1, NonZeroUsize::get);
    let trials = (cells as u64).saturating_mul(request.trials as u64);
    let total = request.shard.unwrap_or(Shard::WHOLE).len(trials);
    progress.start(total);
    let skill = checked.program.skill(root).name.clone();
    let results = Results::new(request, &checked.sources, &text, skill);
    let resume = results.resume()?;
    if let Some(p) = &resume {
        progress.advance(p.done.len());
    }
    let out = request.out.as_ref().or(request.resume.as_ref());
    let started = std::time::Instant::now();
    let done = results
        .run_trials(&plan, jobs, resume, out, progress)
        .map_err(|why| trial_refusal(why, &world, axes, &mut checked))?;
    let wall_seconds = started.elapsed().as_secs_f64();
    let result = results.result(&done);
    if let Some(path) = out {
        write_atomically(path, &result)
            .map_err(|e| Error::refused(format!("cannot write `{}`: {e}", path.display())))?;
    }
    let units = axes
        .iter()
        .map(|x| key_unit(&request.world, &x.key, limit))
        .collect();
    Ok(SweepReport {
        result,
        jobs,
        wall_seconds,
        units,
        written: out.cloned(),
    })
}

/// Why a trial could not run, at its place: a drawn value the world refuses (in a
/// bin after the first, which the template checked) framed in the world file as
/// `--vary`'s, a scene the runtime cannot build at its object's line.
fn trial_refusal(
    why: ebt_sim::SweepError,
    world: &ebt_world::World,
    axes: &[Axis],
    checked: &mut ebt_lang::Checked,
) -> Error {
    let d = match why {
        ebt_sim::SweepError::Stopped => return Error::Stopped,
        ebt_sim::SweepError::Threads(e) => {
            return Error::refused(format!("the sweep's threads could not start: {e}"));
        }
        ebt_sim::SweepError::World(d) => d,
        ebt_sim::SweepError::Scene(e) => crate::load::scene_diagnostic(world, &e),
    };
    checked.diags.retain(ebt_lang::Diagnostic::is_error);
    checked.diags.push(d);
    name_vary(&mut checked.diags, axes);
    Error::diagnosed(checked, Some("a trial could not run".into()))
}

/// Refuses a selection of trials that runs none: no trials, a bin that does not
/// exist, one bin of a shard.
fn refuse_selection(request: &SweepRequest, cells: usize) -> Result<(), Error> {
    if request.trials == 0 {
        return Err(Error::refused("--trials must be at least 1"));
    }
    if let Some(b) = request.only_cell
        && b >= cells
    {
        let what = if request.axes.len() == 1 {
            "bin"
        } else {
            "cell"
        };
        return Err(Error::refused(format!(
            "--only-bin {b} names no {what}: the {cells} {what}s are 0 to {}",
            cells - 1
        )));
    }
    if request.only_cell.is_some() && request.shard.is_some() {
        return Err(Error::refused("--only-bin and --shard do not combine"));
    }
    Ok(())
}

/// The varied keys are applied as `--set`s; their refusals say they are `--vary`'s.
fn name_vary(diags: &mut [ebt_lang::Diagnostic], axes: &[Axis]) {
    for axis in axes {
        let as_set = format!("cannot apply `--set {}=", axis.key);
        // Any code: the world names the `--set` it could not apply in the message.
        for x in diags.iter_mut() {
            let Some(at) = x.message.find(&as_set) else {
                continue;
            };
            let rest = &x.message[at + as_set.len()..];
            let Some(end) = rest.find('`') else {
                continue;
            };
            // The first edge is the template's; a later bin's drawn value is named.
            let value = &rest[..end];
            let named = if value == axis.edges[0].to_string() {
                format!("--vary {}", axis.key)
            } else {
                format!("--vary {} drew {value}", axis.key)
            };
            let whole = at..at + as_set.len() + end + 1;
            x.message.replace_range(whole, &named);
        }
    }
}

/// The sweep's result at any point: the request it answers, and what ties a
/// partial result to its sweep (every input that can change an outcome).
struct Results<'a> {
    request: &'a SweepRequest,
    file_hash: String,
    world_hash: String,
    identity: SweepIdentity,
}

impl<'a> Results<'a> {
    /// The sweep a partial result belongs to: the skill files (every source but the
    /// world, loaded last: the entry file and every file reached through `use`), the
    /// world's text, the root `skill` and the request's settings.
    fn new(
        request: &'a SweepRequest,
        sources: &SourceMap,
        world_text: &str,
        skill: String,
    ) -> Results<'a> {
        let skills = (0..sources.len() - 1).map(|i| &*sources.get(FileId(i as u32)).text);
        let r = request;
        Results {
            request,
            file_hash: ebt_sim::content_hash(skills),
            world_hash: ebt_sim::content_hash([world_text]),
            identity: SweepIdentity {
                ebt: crate::VERSION.to_owned(),
                skill,
                sets: r.sets.clone(),
                bins: r.axes.iter().map(|a| a.edges.clone()).collect(),
                max_time: r.max_time,
                runtime: r.runtime.name().to_owned(),
                early_end: r.early_end,
            },
        }
    }

    /// The shard's information: which shard, of which sweep, what its trials gave.
    fn shard_info(&self, shard: Shard, progress: &Progress) -> ShardInfo {
        ShardInfo {
            index: shard.index,
            count: shard.count,
            file_hash: self.file_hash.clone(),
            world_hash: self.world_hash.clone(),
            done: progress.done.ranges().to_vec(),
            identity: Some(self.identity.clone()),
            record: progress.record.clone(),
        }
    }

    /// The result of the trials counted in `progress`.
    fn result(&self, progress: &Progress) -> SweepResult {
        let r = self.request;
        SweepResult {
            keys: r.axes.iter().map(|x| x.key.clone()).collect(),
            file: r.file.display().to_string(),
            world: r.world.display().to_string(),
            seed: r.seed,
            trials: r.trials,
            cells: progress.cells.clone(),
            shard: r.shard.map(|s| self.shard_info(s, progress)),
        }
    }

    /// The checkpoint to resume from, if the request names one (only a shard resumes).
    fn resume(&self) -> Result<Option<Progress>, Error> {
        let r = self.request;
        match (&r.resume, r.shard) {
            (None, _) => Ok(None),
            (Some(path), Some(_)) => {
                let this = self.result(&Progress {
                    cells: Vec::new(),
                    done: ebt_sim::Done::default(),
                    record: None,
                });
                checkpoint(path, r.max_file_bytes, &this).map(Some)
            }
            (Some(_), None) => Err(Error::refused(
                "--resume continues a shard: give its --shard I/N",
            )),
        }
    }

    /// Runs the trials; a shard written to a file keeps it up to date (every second):
    /// the file is its checkpoint.
    fn run_trials(
        &self,
        plan: &ebt_sim::Plan,
        jobs: usize,
        resume: Option<Progress>,
        out: Option<&PathBuf>,
        progress: &dyn SweepProgress,
    ) -> Result<Progress, ebt_sim::SweepError> {
        let save = |p: &Progress| {
            if let Some(path) = out {
                let _ = write_atomically(path, &self.result(p));
            }
        };
        let checkpoints =
            (self.request.shard.is_some() && out.is_some()).then_some(ebt_sim::Checkpoints {
                save: &save,
                every: std::time::Duration::from_secs(1),
            });
        let done = ebt_sim::sweep(plan, jobs, resume, &Told(progress), checkpoints)?;
        progress.finish();
        Ok(done)
    }
}

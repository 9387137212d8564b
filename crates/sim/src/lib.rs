//! What moves the end effector, and the runs that use it: the runtimes
//! (contact-free and rapier), one run's loop, and sweeps of many runs.
//!
//! | what | items |
//! |---|---|
//! | runtimes | the [`Runtime`] trait, [`Free`], [`Rapier`]; [`RuntimeKind`] picks one by name; [`SceneError`] |
//! | one run | [`run`]: ticks, controller steps, the goal → [`Report`] with its [`Outcome`]; each tick a [`Row`]; [`run_until`] a caller can stop ([`Stopped`]) |
//! | for tools | [`RunSummary`], [`SweepResult`] (`--format json`; `curve`, `map` and `merge` read the latter back) |
//! | many processes | a [`Shard`] of a sweep, [`merge`] of the shards' results ([`MergeError`], [`Untrusted`]) and [`resume`] from a checkpoint ([`ResumeError`]); a shard's [`SweepIdentity`] and [`Record`]; [`content_hash`] |
//! | many runs | [`sweep`] over a [`Plan`] of one or more [`Axis`] → [`CellResult`]s with their [`FailureResult`]s; each [`Trial`] told to a [`TrialObserver`], which may stop it; [`trial_seed`]; [`template`] |

mod done;
mod identity;
mod merge;
mod record;
mod reports;
mod resume;
mod run;
mod runs;
mod runtime;
mod shard;
mod sweep;
mod sweep_json;
mod sweep_result;
mod tally;
mod untrusted;
mod verify;

pub use done::Done;
pub use identity::Difference;
pub use merge::{MergeError, merge};
pub use record::Record;
pub use reports::{GoalSummary, RunSummary};
pub use resume::{ResumeError, resume};
pub use run::{Outcome, Report, Row, Stopped, run, run_until};
pub use runtime::{Free, Rapier, Runtime, RuntimeKind, SceneError, Sensing};
pub use shard::{Shard, content_hash};
pub use sweep::{
    Axis, Checkpoints, Plan, Progress, SweepError, TrialObserver, cell_bounds, cell_count, sweep,
    template, trial_seed, trial_values,
};
pub use sweep_result::{
    CellResult, ContactCount, FailureResult, ShardInfo, SweepIdentity, SweepResult,
};
pub use tally::{FAILURES_KEPT, Trial};
pub use untrusted::{CellName, Count, Untrusted};

//! What moves the end effector, and the runs that use it: the runtimes
//! (contact-free and rapier), one run's loop, and sweeps of many runs.
//!
//! | what | items |
//! |---|---|
//! | runtimes | the [`Runtime`] trait, [`Free`], [`Rapier`]; [`RuntimeKind`] picks one by name; [`SceneError`] |
//! | one run | [`run`]: ticks, controller steps, the goal → [`Report`] with its [`Outcome`]; each tick a [`Row`] |
//! | for tools | [`RunSummary`], [`SweepResult`] (`--format json`; `curve` reads the latter back) |
//! | many runs | [`sweep`] over a [`Plan`] → [`BinResult`]s with their [`FailureResult`]s; [`trial_seed`]; [`template`] |

mod reports;
mod run;
mod runtime;
mod sweep;

pub use reports::{BinResult, ContactCount, FailureResult, GoalSummary, RunSummary, SweepResult};
pub use run::{Outcome, Report, Row, run};
pub use runtime::{Free, Rapier, Runtime, RuntimeKind, SceneError, Sensing};
pub use sweep::{Plan, SweepError, sweep, template, trial_seed};

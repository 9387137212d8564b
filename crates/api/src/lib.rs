//! The commands of `ebt` as library functions: each takes a typed request and
//! returns a typed report, or an [`Error`] carrying the diagnostics and sources
//! to render. Nothing here prints or exits; the `ebt` binary, Python bindings and
//! a ROS 2 runtime print and map the outcome as each needs.
//!
//! | command | function | request → report |
//! |---|---|---|
//! | `ebt check` | [`check()`], [`check_text`] (text in memory), [`check_report`] | [`CheckRequest`] → a [`CheckedFile`] per file → the JSON [`ebt_lang::CheckReport`] |
//! | `ebt run` | [`run()`], [`run_observed`] | [`RunRequest`] → [`RunReport`] (trace and plot written; a [`RunObserver`] sees each row, may stop it) |
//! | `ebt enumerate` | [`enumerate()`] | [`EnumerateRequest`] → [`Enumeration`] |
//! | `ebt sweep` | [`sweep()`] | [`SweepRequest`], a [`SweepProgress`] → [`SweepReport`] |
//! | `ebt tree` | [`tree()`] | [`TreeRequest`] → the drawing |
//! | `ebt fmt` | [`fmt()`] | [`FmtRequest`] → a [`FmtFile`] per file |
//! | `ebt merge` | [`merge()`] | [`MergeRequest`] → the merged `SweepResult` |
//! | `ebt compare` | [`compare()`] | [`CompareRequest`] → [`Comparison`]: per bin, each pair's [`PairedCell`] and the pooled one |
//! | `ebt failures` | [`failures()`] | [`FailuresRequest`] → [`Failures`]: a sweep's failed trials replayed, by how they ended |
//! | `ebt curve` | [`curve()`] | [`CurveRequest`] → the SVG written |
//! | `ebt map` | [`map()`] | [`MapRequest`] → the SVG written |
//! | `ebt robustness` | [`robustness()`] | [`RobustnessRequest`], a [`SweepProgress`] → [`Robustness`]: the success rate over jointly drawn keys, each key's first-order Sobol index |
//! | `ebt indices` | [`indices()`] | [`IndicesRequest`] → the SVG written |
//! | a sweep's varied keys | [`axes`] | `--vary`, `--bins` → the [`ebt_sim::Axis`]es, checked against each key's dimension, and the warnings of bare numbers |
//! | the thread to run on | [`big_stack`] ([`STACK_BYTES`]) | deep trees recurse |
//! | refusals | [`Error`], [`Diagnostics`] | |

mod check;
mod check_text;
mod checkpoint;
mod compare;
mod curve;
mod enumerate;
mod error;
mod failures;
mod format;
mod indices;
mod load;
mod map;
mod merge;
mod robustness;
mod run;
mod stack;
mod sweep;
mod sweep_file;
#[cfg(test)]
mod tests;
mod trace;
mod tree;
mod unit;
mod vary;

pub use check::{CheckRequest, CheckedFile, check, check_report};
pub use check_text::check_text;
pub use compare::{
    BinComparison, CompareRequest, Comparison, Difference, FilePair, PairedCell, Rate, compare,
};
pub use curve::{CurveRequest, curve};
pub use enumerate::{EnumerateRequest, Enumeration, SUMMARY_BUDGET, Safety, enumerate};
pub use error::{Diagnostics, Error};
pub use failures::{FailureBin, FailureClass, Failures, FailuresRequest, failures};
pub use format::{FmtFile, FmtOutcome, FmtRequest, ReadFailure, fmt};
pub use indices::{IndicesRequest, indices};
pub use map::{MapRequest, map};
pub use merge::{MergeRequest, merge};
pub use robustness::{Draw, KeyIndex, Robustness, RobustnessRequest, RunRecord, robustness};
pub use run::{RobotRun, RunObserver, RunReport, RunRequest, run, run_observed};
pub use stack::{STACK_BYTES, big_stack};
pub use sweep::{SweepProgress, SweepReport, SweepRequest, sweep};
pub use tree::{TreeFormat, TreeRequest, tree};
pub use vary::axes;

/// This build: the package version and the git commit it was built from
/// (`0.1.0 (abc123def456)`, `-dirty` if the work tree differed), or the version
/// alone when built without git. A sweep's identity records it.
pub const VERSION: &str = env!("EBT_BUILD");

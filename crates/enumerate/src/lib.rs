//! Every motion combination a tree can produce (paper Sec. III-D, last point):
//! the sets of `ConfigMotion` instances that can be in force together in one
//! tick, as a sound over-approximation, with their merged configuration,
//! overlaps and safety verdicts. The reasoning is in docs/enumerate.md.
//!
//! Families of sets live in a ZDD (`zdd.rs`), so that 40 optional branches
//! (2^40 sets) are 40 nodes, counted without listing them.
//!
//! | what | items |
//! |---|---|
//! | analyse | [`analyse`] an executor's tree → [`Analysis`] (the family of sets, what was [`Pruned`]) |
//! | describe | [`describe`] one set → [`Combination`] (merged configuration, overlaps, [`Violation`]s) |
//! | for tools | [`EnumerationReport`] (`--format json`) |
//! | judge all | [`deltas`] then [`summarise`] → [`Summary`], without listing the sets |
//! | without a world | [`stand_in_world`]: objects for every parameter, so a tree builds |

mod analysis;
mod describe;
mod factored;
mod prune;
mod report;
mod safety;
mod zdd;

pub use analysis::{Analysis, analyse, stand_in_world};
pub use describe::{Combination, MergedConfig, OscillationReport, Overlap, describe};
pub use factored::summarise;
pub use prune::Pruned;
pub use report::{
    CombinationReport, Count, EnumerationReport, PrunedReport, SafetyReport, SetSafety,
};
pub use safety::{Delta, Summary, Violation, ViolationDetail, ViolationReport, deltas};
pub use zdd::{Id, Zdd};

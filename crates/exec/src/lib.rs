//! The executor: a checked program expanded into instances, grounded in a world,
//! and ticked (paper Sec. III-B to III-D; the rules are in docs/semantics.md).
//!
//! Every use of a skill is an instance with its own state. The blackboard is a
//! vector of slots, one per key, so a tick reads and writes it without hashing
//! or allocating. Primitives are the registered built-ins; skill names exist
//! only in skill files. What is built stays apart from what a run changes: a
//! [`Tree`] does not change once built, a [`Memory`] is one run's state, and an
//! [`Executor`] holds the two.
//!
//! | what | items |
//! |---|---|
//! | build | [`build`] a checked program's tree under a root, grounded in a world → [`Executor`]; [`ground_check`] for `ebt check --world`, with [`world_lint`] (what only a world tells) |
//! | tick | [`Executor::tick`] with a [`TickInput`] → [`Status`] ([`Status::name`] as traces write it); [`Executor::merge`] of the contributions alive ([`Executor::merge_of`] of any set) |
//! | the instance tree | [`Tree`] of [`Node`]s addressed by [`NodeId`], [`NodeKind`], [`Guard`] and its [`Test`], [`ResolvedSetting`], [`Input`] |
//! | explanations | [`Executor::cause`] of a failed root, [`Executor::why`] of one node ([`Cause`], [`Reading`]), [`Executor::running_leaves`] at a time-out |
//! | state | [`Memory`] of a run, the blackboard's [`BlackboardValue`]s |

mod blackboard;
mod build;
mod executor;
mod expand;
mod explain;
mod ground;
mod lint;
mod memory;
mod merge;
mod node_id;
#[cfg(test)]
mod tests;
mod tick;
mod tree;

pub use blackboard::{BlackboardValue, Input};
pub use build::{build, ground_check};
pub use executor::{Executor, TickInput};
pub use explain::{Cause, Reading};
pub use lint::world_lint;
pub use memory::{Memory, Status};
pub use node_id::NodeId;
pub use tick::TIME_SLACK;
pub use tree::{Guard, Node, NodeKind, ResolvedSetting, Test, Tree};

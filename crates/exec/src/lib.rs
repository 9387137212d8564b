//! The executor: a checked program expanded into instances, grounded in a world,
//! and ticked (paper Sec. III-B to III-D; the rules are in docs/semantics.md).
//!
//! Every use of a skill is an instance with its own state. The blackboard is a
//! vector of slots, one per key, so a tick reads and writes it without hashing
//! or allocating. Primitives are the registered built-ins; skill names exist
//! only in skill files.
//!
//! | what | items |
//! |---|---|
//! | build | [`build`] a checked program's tree under a root, grounded in a world → [`Executor`]; [`ground_check`] for `ebt check --world`, with [`world_lint`] (what only a world tells) |
//! | tick | [`Executor::tick`] with a [`TickInput`] → [`Status`]; [`Executor::merge`] of the contributions alive |
//! | the instance tree | [`Node`], [`NodeKind`], [`Guard`] and its [`Test`], [`ResolvedSetting`], [`Input`] |
//! | explanations | [`Executor::cause`] of a failed root, [`Executor::why`] of one node ([`Cause`], [`Reading`]), [`Executor::running_leaves`] at a time-out |
//! | state | [`NodeMemory`], the blackboard's [`BlackboardValue`]s |

mod build;
mod executor;
mod explain;
mod lint;
mod tick;

pub use build::{build, ground_check};
pub use executor::{
    BlackboardValue, Executor, Guard, Input, Node, NodeKind, NodeMemory, ResolvedSetting, Status,
    Test, TickInput,
};
pub use explain::{Cause, Reading};
pub use lint::world_lint;

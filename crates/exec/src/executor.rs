//! The executor: a [`Tree`] with the [`Memory`] of one run, and what a tick reads from outside.

use ebt_lang::Processor;
use ebt_motion::EeState;
use ebt_world::{State, World};

use crate::blackboard::BlackboardValue;
use crate::memory::{Memory, Status};
use crate::node_id::NodeId;
use crate::tree::{NodeKind, Tree};

/// An expanded, grounded tree with the state of one run, ready to tick.
#[derive(Clone, Debug)]
pub struct Executor {
    pub(crate) tree: Tree,
    pub(crate) memory: Memory,
}

/// What a tick needs from outside the tree.
pub struct TickInput<'a> {
    /// The world, for object facts.
    pub world: &'a World,
    /// The sensed state and believed poses.
    pub state: &'a State,
    /// The end effector's state.
    pub ee: &'a EeState,
    /// Simulated time at this tick.
    pub t: f64,
    /// Seconds between ticks.
    pub tick_period: f64,
    /// Speed below which the end effector counts as settled (m/s).
    pub settle_speed: f64,
    /// How long the end effector must stay below `settle_speed` to have settled (s).
    pub settle_time: f64,
}

impl Executor {
    /// A run of `tree` that has not ticked yet.
    pub(crate) fn new(tree: Tree) -> Executor {
        Executor {
            memory: Memory::new(&tree),
            tree,
        }
    }

    /// The tree, as built.
    pub fn tree(&self) -> &Tree {
        &self.tree
    }

    /// The run's state.
    pub fn memory(&self) -> &Memory {
        &self.memory
    }

    /// Ticks so far.
    pub fn tick_count(&self) -> u64 {
        self.memory.tick_count
    }

    /// The `ConfigMotion` instances in force after the last tick, in tick order.
    pub fn active(&self) -> &[NodeId] {
        &self.memory.active
    }

    /// The blackboard's values now, by slot (the keys are the tree's).
    pub fn blackboard(&self) -> &[BlackboardValue] {
        &self.memory.blackboard
    }

    /// What node `n` returned in the last tick, or `None` if it was not visited (idle).
    pub fn last_status(&self, n: NodeId) -> Option<Status> {
        self.memory.last_status(n)
    }

    /// The paths of the contributions alive now, joined by `;`.
    pub fn active_paths(&self, out: &mut String) {
        out.clear();
        for (i, &n) in self.memory.active.iter().enumerate() {
            if i > 0 {
                out.push(';');
            }
            out.push_str(self.tree.path(n));
        }
    }

    /// Whether a status may change with time alone: a running `Wait` or `Timeout`, or
    /// a `MotionCtrl` counting its settle time. Without one, a tree whose inputs stay
    /// the same gives the same statuses tick after tick.
    pub fn clocked(&self) -> bool {
        fn timed(p: &Processor) -> bool {
            match p {
                Processor::Timeout(..) => true,
                Processor::NoFail(inner) | Processor::RetryOnFail(inner, _) => timed(inner),
                _ => false,
            }
        }
        let mem = &self.memory;
        self.tree
            .nodes
            .iter()
            .enumerate()
            .any(|(i, n)| match &n.kind {
                NodeKind::Wait(_) => mem.running[i],
                NodeKind::MotionCtrl => mem.started[i].is_some(),
                NodeKind::Compound(p) => mem.running[i] && timed(self.tree.processor(*p)),
                _ => false,
            })
    }
}

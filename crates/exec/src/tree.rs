//! The instance tree as built: nodes, their guards and settings, the processors of
//! compound nodes and the blackboard's keys. It does not change while it runs; what
//! changes is a run's [`Memory`](crate::Memory).

use std::ops::Range;
use std::rc::Rc;

use ebt_lang::allen::{Allen, Axis};
use ebt_lang::params::MgParam;
use ebt_lang::sensed::Sensed;
use ebt_lang::{Cmp, Processor};

use crate::blackboard::{BlackboardValue, Input};
use crate::node_id::NodeId;

/// One Table I setting of a `ConfigMotion` instance.
#[derive(Clone, Copy, Debug)]
pub struct ResolvedSetting {
    /// The Table I parameter.
    pub param: MgParam,
    /// The axis (0, 1, 2), or none for the whole vector.
    pub axis: Option<u8>,
    /// The value.
    pub value: Input,
}

/// What a node is.
#[derive(Clone, Debug)]
pub enum NodeKind {
    /// A compound skill: its processor (an index for [`Tree::processor`]) over its children.
    Compound(u32),
    /// A built-in `ConfigMotion`: its settings, in order.
    Config(Vec<ResolvedSetting>),
    /// A built-in `MotionCtrl`.
    MotionCtrl,
    /// A built-in `Wait`: its duration (s).
    Wait(Input),
}

/// A condition with its objects resolved to blackboard slots.
#[derive(Clone, Debug)]
pub enum Test {
    /// A fact that cannot change during a run (type, grounding, static property, scene graph).
    Fixed(bool),
    /// A sensed property compared with a value.
    Sensed {
        /// The blackboard slot of the object.
        slot: u32,
        /// The property.
        what: Sensed,
        /// The comparison.
        op: Cmp,
        /// The value compared with (SI).
        value: f64,
    },
    /// An Allen relation on one axis between two objects' boxes.
    Allen {
        /// The slot of the object the relation is stated of.
        dst: u32,
        /// The relation.
        rel: Allen,
        /// The axis.
        axis: Axis,
        /// The slot of the object it is relative to.
        src: u32,
    },
    /// A fact of the grounding, by index, while the tree is built; replaced by `Fixed` before it runs.
    Pending(u32),
}

/// A pre- or post-condition of an instance.
#[derive(Clone, Debug)]
pub struct Guard {
    /// What it tests.
    pub cond: Test,
    /// Written with `!`.
    pub negated: bool,
    /// The condition as the skill writes it, with its parameters' names (for explanations).
    pub text: String,
}

/// A node of the instance tree.
#[derive(Clone, Debug)]
pub struct Node {
    /// What the node is.
    pub kind: NodeKind,
    /// The node's path in the tree, for traces: `insert_piston/behaviours/shake/ConfigMotion`.
    pub path: String,
    /// Where its children are in [`Tree`]'s child list.
    pub(crate) children: Range<u32>,
    /// Its pre-conditions.
    pub pre: Vec<Guard>,
    /// Its post-conditions.
    pub post: Vec<Guard>,
    /// Blackboard assignments made when the node is ticked: (slot, value).
    pub(crate) assign: Vec<(u32, BlackboardValue)>,
    /// The node after this one's subtree in preorder (one past the last node for the last subtree).
    pub(crate) end: NodeId,
}

/// An expanded, grounded tree: what stays the same from tick to tick and run to run.
#[derive(Clone, Debug)]
pub struct Tree {
    /// The instances, in preorder.
    pub(crate) nodes: Vec<Node>,
    /// The processors of compound nodes, shared between runs of the same program.
    pub(crate) procs: Rc<[Processor]>,
    /// Every node's children, each node's a contiguous range.
    pub(crate) children: Vec<NodeId>,
    /// Blackboard keys, by slot.
    pub(crate) keys: Vec<String>,
    /// The blackboard as a run starts: the literals of the declarations, the grounded objects.
    pub(crate) initial: Vec<BlackboardValue>,
    /// The world's slack for Allen relations (m).
    pub(crate) tolerance: f64,
}

impl Tree {
    /// The instances, in preorder (a node's index is its [`NodeId`]).
    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    /// Each node with its id, in preorder.
    pub fn iter(&self) -> impl Iterator<Item = (NodeId, &Node)> {
        self.nodes
            .iter()
            .enumerate()
            .map(|(i, n)| (NodeId::at(i), n))
    }

    /// Every node's id, in preorder.
    pub fn ids(&self) -> impl DoubleEndedIterator<Item = NodeId> + use<> {
        (0..self.nodes.len()).map(NodeId::at)
    }

    /// How many nodes the tree has.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Whether the tree has no nodes (never, for a built tree: it has a root).
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// Node `n`.
    pub fn node(&self, n: NodeId) -> &Node {
        &self.nodes[n.index()]
    }

    /// Node `n`'s path in the tree.
    pub fn path(&self, n: NodeId) -> &str {
        &self.nodes[n.index()].path
    }

    /// The node at `path`, if there is one.
    pub fn find(&self, path: &str) -> Option<NodeId> {
        self.nodes
            .iter()
            .position(|n| n.path == path)
            .map(NodeId::at)
    }

    /// The children of node `n`, in order.
    pub fn children(&self, n: NodeId) -> &[NodeId] {
        let r = &self.nodes[n.index()].children;
        &self.children[r.start as usize..r.end as usize]
    }

    /// The nodes of `n`'s subtree (`n` first), as indices: subtrees are contiguous in preorder.
    pub(crate) fn subtree(&self, n: NodeId) -> Range<usize> {
        n.index()..self.nodes[n.index()].end.index()
    }

    /// The processor of a compound node, by the index its [`NodeKind::Compound`] holds.
    pub fn processor(&self, p: u32) -> &Processor {
        &self.procs[p as usize]
    }

    /// Blackboard keys, by slot.
    pub fn keys(&self) -> &[String] {
        &self.keys
    }

    /// The blackboard as a run starts, by slot.
    pub fn initial_blackboard(&self) -> &[BlackboardValue] {
        &self.initial
    }

    /// How many `ConfigMotion` instances the tree has: the most that can be in force at once.
    pub(crate) fn contributions(&self) -> usize {
        self.nodes
            .iter()
            .filter(|x| matches!(x.kind, NodeKind::Config(_)))
            .count()
    }
}

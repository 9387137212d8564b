//! How nodes of the instance tree are named: their preorder position, typed.

/// A node of the instance tree, by its position in preorder (the root is 0).
///
/// Every per-node table of the tree and of a run's memory is indexed by it, so a
/// subtree is the contiguous range from its root to the node after it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct NodeId(u32);

impl NodeId {
    /// The root of the tree.
    pub const ROOT: NodeId = NodeId(0);

    /// The node at preorder position `n`.
    pub const fn new(n: u32) -> NodeId {
        NodeId(n)
    }

    /// Its preorder position.
    pub const fn get(self) -> u32 {
        self.0
    }

    /// Its preorder position, as an index into per-node tables.
    pub const fn index(self) -> usize {
        self.0 as usize
    }

    /// The node at index `i` of a per-node table; `build` refuses trees of more
    /// than a million nodes, so every index fits.
    pub(crate) const fn at(i: usize) -> NodeId {
        NodeId(i as u32)
    }
}

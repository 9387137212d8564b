//! Zero-suppressed decision diagrams: families of sets of tree nodes, shared
//! and canonical, so that 2^40 combinations of 40 branches take 40 nodes.
//!
//! A node `(v, lo, hi)` is the family `lo ∪ { s ∪ {v} : s ∈ hi }`, where every
//! variable below it is greater than `v`. Terminal 0 is the empty family,
//! terminal 1 the family holding only the empty set.

use std::collections::HashMap;

use ebt_exec::NodeId;

/// A node of a [`Zdd`]: [`EMPTY`], [`UNIT`] or an internal node's index.
pub type Id = u32;
pub(crate) const EMPTY: Id = 0;
pub(crate) const UNIT: Id = 1;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
struct Node {
    /// The variable's node id, `u32::MAX` in the terminals (after every variable).
    var: u32,
    lo: Id,
    hi: Id,
}

/// A zero-suppressed decision diagram: families of sets of node indices, shared and canonical.
#[derive(Default)]
pub struct Zdd {
    nodes: Vec<Node>,
    unique: HashMap<Node, Id>,
    union_memo: HashMap<(Id, Id), Id>,
    join_memo: HashMap<(Id, Id), Id>,
}

impl Zdd {
    /// A diagram with only the two terminals.
    pub fn new() -> Zdd {
        let term = Node {
            var: u32::MAX,
            lo: 0,
            hi: 0,
        };
        Zdd {
            nodes: vec![term, term],
            ..Default::default()
        }
    }

    fn node(&mut self, var: u32, lo: Id, hi: Id) -> Id {
        if hi == EMPTY {
            return lo;
        }
        let n = Node { var, lo, hi };
        if let Some(&id) = self.unique.get(&n) {
            return id;
        }
        let id = self.nodes.len() as Id;
        self.nodes.push(n);
        self.unique.insert(n, id);
        id
    }

    /// `{{v}}`.
    pub fn single(&mut self, v: NodeId) -> Id {
        self.node(v.get(), EMPTY, UNIT)
    }

    /// The union of two families.
    pub fn union(&mut self, a: Id, b: Id) -> Id {
        if a == EMPTY || a == b {
            return b;
        }
        if b == EMPTY {
            return a;
        }
        let key = (a.min(b), a.max(b));
        if let Some(&r) = self.union_memo.get(&key) {
            return r;
        }
        let (na, nb) = (self.nodes[a as usize], self.nodes[b as usize]);
        let r = match (a, b) {
            (UNIT, _) => {
                let lo = self.union(UNIT, nb.lo);
                self.node(nb.var, lo, nb.hi)
            }
            (_, UNIT) => {
                let lo = self.union(na.lo, UNIT);
                self.node(na.var, lo, na.hi)
            }
            _ if na.var < nb.var => {
                let lo = self.union(na.lo, b);
                self.node(na.var, lo, na.hi)
            }
            _ if nb.var < na.var => {
                let lo = self.union(a, nb.lo);
                self.node(nb.var, lo, nb.hi)
            }
            _ => {
                let lo = self.union(na.lo, nb.lo);
                let hi = self.union(na.hi, nb.hi);
                self.node(na.var, lo, hi)
            }
        };
        self.union_memo.insert(key, r);
        r
    }

    /// `{ x ∪ y : x ∈ a, y ∈ b }`.
    pub fn join(&mut self, a: Id, b: Id) -> Id {
        if a == EMPTY || b == EMPTY {
            return EMPTY;
        }
        if a == UNIT {
            return b;
        }
        if b == UNIT {
            return a;
        }
        let key = (a.min(b), a.max(b));
        if let Some(&r) = self.join_memo.get(&key) {
            return r;
        }
        let (na, nb) = (self.nodes[a as usize], self.nodes[b as usize]);
        let r = if na.var < nb.var {
            let lo = self.join(na.lo, b);
            let hi = self.join(na.hi, b);
            self.node(na.var, lo, hi)
        } else if nb.var < na.var {
            let lo = self.join(a, nb.lo);
            let hi = self.join(a, nb.hi);
            self.node(nb.var, lo, hi)
        } else {
            // Both may hold v: x ∪ y holds it when either does.
            let lo = self.join(na.lo, nb.lo);
            let h1 = self.join(na.hi, nb.hi);
            let h2 = self.join(na.hi, nb.lo);
            let h3 = self.join(na.lo, nb.hi);
            let h12 = self.union(h1, h2);
            let hi = self.union(h12, h3);
            self.node(na.var, lo, hi)
        };
        self.join_memo.insert(key, r);
        r
    }

    /// The sets of `f` that do not hold a member of `a` and a member of `b` at once.
    pub fn without_cross(&mut self, f: Id, a: &[NodeId], b: &[NodeId]) -> Id {
        let a: std::collections::HashSet<u32> = a.iter().map(|v| v.get()).collect();
        let b: std::collections::HashSet<u32> = b.iter().map(|v| v.get()).collect();
        let mut memo = HashMap::new();
        self.cross_rec(f, &a, &b, (false, false), &mut memo)
    }

    fn cross_rec(
        &mut self,
        f: Id,
        a: &std::collections::HashSet<u32>,
        b: &std::collections::HashSet<u32>,
        has: (bool, bool),
        memo: &mut HashMap<(Id, (bool, bool)), Id>,
    ) -> Id {
        if f == EMPTY || f == UNIT {
            return f;
        }
        if let Some(&r) = memo.get(&(f, has)) {
            return r;
        }
        let n = self.nodes[f as usize];
        let lo = self.cross_rec(n.lo, a, b, has, memo);
        let with = (has.0 || a.contains(&n.var), has.1 || b.contains(&n.var));
        let hi = if with.0 && with.1 {
            EMPTY
        } else {
            self.cross_rec(n.hi, a, b, with, memo)
        };
        let r = self.node(n.var, lo, hi);
        memo.insert((f, has), r);
        r
    }

    /// How many sets `f` holds (saturating at `u128::MAX`).
    pub fn count(&self, f: Id) -> u128 {
        let mut memo = HashMap::new();
        self.count_rec(f, &mut memo)
    }

    fn count_rec(&self, f: Id, memo: &mut HashMap<Id, u128>) -> u128 {
        match f {
            EMPTY => 0,
            UNIT => 1,
            _ => {
                if let Some(&c) = memo.get(&f) {
                    return c;
                }
                let n = self.nodes[f as usize];
                let c = self
                    .count_rec(n.lo, memo)
                    .saturating_add(self.count_rec(n.hi, memo));
                memo.insert(f, c);
                c
            }
        }
    }

    /// log2 of the number of sets of `f`, for families past 2^128 (`-inf` for none).
    pub fn count_log2(&self, f: Id) -> f64 {
        let mut memo: HashMap<Id, f64> = HashMap::new();
        let mut stack = vec![(f, false)];
        while let Some((id, ready)) = stack.pop() {
            if memo.contains_key(&id) {
                continue;
            }
            match id {
                EMPTY => {
                    memo.insert(id, f64::NEG_INFINITY);
                }
                UNIT => {
                    memo.insert(id, 0.0);
                }
                _ => {
                    let n = self.nodes[id as usize];
                    if !ready {
                        stack.extend([(id, true), (n.lo, false), (n.hi, false)]);
                        continue;
                    }
                    let (a, b) = (memo[&n.lo], memo[&n.hi]);
                    let (hi, lo) = if a > b { (a, b) } else { (b, a) };
                    let v = if lo == f64::NEG_INFINITY {
                        hi
                    } else {
                        hi + (1.0 + (lo - hi).exp2()).log2()
                    };
                    memo.insert(id, v);
                }
            }
        }
        memo[&f]
    }

    /// Calls `each` with the sets of `f` in order (smaller variables first, a set
    /// before its extensions), until it returns false. Memory is the depth of `f`.
    pub fn each(&self, f: Id, each: &mut dyn FnMut(&[NodeId]) -> bool) {
        let mut path = Vec::new();
        self.each_rec(f, &mut path, each);
    }

    fn each_rec(
        &self,
        f: Id,
        path: &mut Vec<NodeId>,
        each: &mut dyn FnMut(&[NodeId]) -> bool,
    ) -> bool {
        match f {
            EMPTY => true,
            UNIT => each(path),
            _ => {
                let n = self.nodes[f as usize];
                // lo first: the sets without v, then those with it.
                if !self.each_rec(n.lo, path, each) {
                    return false;
                }
                path.push(NodeId::new(n.var));
                let go = self.each_rec(n.hi, path, each);
                path.pop();
                go
            }
        }
    }

    /// The top node's (variable, lo, hi), for dynamic programming over `f`.
    pub fn parts(&self, f: Id) -> Option<(NodeId, Id, Id)> {
        (f > UNIT).then(|| {
            let n = self.nodes[f as usize];
            (NodeId::new(n.var), n.lo, n.hi)
        })
    }

    /// How many nodes the diagram holds.
    pub fn size(&self) -> usize {
        self.nodes.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sets(z: &Zdd, f: Id) -> Vec<Vec<u32>> {
        let mut out = Vec::new();
        z.each(f, &mut |s| {
            out.push(s.iter().map(|v| v.get()).collect());
            true
        });
        out.sort();
        out
    }

    #[test]
    fn union_join_and_pairs() {
        let mut z = Zdd::new();
        let v = NodeId::new;
        let (a, b, c) = (z.single(v(0)), z.single(v(1)), z.single(v(2)));
        let opt_a = z.union(a, UNIT);
        let opt_b = z.union(b, UNIT);
        let ab = z.join(opt_a, opt_b);
        assert_eq!(sets(&z, ab), vec![vec![], vec![0], vec![0, 1], vec![1]]);
        let abc = z.join(ab, c);
        assert_eq!(z.count(abc), 4);
        let pruned = z.without_cross(abc, &[v(0)], &[v(2)]);
        assert_eq!(sets(&z, pruned), vec![vec![1, 2], vec![2]]);
        let same = z.union(ab, ab);
        assert_eq!(same, ab, "canonical: equal families are one node");
    }

    #[test]
    fn forty_optional_branches_stay_small() {
        let mut z = Zdd::new();
        let mut f = UNIT;
        for v in (0..40).rev() {
            let s = z.single(NodeId::new(v));
            let opt = z.union(s, UNIT);
            f = z.join(opt, f);
        }
        assert_eq!(z.count(f), 1u128 << 40);
        assert!(z.size() < 200, "{} nodes", z.size());
    }
}

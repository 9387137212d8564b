//! A run's state: what each node is doing, the blackboard's values now, the
//! contributions in force and the counters. A [`Tree`] is ticked against it.

use crate::blackboard::BlackboardValue;
use crate::node_id::NodeId;
use crate::tree::Tree;

/// What a node returns to its parent.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    /// It did what it does.
    Success,
    /// It could not.
    Failure,
    /// It is still at work; tick it again.
    Running,
    /// The skill's pre-conditions did not hold when it was visited: it did nothing.
    Skipped,
}

impl Status {
    /// A node's last status as traces and diagnostics write it; `idle` when the
    /// tick did not visit it.
    pub fn name(status: Option<Status>) -> &'static str {
        match status {
            None => "idle",
            Some(Status::Running) => "running",
            Some(Status::Success) => "success",
            Some(Status::Failure) => "failure",
            Some(Status::Skipped) => "skipped",
        }
    }
}

/// What decided a node's last failure or skip, when the node itself did (not a child).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) enum Blame {
    /// Nothing of its own: a child decided, or it did not fail.
    #[default]
    None,
    /// Its pre-condition of this index was false.
    Pre(u32),
    /// Its post-condition of this index was false.
    Post(u32),
    /// Its `Timeout` processor's duration (s) passed.
    Timeout(f64),
}

/// The state of one run of a [`Tree`]; every per-node table is indexed by [`NodeId`].
#[derive(Clone, Debug)]
pub struct Memory {
    /// Whether each node was running at the end of the last tick.
    pub(crate) running: Vec<bool>,
    /// The child a memory processor resumes at.
    pub(crate) index: Vec<u32>,
    /// Children of a `ParallelFf` that already succeeded.
    pub(crate) done: Vec<bool>,
    /// How many tries a `RetryOnFail` has used up.
    pub(crate) tries: Vec<u32>,
    /// When each `Wait` or `Timeout` started; when `MotionCtrl` settled (none: not settled).
    pub(crate) started: Vec<Option<f64>>,
    /// The last tick each `ConfigMotion` contributed in.
    pub(crate) alive: Vec<u64>,
    /// Each node's last visit: the tick and what it returned.
    pub(crate) visited: Vec<(u64, Status)>,
    /// What decided each node's last failure or skip, where the node itself did.
    pub(crate) blame: Vec<Blame>,
    /// The blackboard, one value per key.
    pub(crate) blackboard: Vec<BlackboardValue>,
    /// `ConfigMotion` instances alive at the end of the last tick, in tick order.
    pub(crate) active: Vec<NodeId>,
    /// Ticks so far.
    pub(crate) tick_count: u64,
    /// Whether the configuration merged for the last tick told the motion generator to stop.
    pub(crate) stopping: bool,
    /// How many times each node was ticked (for benchmarks and tests).
    pub(crate) counts: Vec<u64>,
}

/// Which children of a node a halt stops.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Preempted {
    /// All of them: the node gave up or finished, or starts over.
    All,
    /// Those from this position on that are running: the earlier child decided.
    RunningFrom(usize),
}

impl Memory {
    /// The state before the first tick of `tree`: nothing running, the blackboard as it starts.
    pub(crate) fn new(tree: &Tree) -> Memory {
        let n = tree.len();
        Memory {
            running: vec![false; n],
            index: vec![0; n],
            done: vec![false; n],
            tries: vec![0; n],
            started: vec![None; n],
            alive: vec![0; n],
            visited: vec![(0, Status::Skipped); n],
            blame: vec![Blame::None; n],
            blackboard: tree.initial.clone(),
            active: Vec::with_capacity(tree.contributions()),
            tick_count: 0,
            stopping: false,
            counts: vec![0; n],
        }
    }

    /// Ticks so far.
    pub fn tick_count(&self) -> u64 {
        self.tick_count
    }

    /// The `ConfigMotion` instances in force after the last tick, in tick order.
    pub fn active(&self) -> &[NodeId] {
        &self.active
    }

    /// The blackboard's values now, by slot.
    pub fn blackboard(&self) -> &[BlackboardValue] {
        &self.blackboard
    }

    /// Whether node `n` was running at the end of the last tick.
    pub fn is_running(&self, n: NodeId) -> bool {
        self.running[n.index()]
    }

    /// How many times node `n` has been ticked.
    pub fn times_ticked(&self, n: NodeId) -> u64 {
        self.counts[n.index()]
    }

    /// What node `n` returned in the last tick, or `None` if it was not visited (idle).
    pub fn last_status(&self, n: NodeId) -> Option<Status> {
        let (tick, status) = self.visited[n.index()];
        (tick == self.tick_count && tick > 0).then_some(status)
    }

    /// Whether the next tick from this memory would do what the next tick from
    /// `earlier` did, given the same inputs: everything a tick reads is the same
    /// (running flags, memory processors' positions, tries, children done, the
    /// blackboard, the contributions in force and those alive in the last tick, the
    /// last tick's statuses and blames, which clocks are started). When things
    /// happened (tick stamps, start times) is not compared: a tree without a running
    /// clock does not read it (`Executor::clocked`).
    pub fn same_course(&self, earlier: &Memory) -> bool {
        let last = |m: &Memory, i: usize| {
            let (tick, status) = m.visited[i];
            let fresh = tick == m.tick_count && tick > 0;
            (fresh.then_some(status), m.alive[i] == m.tick_count)
        };
        self.running == earlier.running
            && self.index == earlier.index
            && self.done == earlier.done
            && self.tries == earlier.tries
            && self.blame == earlier.blame
            && self.blackboard == earlier.blackboard
            && self.active == earlier.active
            && self.stopping == earlier.stopping
            && (0..self.running.len()).all(|i| {
                last(self, i) == last(earlier, i)
                    && self.started[i].is_some() == earlier.started[i].is_some()
            })
    }

    /// What node `n` returned when last visited, if that was in the last tick.
    pub(crate) fn ended(&self, n: NodeId, status: Status) -> bool {
        let (tick, s) = self.visited[n.index()];
        tick == self.tick_count && s == status
    }

    /// Stops node `n` and every node below it: nothing of the subtree runs, no memory
    /// processor in it resumes, no try is counted, no child of a `ParallelFf` is done.
    /// Their contributions end with them (a halted `ConfigMotion` is not held).
    pub(crate) fn halt(&mut self, tree: &Tree, n: NodeId) {
        for i in tree.subtree(n) {
            self.running[i] = false;
            self.index[i] = 0;
            self.tries[i] = 0;
            self.done[i] = false;
        }
    }

    /// Halts the children of `n` that `which` names.
    pub(crate) fn halt_children(&mut self, tree: &Tree, n: NodeId, which: Preempted) {
        let kids = tree.children(n);
        match which {
            Preempted::All => kids.iter().for_each(|&c| self.halt(tree, c)),
            Preempted::RunningFrom(k) => {
                for &c in kids.iter().skip(k) {
                    if self.running[c.index()] {
                        self.halt(tree, c);
                    }
                }
            }
        }
    }

    /// Forgets the progress of `n`, which finished this tick: a memory processor
    /// starts at its first child next time, its tries are fresh, and no child counts
    /// as done. Its descendants keep their state (they halted or finished themselves).
    pub(crate) fn finish(&mut self, tree: &Tree, n: NodeId) {
        self.index[n.index()] = 0;
        self.tries[n.index()] = 0;
        for &c in tree.children(n) {
            self.done[c.index()] = false;
        }
    }
}

//! Ticking one node: pre-conditions on the first visit, the processor over the
//! children, post-conditions after success; halting preempted subtrees.
//! Every rule here has a row in docs/semantics.md and a test.

use ebt_lang::{Cmp, Processor};

use crate::blackboard::object_in;
use crate::executor::{Executor, TickInput};
use crate::memory::{Blame, Memory, Preempted, Status};
use crate::node_id::NodeId;
use crate::tree::{Guard, NodeKind, Test, Tree};

/// The slack of every comparison of elapsed time with a duration (s). Simulated
/// time is a sum of tick periods that binary fractions do not hold exactly (ten
/// periods of 0.05 s sum to 0.49999999999999994), so a duration is met when the
/// time passed is within this of it. One nanosecond is far below a tick
/// (milliseconds) and far above the rounding of hours of ticks.
pub const TIME_SLACK: f64 = 1e-9;

impl Executor {
    /// Ticks the tree once from the root; `active` then lists the contributions alive.
    pub fn tick(&mut self, ctx: &TickInput) -> Status {
        let mem = &mut self.memory;
        mem.tick_count += 1;
        mem.active.clear();
        let tree = &self.tree;
        let mut ticker = Ticker { tree, mem, ctx };
        let status = ticker.node(NodeId::ROOT);
        if status != Status::Running {
            ticker.mem.halt(tree, NodeId::ROOT);
        }
        // Held contributions join late; tick order is preorder.
        ticker.mem.active.sort_unstable();
        status
    }
}

/// One tick in progress: the tree it walks, the run's memory it changes, what it reads.
struct Ticker<'a> {
    tree: &'a Tree,
    mem: &'a mut Memory,
    ctx: &'a TickInput<'a>,
}

/// Whether a child's status counts as failed for its parent: a skipped child did nothing.
fn failed(s: Status) -> bool {
    matches!(s, Status::Failure | Status::Skipped)
}

/// Whether `elapsed` (s) has reached `duration`, within [`TIME_SLACK`].
fn reached(elapsed: f64, duration: f64) -> bool {
    elapsed >= duration - TIME_SLACK
}

impl Ticker<'_> {
    /// Ticks node `n` and returns its status.
    fn node(&mut self, n: NodeId) -> Status {
        let (tree, i) = (self.tree, n.index());
        let node = tree.node(n);
        self.mem.counts[i] += 1;
        if !self.mem.running[i]
            && let Some(k) = self.first_false(&node.pre)
        {
            self.mem.visited[i] = (self.mem.tick_count, Status::Skipped);
            self.mem.blame[i] = Blame::Pre(k);
            return Status::Skipped;
        }
        self.mem.blame[i] = Blame::None;
        // Push this node's assignments: the later a node ticks, the later it writes (rightmost wins).
        for &(slot, value) in &node.assign {
            self.mem.blackboard[slot as usize] = value;
        }
        let mut status = match &node.kind {
            NodeKind::Compound(p) => self.processor(n, tree.processor(*p)),
            NodeKind::Config(_) => {
                self.mem.alive[i] = self.mem.tick_count;
                self.mem.active.push(n);
                Status::Success
            }
            NodeKind::MotionCtrl => self.motion_ctrl(i),
            NodeKind::Wait(d) => self.wait(i, d.num(&self.mem.blackboard).unwrap_or(0.0)),
        };
        if status == Status::Success
            && let Some(k) = self.first_false(&node.post)
        {
            status = Status::Failure;
            self.mem.blame[i] = Blame::Post(k);
        }
        self.mem.running[i] = status == Status::Running;
        self.mem.visited[i] = (self.mem.tick_count, status);
        if status != Status::Running {
            self.mem.finish(tree, n);
        }
        status
    }

    /// `MotionCtrl` runs while the MG runs; it succeeds once a contribution asked it to
    /// stop and the EE has stayed settled for `settle_time`: a turning point is not a rest.
    fn motion_ctrl(&mut self, i: usize) -> Status {
        let ctx = self.ctx;
        if !(self.mem.stopping && ctx.ee.v.norm() < ctx.settle_speed) {
            self.mem.started[i] = None;
            return Status::Running;
        }
        let settled = *self.mem.started[i].get_or_insert(ctx.t);
        if reached(ctx.t - settled, ctx.settle_time) {
            Status::Success
        } else {
            Status::Running
        }
    }

    /// `Wait(d)` succeeds on the first tick at which `d` has passed since it started:
    /// what its running ancestors contribute meanwhile stays in force for exactly `d`
    /// (Wait(5 s) at 20 Hz: 100 tick periods, ticked 101 times).
    fn wait(&mut self, i: usize, d: f64) -> Status {
        if !self.mem.running[i] {
            self.mem.started[i] = None;
        }
        let start = *self.mem.started[i].get_or_insert(self.ctx.t);
        if reached(self.ctx.t - start, d) {
            Status::Success
        } else {
            Status::Running
        }
    }

    /// Whether guard `c` holds now.
    fn holds(&self, c: &Guard) -> bool {
        let (bb, ctx) = (&self.mem.blackboard, self.ctx);
        let v = match &c.cond {
            Test::Fixed(b) => *b,
            // `build` decides every pending fact before the tree runs.
            Test::Pending(_) => false,
            Test::Sensed {
                slot,
                what,
                op,
                value,
            } => {
                let Some(o) = object_in(bb, *slot) else {
                    return false;
                };
                compare(ctx.state.sensed(ctx.world, o, *what), *op, *value)
            }
            Test::Allen {
                dst,
                rel,
                axis,
                src,
            } => {
                let (Some(d), Some(s)) = (object_in(bb, *dst), object_in(bb, *src)) else {
                    return false;
                };
                let boxes = &ctx.state.boxes;
                ebt_world::allen_holds(*rel, *axis, &boxes[d], &boxes[s], self.tree.tolerance)
            }
        };
        v != c.negated
    }

    /// The index of the first condition that does not hold, if any.
    fn first_false(&self, conds: &[Guard]) -> Option<u32> {
        conds.iter().position(|c| !self.holds(c)).map(|k| k as u32)
    }

    /// Keeps alive the contributions of a finished child that a running memory processor skips.
    fn hold(&mut self, child: NodeId) {
        for i in self.tree.subtree(child) {
            let alive = self.mem.alive[i];
            let is_config = matches!(self.tree.nodes[i].kind, NodeKind::Config(_));
            if is_config && alive + 1 == self.mem.tick_count {
                self.mem.alive[i] = self.mem.tick_count;
                self.mem.active.push(NodeId::at(i));
            }
        }
    }

    /// Ticks the children of `n` under processor `p` (docs/semantics.md, one row each).
    fn processor(&mut self, n: NodeId, p: &Processor) -> Status {
        match p {
            Processor::Serial { memory: false } => self.serial(n),
            Processor::Serial { memory: true } => self.serial_memory(n),
            Processor::Selector { memory: false } => self.selector(n),
            Processor::Selector { memory: true } => self.selector_memory(n),
            Processor::ParallelFf => self.parallel_ff(n),
            Processor::ParallelFs => self.parallel_fs(n),
            Processor::Parallel => self.parallel(n),
            Processor::NoFail(inner) => match self.processor(n, inner) {
                Status::Running => Status::Running,
                _ => Status::Success,
            },
            Processor::RetryOnFail(inner, tries) => self.retry_on_fail(n, inner, *tries),
            Processor::Timeout(inner, d) => self.timeout(n, inner, *d),
        }
    }

    /// Children in order until one does not succeed; the running ones after it are halted.
    fn serial(&mut self, n: NodeId) -> Status {
        let tree = self.tree;
        for (k, &c) in tree.children(n).iter().enumerate() {
            let s = self.node(c);
            if s != Status::Success {
                self.mem
                    .halt_children(tree, n, Preempted::RunningFrom(k + 1));
                return if failed(s) { Status::Failure } else { s };
            }
        }
        Status::Success
    }

    /// As `serial`, resuming at the first child not yet succeeded.
    fn serial_memory(&mut self, n: NodeId) -> Status {
        let (tree, i) = (self.tree, n.index());
        let kids = tree.children(n);
        let from = self.mem.index[i] as usize;
        for (k, &c) in kids.iter().enumerate().skip(from) {
            match self.node(c) {
                Status::Success => self.mem.index[i] = k as u32 + 1,
                Status::Running => {
                    // Still running: the finished children it skips keep contributing.
                    for &h in &kids[..self.mem.index[i] as usize] {
                        self.hold(h);
                    }
                    return Status::Running;
                }
                _ => return Status::Failure,
            }
        }
        Status::Success
    }

    /// Children in order until one does not fail; the running ones after it are halted.
    fn selector(&mut self, n: NodeId) -> Status {
        let tree = self.tree;
        for (k, &c) in tree.children(n).iter().enumerate() {
            let s = self.node(c);
            if !failed(s) {
                self.mem
                    .halt_children(tree, n, Preempted::RunningFrom(k + 1));
                return s;
            }
        }
        Status::Failure
    }

    /// As `selector`, resuming at the first child not yet failed.
    fn selector_memory(&mut self, n: NodeId) -> Status {
        let (tree, i) = (self.tree, n.index());
        let from = self.mem.index[i] as usize;
        for (k, &c) in tree.children(n).iter().enumerate().skip(from) {
            match self.node(c) {
                Status::Success => return Status::Success,
                Status::Running => return Status::Running,
                _ => self.mem.index[i] = k as u32 + 1,
            }
        }
        Status::Failure
    }

    /// Every child not yet done, each tick; the first failure halts them all, and
    /// while any runs the done ones keep contributing.
    fn parallel_ff(&mut self, n: NodeId) -> Status {
        let tree = self.tree;
        let kids = tree.children(n);
        let mut running = false;
        for &c in kids {
            if self.mem.done[c.index()] {
                continue;
            }
            match self.node(c) {
                Status::Success => self.mem.done[c.index()] = true,
                Status::Running => running = true,
                _ => {
                    self.mem.halt_children(tree, n, Preempted::All);
                    return Status::Failure;
                }
            }
        }
        if !running {
            return Status::Success;
        }
        for &c in kids {
            if self.mem.done[c.index()] {
                self.hold(c);
            }
        }
        Status::Running
    }

    /// Every child until the first that finishes, which decides; then all are halted.
    fn parallel_fs(&mut self, n: NodeId) -> Status {
        let tree = self.tree;
        for &c in tree.children(n) {
            let s = self.node(c);
            if s != Status::Running {
                self.mem.halt_children(tree, n, Preempted::All);
                return if failed(s) {
                    Status::Failure
                } else {
                    Status::Success
                };
            }
        }
        Status::Running
    }

    /// The cooperative parallel: every child each tick, skipped ones aside; a failure
    /// halts them all, and it is skipped when all its children were.
    fn parallel(&mut self, n: NodeId) -> Status {
        let tree = self.tree;
        let (mut running, mut ran) = (false, false);
        for &c in tree.children(n) {
            match self.node(c) {
                Status::Skipped => {}
                Status::Success => ran = true,
                Status::Running => {
                    running = true;
                    ran = true;
                }
                Status::Failure => {
                    self.mem.halt_children(tree, n, Preempted::All);
                    return Status::Failure;
                }
            }
        }
        match (running, ran) {
            (true, _) => Status::Running,
            (false, true) => Status::Success,
            (false, false) => Status::Skipped,
        }
    }

    /// `inner`; a failure with tries left starts the subtree over on the next tick.
    fn retry_on_fail(&mut self, n: NodeId, inner: &Processor, tries: u32) -> Status {
        let i = n.index();
        match self.processor(n, inner) {
            Status::Failure if self.mem.tries[i] + 1 < tries => {
                let t = self.mem.tries[i] + 1;
                self.mem.halt_children(self.tree, n, Preempted::All);
                self.mem.index[i] = 0;
                self.mem.tries[i] = t;
                // A Timeout it decorates starts its clock again with the new try.
                self.mem.started[i] = None;
                Status::Running
            }
            s => s,
        }
    }

    /// Fails on the first tick at which `d` has passed since it started, without
    /// ticking `inner` again (BehaviorTree.CPP's Timeout): `inner` ran for exactly `d`.
    fn timeout(&mut self, n: NodeId, inner: &Processor, d: f64) -> Status {
        let i = n.index();
        if !self.mem.running[i] {
            self.mem.started[i] = None;
        }
        let start = *self.mem.started[i].get_or_insert(self.ctx.t);
        if reached(self.ctx.t - start, d) {
            self.mem.halt_children(self.tree, n, Preempted::All);
            self.mem.blame[i] = Blame::Timeout(d);
            Status::Failure
        } else {
            self.processor(n, inner)
        }
    }
}

/// `x op value`.
fn compare(x: f64, op: Cmp, value: f64) -> bool {
    match op {
        Cmp::Eq => x == value,
        Cmp::Ne => x != value,
        Cmp::Lt => x < value,
        Cmp::Le => x <= value,
        Cmp::Gt => x > value,
        Cmp::Ge => x >= value,
    }
}

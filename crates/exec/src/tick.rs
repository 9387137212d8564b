//! Ticking one node: pre-conditions on the first visit, the processor over the
//! children, post-conditions after success; halting preempted subtrees.
//! Every rule here has a row in docs/semantics.md and a test.

use crate::executor::*;
use ebt_lang::{Cmp, Processor};

fn holds(c: &Guard, ex: &Executor, ctx: &TickInput) -> bool {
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
            let BlackboardValue::Object(o) = ex.blackboard[*slot as usize] else {
                return false;
            };
            let x = ctx.state.sensed(ctx.world, o, *what);
            match op {
                Cmp::Eq => x == *value,
                Cmp::Ne => x != *value,
                Cmp::Lt => x < *value,
                Cmp::Le => x <= *value,
                Cmp::Gt => x > *value,
                Cmp::Ge => x >= *value,
            }
        }
        Test::Allen {
            dst,
            rel,
            axis,
            src,
        } => {
            let (BlackboardValue::Object(d), BlackboardValue::Object(s)) =
                (ex.blackboard[*dst as usize], ex.blackboard[*src as usize])
            else {
                return false;
            };
            ebt_world::allen_holds(
                *rel,
                *axis,
                &ctx.state.boxes[d],
                &ctx.state.boxes[s],
                ex.tolerance,
            )
        }
    };
    v != c.negated
}

/// The index of the first condition that does not hold, if any.
fn first_false(conds: &[Guard], ex: &Executor, ctx: &TickInput) -> Option<u32> {
    conds
        .iter()
        .position(|c| !holds(c, ex, ctx))
        .map(|k| k as u32)
}

/// Ticks node `n` and returns its status.
pub(crate) fn node(ex: &mut Executor, n: u32, ctx: &TickInput) -> Status {
    let i = n as usize;
    ex.counts[i] += 1;
    if !ex.mem.running[i]
        && let Some(k) = first_false(&ex.nodes[i].pre, ex, ctx)
    {
        ex.mem.visited[i] = (ex.tick_count, Status::Skipped);
        ex.mem.blame[i] = Blame::Pre(k);
        return Status::Skipped;
    }
    ex.mem.blame[i] = Blame::None;
    // Push this node's assignments: the later a node ticks, the later it writes (rightmost wins).
    for k in 0..ex.nodes[i].assign.len() {
        let (slot, value) = ex.nodes[i].assign[k];
        ex.blackboard[slot as usize] = value;
    }
    let mut status = match &ex.nodes[i].kind {
        NodeKind::Compound(p) => {
            // A counted reference, not a copy: ticking allocates nothing.
            let procs = std::rc::Rc::clone(&ex.procs);
            let p = *p as usize;
            processor(ex, n, &procs[p], ctx)
        }
        NodeKind::Config(_) => {
            ex.mem.alive[i] = ex.tick_count;
            ex.active.push(n);
            Status::Success
        }
        NodeKind::MotionCtrl => {
            // Runs while the MG runs; succeeds once a contribution asked it to stop and the EE
            // has stayed settled for `settle_time`: a turning point is not a rest.
            if !(ex.stopping && ctx.ee.v.norm() < ctx.settle_speed) {
                ex.mem.started[i] = f64::NAN;
                Status::Running
            } else {
                if ex.mem.started[i].is_nan() {
                    ex.mem.started[i] = ctx.t;
                }
                if ctx.t - ex.mem.started[i] >= ctx.settle_time - 1e-9 {
                    Status::Success
                } else {
                    Status::Running
                }
            }
        }
        NodeKind::Wait(d) => {
            if !ex.mem.running[i] {
                ex.mem.started[i] = ctx.t;
            }
            let d = num(*d, &ex.blackboard).unwrap_or(0.0);
            // Succeeds on the first tick at which `d` has passed since it started: what its
            // running ancestors contribute meanwhile stays in force for exactly `d`
            // (Wait(5 s) at 20 Hz: 100 tick periods, ticked 101 times).
            if ctx.t - ex.mem.started[i] >= d - 1e-9 {
                Status::Success
            } else {
                Status::Running
            }
        }
    };
    if status == Status::Success
        && let Some(k) = first_false(&ex.nodes[i].post, ex, ctx)
    {
        status = Status::Failure;
        ex.mem.blame[i] = Blame::Post(k);
    }
    ex.mem.running[i] = status == Status::Running;
    ex.mem.visited[i] = (ex.tick_count, status);
    if status != Status::Running {
        reset(ex, i);
    }
    status
}

fn reset(ex: &mut Executor, i: usize) {
    ex.mem.index[i] = 0;
    ex.mem.tries[i] = 0;
    let r = ex.nodes[i].children.clone();
    for c in r {
        let c = ex.children[c as usize] as usize;
        ex.mem.done[c] = false;
    }
}

/// Stops node `n` and every node below it: their memory is cleared and their
/// contributions end with them. Subtrees are contiguous in preorder, so this is a loop.
pub(crate) fn halt(ex: &mut Executor, n: u32) {
    for i in n as usize..ex.nodes[n as usize].end as usize {
        ex.mem.running[i] = false;
        ex.mem.index[i] = 0;
        ex.mem.tries[i] = 0;
        ex.mem.done[i] = false;
    }
}

/// Keeps alive the contributions of a finished child that a running memory processor skips.
fn hold(ex: &mut Executor, child: u32) {
    let (start, end) = (child as usize, ex.nodes[child as usize].end as usize);
    for i in start..end {
        let alive = ex.mem.alive[i];
        if matches!(ex.nodes[i].kind, NodeKind::Config(_)) && alive + 1 == ex.tick_count {
            ex.mem.alive[i] = ex.tick_count;
            ex.active.push(i as u32);
        }
    }
}

fn halt_running_after(ex: &mut Executor, kids: std::ops::Range<u32>, from: usize) {
    for k in kids.skip(from) {
        let c = ex.children[k as usize];
        if ex.mem.running[c as usize] {
            halt(ex, c);
        }
    }
}

fn failed(s: Status) -> bool {
    matches!(s, Status::Failure | Status::Skipped)
}

fn processor(ex: &mut Executor, n: u32, p: &Processor, ctx: &TickInput) -> Status {
    let i = n as usize;
    let kids = ex.nodes[i].children.clone();
    let count = kids.len();
    let child = |ex: &Executor, k: usize| ex.children[kids.start as usize + k];
    match p {
        Processor::Serial { memory: false } => {
            for k in 0..count {
                let s = node(ex, child(ex, k), ctx);
                if s != Status::Success {
                    halt_running_after(ex, kids.clone(), k + 1);
                    return if failed(s) { Status::Failure } else { s };
                }
            }
            Status::Success
        }
        Processor::Serial { memory: true } => {
            let from = ex.mem.index[i] as usize;
            for k in from..count {
                match node(ex, child(ex, k), ctx) {
                    Status::Success => ex.mem.index[i] = k as u32 + 1,
                    Status::Running => {
                        // Still running: the finished children it skips keep contributing.
                        for h in 0..ex.mem.index[i] as usize {
                            hold(ex, child(ex, h));
                        }
                        return Status::Running;
                    }
                    _ => return Status::Failure,
                }
            }
            Status::Success
        }
        Processor::Selector { memory: false } => {
            for k in 0..count {
                let s = node(ex, child(ex, k), ctx);
                if !failed(s) {
                    halt_running_after(ex, kids.clone(), k + 1);
                    return s;
                }
            }
            Status::Failure
        }
        Processor::Selector { memory: true } => {
            let from = ex.mem.index[i] as usize;
            for k in from..count {
                match node(ex, child(ex, k), ctx) {
                    Status::Success => return Status::Success,
                    Status::Running => return Status::Running,
                    _ => ex.mem.index[i] = k as u32 + 1,
                }
            }
            Status::Failure
        }
        Processor::ParallelFf => {
            let mut running = false;
            for k in 0..count {
                let c = child(ex, k);
                if ex.mem.done[c as usize] {
                    continue;
                }
                match node(ex, c, ctx) {
                    Status::Success => ex.mem.done[c as usize] = true,
                    Status::Running => running = true,
                    _ => {
                        for h in 0..count {
                            halt(ex, child(ex, h));
                        }
                        return Status::Failure;
                    }
                }
            }
            if running {
                for k in 0..count {
                    let c = child(ex, k);
                    if ex.mem.done[c as usize] {
                        hold(ex, c);
                    }
                }
                Status::Running
            } else {
                Status::Success
            }
        }
        Processor::ParallelFs => {
            for k in 0..count {
                let s = node(ex, child(ex, k), ctx);
                if s != Status::Running {
                    for h in 0..count {
                        halt(ex, child(ex, h));
                    }
                    return if failed(s) {
                        Status::Failure
                    } else {
                        Status::Success
                    };
                }
            }
            Status::Running
        }
        Processor::Parallel => {
            let (mut running, mut ran) = (false, false);
            for k in 0..count {
                match node(ex, child(ex, k), ctx) {
                    Status::Skipped => {}
                    Status::Success => ran = true,
                    Status::Running => {
                        running = true;
                        ran = true;
                    }
                    Status::Failure => {
                        for h in 0..count {
                            halt(ex, child(ex, h));
                        }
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
        Processor::NoFail(inner) => match processor(ex, n, inner, ctx) {
            Status::Running => Status::Running,
            _ => Status::Success,
        },
        Processor::RetryOnFail(inner, tries) => match processor(ex, n, inner, ctx) {
            Status::Failure if ex.mem.tries[i] + 1 < *tries => {
                // Start the subtree over on the next tick.
                let t = ex.mem.tries[i] + 1;
                for k in 0..count {
                    halt(ex, child(ex, k));
                }
                ex.mem.index[i] = 0;
                ex.mem.tries[i] = t;
                // A Timeout it decorates starts its clock again with the new try.
                ex.mem.started[i] = f64::NAN;
                Status::Running
            }
            s => s,
        },
        Processor::Timeout(inner, d) => {
            if !ex.mem.running[i] || ex.mem.started[i].is_nan() {
                ex.mem.started[i] = ctx.t;
            }
            // Fails on the first tick at which `d` has passed since it started, without
            // ticking `p` again (BehaviorTree.CPP's Timeout): `p` ran for exactly `d`.
            if ctx.t - ex.mem.started[i] >= d - 1e-9 {
                for k in 0..count {
                    halt(ex, child(ex, k));
                }
                ex.mem.blame[i] = Blame::Timeout(*d);
                Status::Failure
            } else {
                processor(ex, n, inner, ctx)
            }
        }
    }
}

impl Executor {
    /// Ticks the tree once from the root; `active` then lists the contributions alive.
    pub fn tick(&mut self, ctx: &TickInput) -> Status {
        self.tick_count += 1;
        self.active.clear();
        let status = node(self, 0, ctx);
        if status != Status::Running {
            halt(self, 0);
        }
        // Held contributions join late; tick order is preorder.
        self.active.sort_unstable();
        status
    }
}

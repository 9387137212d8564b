//! Why a run ended as it did: which node decided it, the condition that was false
//! and the values it compared, or what was still running at a time-out.

use serde::Serialize;

use crate::blackboard::object_in;
use crate::executor::Executor;
use crate::memory::{Blame, Status};
use crate::node_id::NodeId;
use crate::tree::{Guard, Test};
use ebt_lang::{CondKind, Condition, Literal, Param, Relation};
use ebt_world::{State, World};

/// A value a false condition compared, as it stood in the tick that decided.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Reading {
    /// An object's believed extent along one axis (m).
    Interval {
        /// The world object.
        object: String,
        /// `x`, `y` or `z`.
        axis: &'static str,
        /// Its lower end (m).
        from: f64,
        /// Its upper end (m).
        to: f64,
    },
    /// A sensed property of an object, against the value the condition compares with.
    Sensed {
        /// The world object.
        object: String,
        /// The property (`ForceNorm`).
        property: String,
        /// What was sensed (SI).
        value: f64,
        /// The comparison (`>`).
        op: &'static str,
        /// The value compared with (SI).
        limit: f64,
        /// The SI unit of both.
        unit: String,
    },
    /// What the referee measured of the goal, against the bound it allows.
    Measured {
        /// `depth` (from the seat, along the target's z) or `radial` (off its axis).
        quantity: &'static str,
        /// The measurement (m).
        value: f64,
        /// The most it may be (m).
        bound: f64,
    },
}

/// Why a node failed or was skipped in the last tick.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Cause {
    /// The node's path in the tree.
    pub node: String,
    /// The condition that was false, as written, or the processor that gave up
    /// (`Timeout(5 s)`); none where no condition decided (a time limit of the run).
    pub condition: Option<String>,
    /// What the condition compared.
    pub values: Vec<Reading>,
    /// What was still running when the run's time limit passed, deepest first.
    pub running: Vec<String>,
    /// The comparison in words (`gripper x 0.512..0.522 m is not during target x ...`).
    #[serde(skip)]
    pub phrase: String,
}

impl Cause {
    /// The referee's verdict on `node`'s success: how far from the seat depth and off
    /// the axis the end effector truly ended (m), against the bounds it allows.
    pub fn goal_unmet(node: &str, depth: (f64, f64), radial: (f64, f64)) -> Cause {
        let measured = |quantity, (value, bound)| Reading::Measured {
            quantity,
            value,
            bound,
        };
        Cause {
            node: node.to_string(),
            condition: Some("goal".into()),
            values: vec![measured("depth", depth), measured("radial", radial)],
            running: Vec::new(),
            phrase: String::new(),
        }
    }
}

impl std::fmt::Display for Cause {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        if !self.running.is_empty() {
            write!(f, "still running: {}", self.running.join(", "))?;
            if !self.phrase.is_empty() {
                write!(f, " ({})", self.phrase)?;
            }
            return Ok(());
        }
        match (&self.condition, self.phrase.is_empty()) {
            (Some(c), true) => write!(f, "{}: {c} is false", self.node),
            (Some(c), false) => write!(f, "{}: {c} is false: {}", self.node, self.phrase),
            (None, _) => write!(f, "{}: {}", self.node, self.phrase),
        }
    }
}

impl Executor {
    /// Why node `n` ended failed or skipped in the last tick, where a test of its own
    /// decided (a pre- or post-condition, a `Timeout`); none otherwise.
    pub fn why(&self, n: NodeId, world: &World, state: &State) -> Option<Cause> {
        let mem = &self.memory;
        if !(mem.ended(n, Status::Failure) || mem.ended(n, Status::Skipped)) {
            return None;
        }
        let node = self.tree.node(n);
        let guard = match mem.blame[n.index()] {
            Blame::None => return None,
            Blame::Pre(k) => &node.pre[k as usize],
            Blame::Post(k) => &node.post[k as usize],
            Blame::Timeout(d) => {
                return Some(Cause {
                    node: node.path.clone(),
                    condition: Some(format!("Timeout({d} s)")),
                    values: Vec::new(),
                    running: Vec::new(),
                    phrase: format!("{d} s passed before its children finished"),
                });
            }
        };
        let (values, phrase) = self.readings(guard, world, state);
        Some(Cause {
            node: node.path.clone(),
            condition: Some(guard.text.clone()),
            values,
            running: Vec::new(),
            phrase,
        })
    }

    /// Why the root failed or was skipped in the last tick: from the root down, the
    /// child that decided each failure (the failed one before a skipped one, the last
    /// tried), to the node whose own test decided.
    pub fn cause(&self, world: &World, state: &State) -> Option<Cause> {
        let failed = |n: NodeId, s: Status| self.memory.ended(n, s);
        if !(failed(NodeId::ROOT, Status::Failure) || failed(NodeId::ROOT, Status::Skipped)) {
            return None;
        }
        let mut n = NodeId::ROOT;
        loop {
            if self.memory.blame[n.index()] != Blame::None {
                return self.why(n, world, state);
            }
            let kids = self.tree.children(n);
            let next = kids
                .iter()
                .rev()
                .find(|&&c| failed(c, Status::Failure))
                .or_else(|| kids.iter().rev().find(|&&c| failed(c, Status::Skipped)));
            match next {
                Some(&c) => n = c,
                None => {
                    return Some(Cause {
                        node: self.tree.path(n).to_string(),
                        condition: None,
                        values: Vec::new(),
                        running: Vec::new(),
                        phrase: "failed".into(),
                    });
                }
            }
        }
    }

    /// What a run's time limit interrupted: the first of the running nodes that have
    /// no running child, all of them listed.
    pub fn interrupted(&self) -> Option<Cause> {
        let running: Vec<String> = self
            .running_leaves()
            .into_iter()
            .map(String::from)
            .collect();
        let mut alive = String::new();
        self.active_paths(&mut alive);
        Some(Cause {
            node: running.first()?.clone(),
            condition: None,
            values: Vec::new(),
            phrase: if alive.is_empty() {
                "no contribution in force".into()
            } else {
                format!("in force: {}", alive.replace(';', ", "))
            },
            running,
        })
    }

    /// The nodes running after the last tick that have no running child: what a
    /// time-out interrupted.
    pub fn running_leaves(&self) -> Vec<&str> {
        let running = |n: NodeId| self.memory.is_running(n);
        self.tree
            .iter()
            .filter(|&(n, _)| running(n) && !self.tree.children(n).iter().any(|&c| running(c)))
            .map(|(_, node)| node.path.as_str())
            .collect()
    }

    fn readings(&self, g: &Guard, world: &World, state: &State) -> (Vec<Reading>, String) {
        let object = |slot: u32| object_in(&self.memory.blackboard, slot);
        let not = if g.negated { "" } else { "not " };
        match &g.cond {
            Test::Sensed {
                slot,
                what,
                op,
                value,
            } => {
                let Some(o) = object(*slot) else {
                    return (Vec::new(), String::new());
                };
                let name = ebt_lang::sensed::name(*what);
                let unit = ebt_lang::sensed::dimension(name)
                    .map(|d| d.to_string())
                    .unwrap_or_default();
                let x = state.sensed(world, o, *what);
                let obj = &world.objects[o].name;
                let phrase = format!(
                    "{obj}[{name}] = {x:.3} {unit}, {not}{} {value} {unit}",
                    op.symbol()
                );
                let r = Reading::Sensed {
                    object: obj.clone(),
                    property: name.to_string(),
                    value: x,
                    op: op.symbol(),
                    limit: *value,
                    unit,
                };
                (vec![r], phrase)
            }
            Test::Allen {
                dst,
                rel,
                axis,
                src,
            } => {
                let (Some(d), Some(s)) = (object(*dst), object(*src)) else {
                    return (Vec::new(), String::new());
                };
                let k = axis.index();
                let (a, b) = (state.boxes[s][k], state.boxes[d][k]);
                let ax = axis.name();
                let is = ebt_lang::allen::Allen::between(a, b, self.tree.tolerance);
                let (sn, dn) = (&world.objects[s].name, &world.objects[d].name);
                // `before`, `during`, `met by`: an adjective wants `is`; `meets` is a verb.
                let is = is.describe();
                let verb = if matches!(is, "before" | "after" | "during") || is.ends_with(" by") {
                    format!("is {is}")
                } else {
                    is.to_string()
                };
                let phrase = format!(
                    "{sn} {ax} {:.4}..{:.4} m is {not}{} {dn} {ax} {:.4}..{:.4} m (it {verb} it)",
                    a.0,
                    a.1,
                    rel.describe(),
                    b.0,
                    b.1,
                );
                let interval = |object: &String, (from, to): (f64, f64)| Reading::Interval {
                    object: object.clone(),
                    axis: ax,
                    from,
                    to,
                };
                (vec![interval(sn, a), interval(dn, b)], phrase)
            }
            Test::Fixed(_) | Test::Pending(_) => (Vec::new(), String::new()),
        }
    }
}

/// A condition as a skill writes it, with its parameters' names: `relation(target, dx, gripper)`.
pub(crate) fn written(c: &Condition, params: &[Param]) -> String {
    let p = |i: usize| params.get(i).map_or("?", |p| p.name.as_str());
    let body = match &c.kind {
        CondKind::IsType { x, ty } => format!("isType({}, {ty})", p(*x)),
        CondKind::IsGrounded { x } => format!("isGrounded({})", p(*x)),
        CondKind::HasProperty { x, property } => format!("hasProperty({}, {property})", p(*x)),
        CondKind::Property {
            op,
            x,
            property,
            value,
        } => format!(
            "property({} {}[{property}] {})",
            op.symbol(),
            p(*x),
            literal(value)
        ),
        CondKind::Relation { dst, relation, src } => {
            let r = match relation {
                Relation::Allen(rel, axis) => format!("{}{}", rel.short(), axis.name()),
                Relation::Contain => "contain".into(),
                Relation::HasA => "hasA".into(),
            };
            format!("relation({}, {r}, {})", p(*dst), p(*src))
        }
    };
    if c.negated {
        format!("not {body}")
    } else {
        body
    }
}

fn literal(l: &Literal) -> String {
    match l {
        Literal::Number { value, dim: None } => format!("{value}"),
        Literal::Number {
            value,
            dim: Some(d),
        } => format!("{value} {d}"),
        Literal::Vector { value, dim } => {
            let unit = dim.map(|d| format!(" {d}")).unwrap_or_default();
            format!("[{}, {}, {}]{unit}", value[0], value[1], value[2])
        }
        Literal::Str(s) => format!("{s:?}"),
        Literal::Bool(b) => b.to_string(),
    }
}

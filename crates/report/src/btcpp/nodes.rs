//! The nodes of a skill's tree: the pre-conditions, the processor as BT.CPP's
//! controls and decorators, the children as SubTrees and custom nodes.

use std::collections::HashMap;

use ebt_lang::params::{self, MgParam, ParamShape};
use ebt_lang::{
    Binding, Builtin, BuiltinKind, Child, CondKind, Condition, Fragment, Processor, Program,
    Setting, Skill, SkillBody, SourceMap,
};

use super::model::{Models, PortUse};
use super::tree_id::tree_id;
use super::values::{key, literal, literal_type, msec, operand, relation_name};
use super::xml::{Attr, Xml, attr};
use crate::tree::written;

/// The document being written, and the models of the custom nodes it used so far.
pub(crate) struct Out {
    pub(crate) xml: Xml,
    pub(crate) models: Models,
}

impl Out {
    /// A skill's tree: the pre-conditions guard the body, which is the processor over
    /// the children (or the primitive's built-in) followed by the post-conditions.
    /// The root's body starts by setting the value keys' initial values.
    pub(crate) fn skill(
        &mut self,
        p: &Program,
        src: &SourceMap,
        s: &Skill,
        values: &[(String, String)],
    ) {
        let guarded = !s.pre.is_empty();
        if guarded {
            // IfThenElse tests its condition only when it starts, as ebt checks
            // pre-conditions only when the skill is not running.
            self.xml.start("IfThenElse", vec![attr("name", "pre")]);
            if let [c] = s.pre.as_slice() {
                self.condition(src, s, c);
            } else {
                self.xml.start("Sequence", vec![]);
                for c in &s.pre {
                    self.condition(src, s, c);
                }
                self.xml.end("Sequence");
            }
        }
        if !values.is_empty() {
            self.xml
                .start("Sequence", vec![attr("name", "initial values")]);
            for (key, value) in values {
                self.xml.empty(
                    "SetBlackboard",
                    vec![attr("output_key", key), attr("value", value)],
                );
            }
        }
        if !s.post.is_empty() {
            self.xml.start("Sequence", vec![attr("name", "post")]);
        }
        match &s.body {
            SkillBody::Primitive(b) => self.builtin(s, b, None),
            SkillBody::Compound {
                processor,
                children,
            } => self.processor(p, s, processor, children),
        }
        if !s.post.is_empty() {
            for c in &s.post {
                self.condition(src, s, c);
            }
            self.xml.end("Sequence");
        }
        if !values.is_empty() {
            self.xml.end("Sequence");
        }
        if guarded {
            // A pre-condition that does not hold makes the skill skipped.
            self.xml.empty(
                "AlwaysFailure",
                vec![attr("name", "skipped"), attr("_skipIf", "true")],
            );
            self.xml.end("IfThenElse");
        }
    }

    /// The decorators, outermost first, then the control node over the children.
    fn processor(&mut self, p: &Program, s: &Skill, proc: &Processor, children: &[Child]) {
        let mut decorators: Vec<(&str, Vec<Attr>)> = Vec::new();
        let mut inner = proc;
        loop {
            // Each named as skill files write it.
            let (tag, word, extra, next) = match inner {
                Processor::NoFail(q) => ("ForceSuccess", "NoFail", None, q),
                Processor::RetryOnFail(q, n) => {
                    let n = attr("num_attempts", &n.to_string());
                    ("RetryUntilSuccessful", "RetryOnFail", Some(n), q)
                }
                Processor::Timeout(q, d) => {
                    ("Timeout", "Timeout", Some(attr("msec", &msec(*d))), q)
                }
                _ => break,
            };
            let attrs = [attr("name", word)].into_iter().chain(extra).collect();
            decorators.push((tag, attrs));
            inner = next;
        }
        for (tag, attrs) in &decorators {
            self.xml.start(tag, attrs.clone());
        }
        let (tag, counts) = match inner {
            Processor::Serial { memory: false } => ("ReactiveSequence", None),
            Processor::Serial { memory: true } => ("Sequence", None),
            Processor::Selector { memory: false } => ("ReactiveFallback", None),
            Processor::Selector { memory: true } => ("Fallback", None),
            Processor::ParallelFs => ("Parallel", Some(("1", "1"))),
            _ => ("Parallel", Some(("-1", "1"))),
        };
        let mut attrs = vec![attr("name", &inner.name())];
        if let Some((success, failure)) = counts {
            attrs.push(attr("success_count", success));
            attrs.push(attr("failure_count", failure));
        }
        self.xml.start(tag, attrs);
        self.children(p, s, children, matches!(inner, Processor::Parallel));
        self.xml.end(tag);
        for (tag, _) in decorators.iter().rev() {
            self.xml.end(tag);
        }
    }

    /// The children in tick order, named as ebt names instances (`Wait.1`, `Wait.2`
    /// for a built-in used twice). Outside the cooperative Parallel a skipped child
    /// counts as failed, so a child that can be skipped is made to fail instead.
    fn children(&mut self, p: &Program, s: &Skill, children: &[Child], cooperative: bool) {
        let names: Vec<&str> = children
            .iter()
            .map(|c| match c {
                Child::Skill { id, .. } => p.skill(*id).name.as_str(),
                Child::Builtin(b) => b.kind.name(),
            })
            .collect();
        let mut uses: HashMap<&str, (usize, usize)> = HashMap::new();
        for name in &names {
            uses.entry(name).or_default().0 += 1;
        }
        for (c, name) in children.iter().zip(&names) {
            let (count, nth) = uses.get_mut(name).expect("counted above");
            *nth += 1;
            let twins = *count > 1;
            let instance = if twins {
                format!("{name}.{nth}")
            } else {
                name.to_string()
            };
            match c {
                Child::Skill { id, bindings, .. } => {
                    let child = p.skill(*id);
                    let convert = !cooperative && !child.pre.is_empty();
                    if convert {
                        self.xml
                            .start("Fallback", vec![attr("name", "skipped is failure")]);
                    }
                    self.xml
                        .empty("SubTree", subtree_attrs(s, child, &instance, bindings));
                    if convert {
                        self.xml.empty("AlwaysFailure", vec![]);
                        self.xml.end("Fallback");
                    }
                }
                Child::Builtin(b) => self.builtin(s, b, twins.then_some(instance)),
            }
        }
    }

    fn builtin(&mut self, s: &Skill, b: &Builtin, name: Option<String>) {
        let (id, ports) = match &b.kind {
            BuiltinKind::ConfigMotion(settings) => (
                "ConfigMotion",
                settings.iter().map(|st| setting(s, st)).collect(),
            ),
            BuiltinKind::MotionCtrl => ("MotionCtrl", Vec::new()),
            BuiltinKind::Wait(d) => {
                let duration = operand(s, d, false);
                let port = PortUse::new("duration", duration, Some("double"), "a duration (s)");
                ("Wait", vec![port])
            }
        };
        self.leaf("Action", id, name, ports);
    }

    /// A condition node, under an Inverter when written with `not`.
    fn condition(&mut self, src: &SourceMap, s: &Skill, c: &Condition) {
        let object =
            |name, k| PortUse::new(name, key(s, k), None, "an object, by its blackboard key");
        let word =
            |name, value: &str, doc| PortUse::new(name, value.into(), Some("std::string"), doc);
        let (id, ports) = match &c.kind {
            CondKind::IsType { x, ty } => (
                "IsType",
                vec![object("x", *x), word("type", ty, "a world type")],
            ),
            CondKind::IsGrounded { x } => ("IsGrounded", vec![object("x", *x)]),
            CondKind::HasProperty { x, property } => (
                "HasProperty",
                vec![object("x", *x), word("property", property, "a property")],
            ),
            CondKind::Property {
                op,
                x,
                property,
                value,
            } => (
                "Property",
                vec![
                    object("x", *x),
                    word("property", property, "a property"),
                    word("op", op.symbol(), "=, !=, <, <=, > or >="),
                    PortUse::new(
                        "value",
                        literal(value, false),
                        literal_type(value),
                        "the value x[property] is compared with, in SI",
                    ),
                ],
            ),
            CondKind::Relation { dst, relation, src } => (
                "Relation",
                vec![
                    object("dst", *dst),
                    word(
                        "relation",
                        &relation_name(*relation),
                        "an Allen relation and an axis (dx, piz), contain or hasA",
                    ),
                    object("src", *src),
                ],
            ),
        };
        let label = written(src, c.span, Fragment::Condition);
        if c.negated {
            self.xml.start("Inverter", vec![attr("name", &label)]);
            self.leaf("Condition", id, None, ports);
            self.xml.end("Inverter");
        } else {
            self.leaf("Condition", id, Some(label), ports);
        }
    }

    /// Writes one custom node and records its ports in its model.
    fn leaf(
        &mut self,
        kind: &'static str,
        id: &'static str,
        name: Option<String>,
        ports: Vec<PortUse>,
    ) {
        self.models.record(kind, id, &ports);
        let mut attrs: Vec<Attr> = name.map(|n| ("name".into(), n)).into_iter().collect();
        attrs.extend(ports.into_iter().map(|port| (port.name, port.value)));
        self.xml.empty(id, attrs);
    }
}

/// A use of a skill: its instance name, and its bindings as SubTree remappings
/// (`{key}`) or constants; every other key is shared by name (`_autoremap`).
fn subtree_attrs(s: &Skill, child: &Skill, instance: &str, bindings: &[Binding]) -> Vec<Attr> {
    let mut attrs = vec![
        attr("ID", &tree_id(&child.name)),
        attr("name", instance),
        attr("_autoremap", "true"),
    ];
    for b in bindings {
        attrs.push((
            child.params[b.param].name.clone(),
            operand(s, &b.value, false),
        ));
    }
    attrs
}

/// A `ConfigMotion` setting as a port: `k.z` becomes `k_z`, `k` stays `k`.
fn setting(s: &Skill, st: &Setting) -> PortUse {
    let info = params::info(st.param);
    let axis = st.axis.map(|a| ["x", "y", "z"][a as usize]);
    let (name, written) = match axis {
        Some(a) => (format!("{}_{a}", info.name), format!("{}.{a}", info.name)),
        None => (info.name.to_string(), info.name.to_string()),
    };
    let object = matches!(st.param, MgParam::GoalPosition | MgParam::GoalAttitude);
    let vector = axis.is_none() && matches!(info.shape, ParamShape::PerAxis | ParamShape::Attitude);
    let ty = match info.shape {
        ParamShape::Flag => Some("bool"),
        _ if !vector => Some("double"),
        _ if object => None,
        _ => Some("std::vector<double>"),
    };
    let dim = info.dim().describe();
    let what = match (info.shape, vector, object) {
        (ParamShape::Flag, ..) => "true or false".to_string(),
        (_, true, true) => format!("{dim} as x;y;z, or an object (its pose)"),
        (_, true, false) => format!("{dim} as x;y;z"),
        _ => dim,
    };
    let value = operand(s, &st.value, vector);
    PortUse::new(&name, value, ty, &format!("{written}: {what}"))
}

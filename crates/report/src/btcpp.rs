//! A checked tree as BehaviorTree.CPP v4 XML: one `<BehaviorTree>` per skill,
//! the processors as BT.CPP's controls and decorators, conditions and built-in
//! primitives as custom nodes declared in `<TreeNodesModel>`. docs/btcpp.md has
//! the mapping, why each choice is exact, and what does not map.
//!
//! Attribute values and texts are escaped here, character by character; the
//! writer keeps the nesting. Values are written in SI units.

use std::borrow::Cow;
use std::collections::{BTreeMap, HashMap, HashSet};

use ebt_lang::params::{self, MgParam, ParamShape};
use ebt_lang::{
    Binding, Builtin, BuiltinKind, Child, CondKind, Condition, Literal, Operand, ParamType,
    Processor, Program, Relation, Setting, Skill, SkillBody, SkillId, SourceMap, Span,
};
use quick_xml::Writer;
use quick_xml::events::attributes::Attribute;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, BytesText, Event};
use quick_xml::name::QName;

/// Writes the tree under `root` as BehaviorTree.CPP v4 XML: every skill reached
/// from `root` once, `root` the tree to execute, every custom node in the model.
pub fn btcpp(p: &Program, sources: &SourceMap, root: SkillId) -> String {
    let (order, values) = walk(p, root);
    let mut out = Out::new();
    let main = attr("main_tree_to_execute", &tree_id(&p.skill(root).name));
    out.start("root", vec![attr("BTCPP_format", "4"), main]);
    for &id in &order {
        let s = p.skill(id);
        out.start("BehaviorTree", vec![attr("ID", &tree_id(&s.name))]);
        let values: &[(String, String)] = if id == root { &values } else { &[] };
        out.skill(p, sources, s, values);
        out.end("BehaviorTree");
    }
    out.models(p, &order);
    out.end("root");
    String::from_utf8(out.w.into_inner()).expect("the writer was given UTF-8 only") + "\n"
}

/// One attribute or port: its name and its value, unescaped.
type Attr = (String, String);

fn attr(name: &str, value: &str) -> Attr {
    (name.to_string(), value.to_string())
}

/// A port of a custom node as one use writes it, with what the model says of it.
struct PortUse {
    name: String,
    value: String,
    /// The C++ type, where every value the port can take has one.
    ty: Option<&'static str>,
    doc: String,
}

impl PortUse {
    fn new(name: &str, value: String, ty: Option<&'static str>, doc: &str) -> PortUse {
        let (name, doc) = (name.to_string(), doc.to_string());
        PortUse {
            name,
            value,
            ty,
            doc,
        }
    }
}

/// A custom node's entry in `<TreeNodesModel>`: `Action` or `Condition`, and its ports.
struct Model {
    kind: &'static str,
    /// Port name → (type, description); the type is dropped when two uses disagree.
    ports: BTreeMap<String, (Option<&'static str>, String)>,
}

/// The document being written, and the models of the custom nodes it used so far.
struct Out {
    w: Writer<Vec<u8>>,
    models: BTreeMap<&'static str, Model>,
}

impl Out {
    fn new() -> Out {
        let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
        let decl = BytesDecl::new("1.0", Some("UTF-8"), None);
        write(&mut w, Event::Decl(decl));
        Out {
            w,
            models: BTreeMap::new(),
        }
    }

    fn start(&mut self, tag: &str, attrs: Vec<Attr>) {
        write(&mut self.w, Event::Start(element(tag, &attrs)));
    }

    fn end(&mut self, tag: &str) {
        write(&mut self.w, Event::End(BytesEnd::new(tag)));
    }

    fn empty(&mut self, tag: &str, attrs: Vec<Attr>) {
        write(&mut self.w, Event::Empty(element(tag, &attrs)));
    }

    /// A skill's tree: the pre-conditions guard the body, which is the processor over
    /// the children (or the primitive's built-in) followed by the post-conditions.
    /// The root's body starts by setting the value keys' initial values.
    fn skill(&mut self, p: &Program, src: &SourceMap, s: &Skill, values: &[(String, String)]) {
        let guarded = !s.pre.is_empty();
        if guarded {
            // IfThenElse tests its condition only when it starts, as ebt checks
            // pre-conditions only when the skill is not running.
            self.start("IfThenElse", vec![attr("name", "pre")]);
            if let [c] = s.pre.as_slice() {
                self.condition(src, s, c);
            } else {
                self.start("Sequence", vec![]);
                for c in &s.pre {
                    self.condition(src, s, c);
                }
                self.end("Sequence");
            }
        }
        if !values.is_empty() {
            self.start("Sequence", vec![attr("name", "initial values")]);
            for (key, value) in values {
                self.empty(
                    "SetBlackboard",
                    vec![attr("output_key", key), attr("value", value)],
                );
            }
        }
        if !s.post.is_empty() {
            self.start("Sequence", vec![attr("name", "post")]);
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
            self.end("Sequence");
        }
        if !values.is_empty() {
            self.end("Sequence");
        }
        if guarded {
            // A pre-condition that does not hold makes the skill skipped.
            self.empty(
                "AlwaysFailure",
                vec![attr("name", "skipped"), attr("_skipIf", "true")],
            );
            self.end("IfThenElse");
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
            self.start(tag, attrs.clone());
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
        self.start(tag, attrs);
        self.children(p, s, children, matches!(inner, Processor::Parallel));
        self.end(tag);
        for (tag, _) in decorators.iter().rev() {
            self.end(tag);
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
                        self.start("Fallback", vec![attr("name", "skipped is failure")]);
                    }
                    self.empty("SubTree", subtree_attrs(s, child, &instance, bindings));
                    if convert {
                        self.empty("AlwaysFailure", vec![]);
                        self.end("Fallback");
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
        let label = text(src, c.span);
        if c.negated {
            self.start("Inverter", vec![attr("name", &label)]);
            self.leaf("Condition", id, None, ports);
            self.end("Inverter");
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
        let model = self.models.entry(id).or_insert_with(|| Model {
            kind,
            ports: BTreeMap::new(),
        });
        let mut attrs: Vec<Attr> = name.map(|n| ("name".into(), n)).into_iter().collect();
        for port in ports {
            model
                .ports
                .entry(port.name.clone())
                .and_modify(|(ty, _)| {
                    if *ty != port.ty {
                        *ty = None;
                    }
                })
                .or_insert((port.ty, port.doc));
            attrs.push((port.name, port.value));
        }
        self.empty(id, attrs);
    }

    /// `<TreeNodesModel>`: every custom node used, with its ports, and each skill
    /// with parameters as a SubTree model (Groot2 shows them as its ports).
    fn models(&mut self, p: &Program, order: &[SkillId]) {
        self.start("TreeNodesModel", vec![]);
        let models = std::mem::take(&mut self.models);
        for (id, m) in &models {
            let ports = m.ports.iter().map(|(name, (ty, doc))| {
                let mut attrs = vec![attr("name", name)];
                if let Some(ty) = ty {
                    attrs.push(attr("type", ty));
                }
                (attrs, doc.clone())
            });
            self.model(m.kind, id, "input_port", ports.collect());
        }
        for &id in order {
            let s = p.skill(id);
            let ports = s.params.iter().map(|q| {
                let doc = match &q.kind {
                    ParamType::Object { ty, label: None } => format!("an object: {ty}"),
                    ParamType::Object { ty, label: Some(l) } => format!("an object: {ty}(\"{l}\")"),
                    ParamType::Value(lit) => format!("a value, initially {}", literal(lit, false)),
                };
                (vec![attr("name", &q.name)], doc)
            });
            let ports: Vec<_> = ports.collect();
            if !ports.is_empty() {
                self.model("SubTree", &tree_id(&s.name), "inout_port", ports);
            }
        }
        self.end("TreeNodesModel");
    }

    fn model(&mut self, kind: &str, id: &str, port: &str, ports: Vec<(Vec<Attr>, String)>) {
        if ports.is_empty() {
            self.empty(kind, vec![attr("ID", id)]);
            return;
        }
        self.start(kind, vec![attr("ID", id)]);
        for (attrs, doc) in ports {
            self.start(port, attrs);
            let doc = escape(&doc);
            let text = BytesText::from_escaped(doc.as_str());
            write(&mut self.w, Event::Text(text));
            self.end(port);
        }
        self.end(kind);
    }
}

fn write(w: &mut Writer<Vec<u8>>, event: Event<'_>) {
    w.write_event(event)
        .expect("writing into memory cannot fail");
}

/// An element with its attributes, each value escaped here.
fn element<'a>(tag: &'a str, attrs: &[Attr]) -> BytesStart<'a> {
    let mut e = BytesStart::new(tag);
    for (name, value) in attrs {
        e.push_attribute(Attribute {
            key: QName(name),
            value: Cow::Owned(escape(value)),
        });
    }
    e
}

/// XML-escapes an attribute value or a text: markup characters become entities,
/// tab and line breaks character references (a parser would turn them into blanks),
/// and the control characters XML 1.0 cannot carry at all U+FFFD.
fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\t' => out.push_str("&#9;"),
            '\n' => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            c if c < ' ' || c == '\u{FFFE}' || c == '\u{FFFF}' => out.push('\u{FFFD}'),
            c => out.push(c),
        }
    }
    out
}

/// Every skill reached from `root`, each once, in preorder; and the value keys with
/// their initial values, as ebt's executor makes them: a key is a parameter's name
/// unless the parent binds it to one of its own, and starts at the literal of the
/// first declaration met in preorder.
fn walk(p: &Program, root: SkillId) -> (Vec<SkillId>, Vec<(String, String)>) {
    let (mut order, mut values) = (Vec::new(), Vec::new());
    let mut known = HashSet::new();
    let mut seen = HashSet::new();
    let mut stack: Vec<(SkillId, &[Binding])> = vec![(root, &[])];
    while let Some((id, bindings)) = stack.pop() {
        let s = p.skill(id);
        for (j, q) in s.params.iter().enumerate() {
            let to_parent = bindings
                .iter()
                .any(|b| b.param == j && matches!(b.value, Operand::Param(_)));
            if to_parent || !known.insert(q.name.as_str()) {
                continue;
            }
            if let ParamType::Value(lit) = &q.kind {
                values.push((q.name.clone(), literal(lit, false)));
            }
        }
        // A skill used again has the same children with the same bindings: no new keys.
        if !seen.insert(id) {
            continue;
        }
        order.push(id);
        if let SkillBody::Compound { children, .. } = &s.body {
            for c in children.iter().rev() {
                if let Child::Skill { id, bindings, .. } = c {
                    stack.push((*id, bindings));
                }
            }
        }
    }
    (order, values)
}

/// The names a `<BehaviorTree>` cannot take: BT.CPP's own nodes (4.8 to 4.10),
/// the custom ones, and `root` (4.10).
const TAKEN: &str = "AlwaysFailure AlwaysSuccess AsyncFallback AsyncSequence Delay Fallback \
    ForceFailure ForceSuccess IfThenElse Inverter KeepRunningUntilFailure LoopBool LoopDouble \
    LoopInt LoopString Parallel ParallelAll Precondition ReactiveFallback ReactiveSequence \
    Repeat RetryUntilSuccessful RunOnce Script ScriptCondition Sequence SequenceStar \
    SequenceWithMemory SetBlackboard SkipUnlessUpdated Sleep SubTree Switch2 Switch3 Switch4 \
    Switch5 Switch6 Timeout TryCatch UnsetBlackboard WaitValueUpdate WasEntryUpdated WhileDoElse \
    ConfigMotion MotionCtrl Wait IsType IsGrounded HasProperty Property Relation root Root";

/// A skill's tree ID: its name, with a `_` appended when the name is taken or ends
/// in `_` (so that the mapping reverses: drop one trailing `_`).
fn tree_id(name: &str) -> String {
    if name.ends_with('_') || TAKEN.split_whitespace().any(|t| t == name) {
        format!("{name}_")
    } else {
        name.to_string()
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

/// A literal, or a parameter's blackboard key; `broadcast` writes one number for a
/// whole vector as its three equal components.
fn operand(s: &Skill, o: &Operand, broadcast: bool) -> String {
    match o {
        Operand::Param(k) => key(s, *k),
        Operand::Literal(l) => literal(l, broadcast),
    }
}

/// Numbers as the shortest decimal that reads back as the same double.
fn literal(l: &Literal, broadcast: bool) -> String {
    match l {
        Literal::Number { value, .. } if broadcast => [*value; 3].map(|v| v.to_string()).join(";"),
        Literal::Number { value, .. } => value.to_string(),
        Literal::Vector { value, .. } => value.map(|v| v.to_string()).join(";"),
        Literal::Bool(b) => b.to_string(),
        Literal::Str(s) => s.clone(),
    }
}

fn literal_type(l: &Literal) -> Option<&'static str> {
    Some(match l {
        Literal::Number { .. } => "double",
        Literal::Vector { .. } => "std::vector<double>",
        Literal::Bool(_) => "bool",
        Literal::Str(_) => "std::string",
    })
}

/// A duration in whole milliseconds, as BT.CPP's `Timeout` takes it (at least 1).
fn msec(seconds: f64) -> String {
    format!("{}", (seconds * 1000.0).round().max(1.0))
}

fn key(s: &Skill, k: usize) -> String {
    format!("{{{}}}", s.params[k].name)
}

fn relation_name(r: Relation) -> String {
    match r {
        Relation::Allen(rel, axis) => format!("{}{}", rel.short(), axis.name()),
        Relation::Contain => "contain".into(),
        Relation::HasA => "hasA".into(),
    }
}

/// The source text of a span on one line, blanks collapsed.
fn text(sources: &SourceMap, span: Span) -> String {
    sources
        .slice(span)
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
}

//! Expanding a checked program into an instance tree grounded in a world.
//!
//! The checked skills form a DAG; every use of a skill becomes an instance,
//! numbered in preorder so that each subtree is a contiguous range. Parameters
//! map to blackboard slots (through bindings), and object slots ground in the
//! world's objects by type, label and, among several candidates, name.

use ebt_lang::Code;
use ebt_lang::params::MgParam;
use std::collections::HashMap;

use crate::executor::*;
use ebt_lang::{
    self, Binding, BuiltinKind, Child, CondKind, Literal, Operand, ParamType, Program, SkillBody,
    SkillId,
};
use ebt_lang::{Cmp, Processor};
use ebt_lang::{Diagnostic, Span};
use ebt_world::World;
use ebt_world::{Edge, PropValue};

/// More instances than this are refused: a DAG of shared skills can expand exponentially.
pub(crate) const MAX_INSTANCES: usize = 1_000_000;

/// A condition that only depends on the grounding; decided once objects are known.
#[derive(Clone, Debug)]
enum Fact {
    IsType(u32, String),
    IsGrounded(u32),
    HasProperty(u32, String),
    Property(u32, String, Cmp, Literal),
    Scene(u32, Edge, u32),
}

struct KeyInfo {
    /// Object type and label when the key holds an object.
    object: Option<(String, Option<String>)>,
    span: Span,
}

struct Builder<'a> {
    world: &'a World,
    nodes: Vec<Node>,
    children: Vec<u32>,
    procs: Vec<Processor>,
    keys: HashMap<String, u32>,
    key_names: Vec<String>,
    key_info: Vec<KeyInfo>,
    blackboard: Vec<BlackboardValue>,
    strings: Vec<String>,
    facts: Vec<Fact>,
    diags: Vec<Diagnostic>,
    /// Which of the world's skill settings replaced a literal somewhere.
    used: Vec<bool>,
}

/// A job still to expand: what, its path, and its parent node with the child's position.
type Pending<'a> = (Job<'a>, String, Option<(u32, usize)>);

enum Job<'a> {
    Skill {
        id: SkillId,
        bindings: &'a [Binding],
        parent_slots: Vec<u32>,
    },
    Builtin {
        b: &'a ebt_lang::Builtin,
        slots: Vec<u32>,
        /// The skill whose child it is, for `--set skill.NAME...` settings.
        owner: SkillId,
    },
}

/// Expands `root`'s tree and grounds it in `world`.
pub fn build(program: &Program, root: SkillId, world: &World) -> Result<Executor, Vec<Diagnostic>> {
    let mut b = Builder {
        world,
        nodes: Vec::new(),
        children: Vec::new(),
        procs: Vec::new(),
        keys: HashMap::new(),
        key_names: Vec::new(),
        key_info: Vec::new(),
        blackboard: Vec::new(),
        strings: Vec::new(),
        facts: Vec::new(),
        diags: Vec::new(),
        used: vec![false; world.skill_settings.len()],
    };
    // (job, path, parent node and the child's position there)
    let mut stack: Vec<Pending> = vec![(
        Job::Skill {
            id: root,
            bindings: &[],
            parent_slots: Vec::new(),
        },
        program.skill(root).name.clone(),
        None,
    )];
    while let Some((job, path, parent)) = stack.pop() {
        if b.nodes.len() >= MAX_INSTANCES {
            return Err(vec![Diagnostic::error(
                Code::TooLarge,
                format!("the tree expands to more than {MAX_INSTANCES} instances"),
            )
            .label(program.skill(root).span, "the root of the tree")
            .help("skills shared by many parents are expanded once per use; share fewer, or split the task")]);
        }
        let id = b.nodes.len() as u32;
        if let Some((p, k)) = parent {
            let at = b.nodes[p as usize].children.start as usize + k;
            b.children[at] = id;
        }
        match job {
            Job::Builtin {
                b: builtin,
                slots,
                owner,
            } => {
                let kind = b.builtin(&builtin.kind, &slots, &program.skill(owner).name);
                b.push_node(kind, path, 0, Vec::new(), Vec::new(), Vec::new());
            }
            Job::Skill {
                id: sid,
                bindings,
                parent_slots,
            } => {
                let skill = program.skill(sid);
                let (slots, assign) = b.slots(skill, bindings, &parent_slots);
                let pre = skill.pre.iter().map(|c| b.cond(c, skill, &slots)).collect();
                let post = skill
                    .post
                    .iter()
                    .map(|c| b.cond(c, skill, &slots))
                    .collect();
                match &skill.body {
                    SkillBody::Primitive(builtin) => {
                        let kind = b.builtin(&builtin.kind, &slots, &skill.name);
                        b.push_node(kind, path, 0, pre, post, assign);
                    }
                    SkillBody::Compound {
                        processor,
                        children,
                    } => {
                        b.procs.push(processor.clone());
                        let kind = NodeKind::Compound(b.procs.len() as u32 - 1);
                        b.push_node(kind, path.clone(), children.len(), pre, post, assign);
                        let names: Vec<&str> = children
                            .iter()
                            .map(|c| match c {
                                Child::Skill { id, .. } => program.skill(*id).name.as_str(),
                                Child::Builtin(bi) => bi.kind.name(),
                            })
                            .collect();
                        for (k, c) in children.iter().enumerate().rev() {
                            let name = names[k];
                            let twins = names.iter().filter(|n| **n == name).count();
                            let child_path = if twins > 1 {
                                format!(
                                    "{path}/{name}.{}",
                                    names[..=k].iter().filter(|n| **n == name).count()
                                )
                            } else {
                                format!("{path}/{name}")
                            };
                            let job = match c {
                                Child::Skill { id, bindings, .. } => Job::Skill {
                                    id: *id,
                                    bindings,
                                    parent_slots: slots.clone(),
                                },
                                Child::Builtin(bi) => Job::Builtin {
                                    b: bi,
                                    slots: slots.clone(),
                                    owner: sid,
                                },
                            };
                            stack.push((job, child_path, Some((id, k))));
                        }
                    }
                }
            }
        }
    }
    // Subtree ends, from the leaves up: nodes are in preorder.
    let n = b.nodes.len();
    let mut size = vec![1u32; n];
    for i in (0..n).rev() {
        let r = b.nodes[i].children.clone();
        for k in r {
            size[i] += size[b.children[k as usize] as usize];
        }
        b.nodes[i].end = i as u32 + size[i];
    }
    for (set, used) in world.skill_settings.iter().zip(&b.used) {
        if !used {
            let near =
                ebt_lang::did_you_mean(&set.skill, program.skills.iter().map(|k| k.name.as_str()));
            let axis = set.axis.map_or(String::new(), |a| {
                format!(".{}", ["x", "y", "z"][a as usize])
            });
            let name = ebt_lang::params::info(set.param).name;
            b.diags.push(
                Diagnostic::error(
                    Code::BadSet,
                    format!("`--set {}` changes nothing: no `ConfigMotion` of a skill `{}` in this tree sets `{name}{axis}`", set.key, set.skill),
                )
                .help(near.unwrap_or_else(|| {
                    "a skill's setting replaces a value its ConfigMotion writes; name a skill of the tree and a parameter it sets".into()
                })),
            );
        }
    }
    b.ground();
    if !b.diags.is_empty() {
        return Err(b.diags);
    }
    b.decide_facts();
    Ok(Executor {
        mem: NodeMemory {
            running: vec![false; n],
            index: vec![0; n],
            done: vec![false; n],
            tries: vec![0; n],
            started: vec![f64::NAN; n],
            alive: vec![0; n],
            visited: vec![(0, Status::Skipped); n],
            blame: vec![Blame::None; n],
        },
        active: Vec::with_capacity(
            b.nodes
                .iter()
                .filter(|x| matches!(x.kind, NodeKind::Config(_)))
                .count(),
        ),
        counts: vec![0; n],
        nodes: b.nodes,
        procs: b.procs.into(),
        children: b.children,
        blackboard: b.blackboard,
        keys: b.key_names,
        tick_count: 0,
        stopping: false,
        tolerance: world.robot.tolerance,
    })
}

impl Builder<'_> {
    fn push_node(
        &mut self,
        kind: NodeKind,
        path: String,
        kids: usize,
        pre: Vec<Guard>,
        post: Vec<Guard>,
        assign: Vec<(u32, BlackboardValue)>,
    ) {
        let start = self.children.len() as u32;
        self.children.extend(std::iter::repeat_n(u32::MAX, kids));
        self.nodes.push(Node {
            kind,
            path,
            children: start..start + kids as u32,
            pre,
            post,
            assign,
            end: 0,
        });
    }

    fn slot_value(&mut self, lit: &Literal) -> BlackboardValue {
        match lit {
            Literal::Number { value, .. } => BlackboardValue::Num(*value),
            Literal::Vector { value, .. } => BlackboardValue::Vec3(*value),
            Literal::Bool(b) => BlackboardValue::Bool(*b),
            Literal::Str(s) => {
                self.strings.push(s.clone());
                BlackboardValue::Str(self.strings.len() as u32 - 1)
            }
        }
    }

    /// The slot of blackboard key `name`, created on first use.
    fn key(&mut self, name: &str, kind: &ParamType, span: Span) -> u32 {
        if let Some(&s) = self.keys.get(name) {
            if let (BlackboardValue::Unset, ParamType::Value(lit)) =
                (self.blackboard[s as usize], kind)
            {
                self.blackboard[s as usize] = self.slot_value(lit);
            }
            return s;
        }
        let s = self.blackboard.len() as u32;
        self.keys.insert(name.to_string(), s);
        self.key_names.push(name.to_string());
        let (object, initial) = match kind {
            ParamType::Object { ty, label } => {
                (Some((ty.clone(), label.clone())), BlackboardValue::Unset)
            }
            ParamType::Value(lit) => (None, self.slot_value(lit)),
        };
        self.key_info.push(KeyInfo { object, span });
        self.blackboard.push(initial);
        s
    }

    /// Each parameter's slot, and the assignments literal bindings make.
    fn slots(
        &mut self,
        skill: &ebt_lang::Skill,
        bindings: &[Binding],
        parent_slots: &[u32],
    ) -> (Vec<u32>, Vec<(u32, BlackboardValue)>) {
        let mut slots = Vec::with_capacity(skill.params.len());
        let mut assign = Vec::new();
        for (j, p) in skill.params.iter().enumerate() {
            match bindings.iter().find(|b| b.param == j).map(|b| &b.value) {
                Some(Operand::Param(k)) => slots.push(parent_slots[*k]),
                Some(Operand::Literal(lit)) => {
                    let s = self.key(&p.name, &p.kind, p.span);
                    let v = self.slot_value(lit);
                    assign.push((s, v));
                    slots.push(s);
                }
                None => slots.push(self.key(&p.name, &p.kind, p.span)),
            }
        }
        (slots, assign)
    }

    fn val(&mut self, op: &Operand, slots: &[u32]) -> Input {
        match op {
            Operand::Param(k) => Input::Slot(slots[*k]),
            Operand::Literal(Literal::Number { value, .. }) => Input::Num(*value),
            Operand::Literal(Literal::Vector { value, .. }) => Input::Vec3(*value),
            Operand::Literal(Literal::Bool(b)) => Input::Bool(*b),
            Operand::Literal(Literal::Str(_)) => Input::Num(0.0),
        }
    }

    fn builtin(&mut self, kind: &BuiltinKind, slots: &[u32], owner: &str) -> NodeKind {
        match kind {
            BuiltinKind::ConfigMotion(settings) => NodeKind::Config(
                settings
                    .iter()
                    .map(|s| {
                        let mut value = self.val(&s.value, slots);
                        self.replace(owner, s.param, s.axis, &mut value);
                        ResolvedSetting {
                            param: s.param,
                            axis: s.axis,
                            value,
                        }
                    })
                    .collect(),
            ),
            BuiltinKind::MotionCtrl => NodeKind::MotionCtrl,
            BuiltinKind::Wait(d) => NodeKind::Wait(self.val(d, slots)),
        }
    }

    /// Applies the world's `--set skill.OWNER.PARAM[.AXIS]` settings to one literal
    /// setting of `owner`'s ConfigMotion: a number, or one component of a vector.
    fn replace(&mut self, owner: &str, param: MgParam, axis: Option<u8>, value: &mut Input) {
        for (k, set) in self.world.skill_settings.iter().enumerate() {
            if set.skill != owner || set.param != param {
                continue;
            }
            match (axis, set.axis, &mut *value) {
                (a, b, Input::Num(v)) if a == b => *v = set.value,
                (None, Some(i), Input::Vec3(v)) => v[i as usize] = set.value,
                _ => continue,
            }
            self.used[k] = true;
        }
    }

    fn cond(&mut self, c: &ebt_lang::Condition, skill: &ebt_lang::Skill, slots: &[u32]) -> Guard {
        let cond = match &c.kind {
            CondKind::IsType { x, ty } => self.placeholder(Fact::IsType(slots[*x], ty.clone())),
            CondKind::IsGrounded { x } => self.placeholder(Fact::IsGrounded(slots[*x])),
            CondKind::HasProperty { x, property } => {
                self.placeholder(Fact::HasProperty(slots[*x], property.clone()))
            }
            CondKind::Property {
                op,
                x,
                property,
                value,
            } => match (ebt_lang::sensed::parse(property), value) {
                (Some(what), Literal::Number { value, .. }) => Test::Sensed {
                    slot: slots[*x],
                    what,
                    op: *op,
                    value: *value,
                },
                _ => self.placeholder(Fact::Property(
                    slots[*x],
                    property.clone(),
                    *op,
                    value.clone(),
                )),
            },
            CondKind::Relation { dst, relation, src } => match relation {
                ebt_lang::Relation::Allen(rel, axis) => Test::Allen {
                    dst: slots[*dst],
                    rel: *rel,
                    axis: *axis,
                    src: slots[*src],
                },
                ebt_lang::Relation::Contain => {
                    self.placeholder(Fact::Scene(slots[*dst], Edge::Contain, slots[*src]))
                }
                ebt_lang::Relation::HasA => {
                    self.placeholder(Fact::Scene(slots[*dst], Edge::HasA, slots[*src]))
                }
            },
        };
        Guard {
            cond,
            negated: c.negated,
            text: crate::explain::written(c, &skill.params),
        }
    }

    /// A fact to decide once the objects are grounded.
    fn placeholder(&mut self, f: Fact) -> Test {
        self.facts.push(f);
        Test::Pending(self.facts.len() as u32 - 1)
    }

    fn ground(&mut self) {
        for s in 0..self.key_info.len() {
            let Some((ty, label)) = self.key_info[s].object.clone() else {
                continue;
            };
            let name = self.key_names[s].clone();
            let found: Vec<usize> = self.world.candidates(&ty, label.as_deref()).collect();
            let pick = match found.as_slice() {
                [one] => Some(*one),
                [] => None,
                many => many.iter().copied().find(|&o| {
                    self.world.objects[o].name == name || self.world.objects[o].label == name
                }),
            };
            match pick {
                Some(o) => self.blackboard[s] = BlackboardValue::Object(o),
                None => {
                    let what = match &label {
                        Some(l) => format!("type {ty} and label `{l}`"),
                        None => format!("type {ty}"),
                    };
                    // A label close to one an object of the type carries is a likely typo.
                    let near_label = label.as_deref().filter(|_| found.is_empty()).and_then(|l| {
                        let labels = self
                            .world
                            .objects
                            .iter()
                            .filter(|o| o.ty == ty)
                            .map(|o| o.label.as_str());
                        ebt_lang::did_you_mean(l, labels)
                    });
                    let help = if let Some(near) = near_label {
                        near
                    } else if found.is_empty() {
                        let mut types: Vec<&str> =
                            self.world.objects.iter().map(|o| o.ty.as_str()).collect();
                        types.sort_unstable();
                        types.dedup();
                        format!("the world's object types are: {}", types.join(", "))
                    } else {
                        format!(
                            "several objects fit ({}); name the parameter after one, or give a label: `{name}: {ty}(\"{}\")`",
                            found
                                .iter()
                                .map(|&o| self.world.objects[o].name.as_str())
                                .collect::<Vec<_>>()
                                .join(", "),
                            self.world.objects[found[0]].label
                        )
                    };
                    let msg = if found.is_empty() {
                        format!(
                            "parameter `{name}` grounds in no object: the world has none of {what}"
                        )
                    } else {
                        format!(
                            "parameter `{name}` could ground in {} objects of {what}",
                            found.len()
                        )
                    };
                    self.diags.push(
                        Diagnostic::error(Code::Grounding, msg)
                            .label(self.key_info[s].span, "declared here")
                            .help(help),
                    );
                }
            }
        }
    }

    fn object(&self, slot: u32) -> Option<usize> {
        match self.blackboard.get(slot as usize) {
            Some(BlackboardValue::Object(o)) => Some(*o),
            _ => None,
        }
    }

    fn decide(&self, f: &Fact) -> bool {
        let w = self.world;
        match f {
            Fact::IsType(s, ty) => self.object(*s).is_some_and(|o| w.objects[o].ty == *ty),
            Fact::IsGrounded(s) => self.object(*s).is_some_and(|o| w.objects[o].id >= 0),
            Fact::HasProperty(s, p) => self.object(*s).is_some_and(|o| {
                w.objects[o].properties.iter().any(|(k, _)| k == p)
                    || (ebt_lang::sensed::parse(p).is_some() && (w.ee.is_some_and(|ee| ee == o || w.related(ee, Edge::Contain, o))
                        || w.script.iter().any(|e| matches!(&e.what, ebt_world::ScriptKind::Sensed { object, property, .. } if *object == o && property == p))))
            }),
            Fact::Property(s, p, op, lit) => self.object(*s).is_some_and(|o| {
                let Some((_, v)) = w.objects[o].properties.iter().find(|(k, _)| k == p) else { return false };
                let ord = match (v, lit) {
                    (PropValue::Num(a), Literal::Number { value, .. }) => a.partial_cmp(value),
                    (PropValue::Bool(a), Literal::Bool(b)) => Some(a.cmp(b)),
                    (PropValue::Text(a), Literal::Str(b)) => Some(a.as_str().cmp(b.as_str())),
                    _ => None,
                };
                ord.is_some_and(|ord| match op {
                    Cmp::Eq => ord.is_eq(),
                    Cmp::Ne => ord.is_ne(),
                    Cmp::Lt => ord.is_lt(),
                    Cmp::Le => ord.is_le(),
                    Cmp::Gt => ord.is_gt(),
                    Cmp::Ge => ord.is_ge(),
                })
            }),
            Fact::Scene(d, edge, s) => match (self.object(*d), self.object(*s)) {
                (Some(d), Some(s)) => w.related(d, *edge, s),
                _ => false,
            },
        }
    }

    fn decide_facts(&mut self) {
        let decided: Vec<bool> = self.facts.iter().map(|f| self.decide(f)).collect();
        for node in &mut self.nodes {
            for c in node.pre.iter_mut().chain(node.post.iter_mut()) {
                if let Test::Pending(i) = c.cond {
                    c.cond = Test::Fixed(decided[i as usize]);
                }
            }
        }
    }
}

/// `ebt check --world`: the diagnostics of grounding the program in `world`, without running it.
/// A program with a root is expanded and grounded; a library's object parameters must
/// each find an object of their type. [`world_lint`](crate::world_lint)'s verdicts come first.
pub fn ground_check(program: &Program, world: &World) -> Vec<Diagnostic> {
    use ebt_lang::ParamType;
    let mut diags = crate::world_lint(program, world);
    diags.extend(match program.root {
        Some(root) => build(program, root, world).err().unwrap_or_default(),
        None => program
            .skills
            .iter()
            .flat_map(|s| &s.params)
            .filter_map(|p| match &p.kind {
                ParamType::Object { ty, label }
                    if world.candidates(ty, label.as_deref()).next().is_none() =>
                {
                    Some(
                        Diagnostic::error(
                            Code::Grounding,
                            format!(
                                "parameter `{}` grounds in no object: the world has no {ty}",
                                p.name
                            ),
                        )
                        .label(p.span, "declared here")
                        .help("add such an object to the world, or change the parameter's type"),
                    )
                }
                _ => None,
            })
            .collect::<Vec<_>>(),
    });
    diags
}

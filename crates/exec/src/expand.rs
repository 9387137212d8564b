//! Expansion: every use of a skill in the checked DAG becomes an instance,
//! numbered in preorder so that each subtree is a contiguous range. Parameters map
//! to blackboard slots through bindings; conditions compile to tests, those of the
//! grounding left pending until objects are known.

use std::collections::HashMap;

use ebt_lang::params::MgParam;
use ebt_lang::{
    Binding, BuiltinKind, Child, Code, CondKind, Diagnostic, Literal, Operand, ParamType,
    Processor, Program, Skill, SkillBody, SkillId, Span,
};
use ebt_world::{Edge, World};

use crate::blackboard::{BlackboardValue, Input};
use crate::ground::{Fact, KeyInfo};
use crate::node_id::NodeId;
use crate::tree::{Guard, Node, NodeKind, ResolvedSetting, Test, Tree};

/// More instances than this are refused: a DAG of shared skills can expand exponentially.
pub(crate) const MAX_INSTANCES: usize = 1_000_000;

/// A tree being expanded: the instances so far and what they refer to.
pub(crate) struct Expander<'a> {
    world: &'a World,
    pub(crate) nodes: Vec<Node>,
    children: Vec<NodeId>,
    procs: Vec<Processor>,
    /// Each key's slot, by name.
    keys: HashMap<String, u32>,
    pub(crate) key_names: Vec<String>,
    pub(crate) key_info: Vec<KeyInfo>,
    pub(crate) blackboard: Vec<BlackboardValue>,
    strings: Vec<String>,
    pub(crate) facts: Vec<Fact>,
    /// Which of the world's skill settings replaced a literal somewhere.
    pub(crate) used: Vec<bool>,
}

/// A job still to expand: what, its path, and its parent node with the child's position.
type Pending<'a> = (Job<'a>, String, Option<(NodeId, usize)>);

/// What a pending instance is an instance of.
enum Job<'a> {
    /// A use of a skill, with its bindings and the slots of its parent's parameters.
    Skill {
        id: SkillId,
        bindings: &'a [Binding],
        parent_slots: Vec<u32>,
    },
    /// A built-in child of a compound skill, reading its parameters' slots.
    Builtin {
        b: &'a ebt_lang::Builtin,
        slots: Vec<u32>,
        /// The skill whose child it is, for `--set skill.NAME...` settings.
        owner: SkillId,
    },
}

/// A compound instance just pushed: what its children's jobs need.
struct Compound<'a> {
    /// The slots of its parameters.
    slots: Vec<u32>,
    /// Its path.
    path: String,
    /// Its children, as the skill lists them.
    children: &'a [Child],
}

impl<'a> Expander<'a> {
    /// Nothing expanded yet.
    pub(crate) fn new(world: &'a World) -> Expander<'a> {
        Expander {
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
            used: vec![false; world.skill_settings.len()],
        }
    }

    /// Expands `root`'s tree, depth first so that nodes come in preorder.
    pub(crate) fn expand(&mut self, program: &'a Program, root: SkillId) -> Result<(), Diagnostic> {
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
            if self.nodes.len() >= MAX_INSTANCES {
                return Err(too_large(program.skill(root).span));
            }
            let id = NodeId::at(self.nodes.len());
            if let Some((p, k)) = parent {
                let at = self.nodes[p.index()].children.start as usize + k;
                self.children[at] = id;
            }
            match job {
                Job::Builtin { b, slots, owner } => {
                    let kind = self.builtin(&b.kind, &slots, &program.skill(owner).name);
                    self.push_node(kind, path, 0, Vec::new(), Vec::new(), Vec::new());
                }
                Job::Skill {
                    id: sid,
                    bindings,
                    parent_slots,
                } => {
                    let compound = self.skill(program, sid, bindings, &parent_slots, path);
                    if let Some(Compound {
                        slots,
                        path,
                        children,
                    }) = compound
                    {
                        stack.extend(child_jobs(program, sid, children, slots, &path, id));
                    }
                }
            }
        }
        self.mark_subtree_ends();
        Ok(())
    }

    /// The instance of skill `sid` at `path`; for a compound skill, what its
    /// children's jobs need.
    fn skill(
        &mut self,
        program: &'a Program,
        sid: SkillId,
        bindings: &[Binding],
        parent_slots: &[u32],
        path: String,
    ) -> Option<Compound<'a>> {
        let skill = program.skill(sid);
        let (slots, assign) = self.slots(skill, bindings, parent_slots);
        let pre = skill
            .pre
            .iter()
            .map(|c| self.cond(c, skill, &slots))
            .collect();
        let post = skill
            .post
            .iter()
            .map(|c| self.cond(c, skill, &slots))
            .collect();
        match &skill.body {
            SkillBody::Primitive(builtin) => {
                let kind = self.builtin(&builtin.kind, &slots, &skill.name);
                self.push_node(kind, path, 0, pre, post, assign);
                None
            }
            SkillBody::Compound {
                processor,
                children,
            } => {
                self.procs.push(processor.clone());
                let kind = NodeKind::Compound(self.procs.len() as u32 - 1);
                self.push_node(kind, path.clone(), children.len(), pre, post, assign);
                Some(Compound {
                    slots,
                    path,
                    children,
                })
            }
        }
    }

    /// Each node's subtree end, from the leaves up: nodes are in preorder.
    fn mark_subtree_ends(&mut self) {
        let n = self.nodes.len();
        let mut size = vec![1u32; n];
        for i in (0..n).rev() {
            let r = self.nodes[i].children.clone();
            for k in r {
                size[i] += size[self.children[k as usize].index()];
            }
            self.nodes[i].end = NodeId::new(i as u32 + size[i]);
        }
    }

    /// The tree expanded, with the blackboard as grounding left it.
    pub(crate) fn into_tree(self) -> Tree {
        Tree {
            nodes: self.nodes,
            procs: self.procs.into(),
            children: self.children,
            keys: self.key_names,
            initial: self.blackboard,
            tolerance: self.world.robot.tolerance,
        }
    }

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
        // Placeholders until each child is expanded and takes its place.
        self.children
            .extend(std::iter::repeat_n(NodeId::new(u32::MAX), kids));
        self.nodes.push(Node {
            kind,
            path,
            children: start..start + kids as u32,
            pre,
            post,
            assign,
            // Set once the subtree is expanded.
            end: NodeId::new(0),
        });
    }

    /// The slot value a literal starts as (a string goes to the string table).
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
        skill: &Skill,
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

    /// What a built-in reads for an operand: a fixed value, or a parameter's slot.
    fn val(&mut self, op: &Operand, slots: &[u32]) -> Input {
        match op {
            Operand::Param(k) => Input::Slot(slots[*k]),
            Operand::Literal(Literal::Number { value, .. }) => Input::Num(*value),
            Operand::Literal(Literal::Vector { value, .. }) => Input::Vec3(*value),
            Operand::Literal(Literal::Bool(b)) => Input::Bool(*b),
            Operand::Literal(Literal::Str(_)) => Input::Num(0.0),
        }
    }

    /// A built-in's node, its operands resolved against its skill's slots.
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

    /// A condition compiled: sensed and Allen tests read the state each tick; the
    /// rest depend only on the grounding and wait, pending, for it.
    fn cond(&mut self, c: &ebt_lang::Condition, skill: &Skill, slots: &[u32]) -> Guard {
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
}

/// The jobs of compound skill `sid`'s children, last first, so that the stack
/// expands them in order. A child's path is its parent's and its name, numbered
/// among children of the same name (`shake.1`, `shake.2`).
fn child_jobs<'a>(
    program: &'a Program,
    sid: SkillId,
    children: &'a [Child],
    slots: Vec<u32>,
    path: &str,
    parent: NodeId,
) -> impl Iterator<Item = Pending<'a>> {
    let names: Vec<&str> = children
        .iter()
        .map(|c| match c {
            Child::Skill { id, .. } => program.skill(*id).name.as_str(),
            Child::Builtin(bi) => bi.kind.name(),
        })
        .collect();
    let paths: Vec<String> = (0..names.len())
        .map(|k| child_path(path, &names, k))
        .collect();
    children
        .iter()
        .zip(paths)
        .enumerate()
        .rev()
        .map(move |(k, (c, child_path))| {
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
            (job, child_path, Some((parent, k)))
        })
}

/// The path of child `k` of the node at `path`, whose children are named `names`.
fn child_path(path: &str, names: &[&str], k: usize) -> String {
    let name = names[k];
    let twins = names.iter().filter(|n| **n == name).count();
    if twins > 1 {
        let nth = names[..=k].iter().filter(|n| **n == name).count();
        format!("{path}/{name}.{nth}")
    } else {
        format!("{path}/{name}")
    }
}

/// The refusal of a tree past [`MAX_INSTANCES`].
fn too_large(root: Span) -> Diagnostic {
    Diagnostic::error(
        Code::TooLarge,
        format!("the tree expands to more than {MAX_INSTANCES} instances"),
    )
    .label(root, "the root of the tree")
    .help("skills shared by many parents are expanded once per use; share fewer, or split the task")
}

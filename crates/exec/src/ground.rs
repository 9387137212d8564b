//! Grounding: each object parameter takes the world's object of its type and
//! label (among several, the one named like it), and the conditions that depend
//! only on the grounding are decided once.

use ebt_lang::{Cmp, Code, Diagnostic, Literal, Span};
use ebt_world::{Edge, PropValue, World};

use crate::blackboard::{BlackboardValue, object_in};
use crate::tree::{Node, Test};

/// A condition that only depends on the grounding; decided once objects are known.
#[derive(Clone, Debug)]
pub(crate) enum Fact {
    /// `isType(x, T)`, of the object in this slot.
    IsType(u32, String),
    /// `isGrounded(x)`: the object has a perception id.
    IsGrounded(u32),
    /// `hasProperty(x, p)`: declared, or sensed by a runtime.
    HasProperty(u32, String),
    /// A declared (static) property compared with a literal.
    Property(u32, String, Cmp, Literal),
    /// A scene-graph edge between two slots' objects.
    Scene(u32, Edge, u32),
}

/// What grounding needs of a blackboard key.
pub(crate) struct KeyInfo {
    /// Object type and label when the key holds an object.
    pub(crate) object: Option<(String, Option<String>)>,
    /// Where the parameter that made it is declared.
    pub(crate) span: Span,
}

/// Puts each object key's object in its slot, or a diagnostic in `diags` for a key
/// that grounds in none, or in several that its name does not tell apart.
pub(crate) fn ground_objects(
    world: &World,
    keys: &[String],
    info: &[KeyInfo],
    blackboard: &mut [BlackboardValue],
    diags: &mut Vec<Diagnostic>,
) {
    for (s, key) in info.iter().enumerate() {
        let Some((ty, label)) = &key.object else {
            continue;
        };
        let name = &keys[s];
        let found: Vec<usize> = world.candidates(ty, label.as_deref()).collect();
        let pick = match found.as_slice() {
            [one] => Some(*one),
            [] => None,
            many => many
                .iter()
                .copied()
                .find(|&o| world.objects[o].name == *name || world.objects[o].label == *name),
        };
        match pick {
            Some(o) => blackboard[s] = BlackboardValue::Object(o),
            None => diags.push(ungrounded(
                world,
                name,
                ty,
                label.as_deref(),
                &found,
                key.span,
            )),
        }
    }
}

/// The diagnostic of parameter `name` that grounds in no object of its type and
/// label, or in several (`found`).
fn ungrounded(
    world: &World,
    name: &str,
    ty: &str,
    label: Option<&str>,
    found: &[usize],
    span: Span,
) -> Diagnostic {
    let what = match label {
        Some(l) => format!("type {ty} and label `{l}`"),
        None => format!("type {ty}"),
    };
    // A label close to one an object of the type carries is a likely typo.
    let near_label = label.filter(|_| found.is_empty()).and_then(|l| {
        let labels = world
            .objects
            .iter()
            .filter(|o| o.ty == ty)
            .map(|o| o.label.as_str());
        ebt_lang::did_you_mean(l, labels)
    });
    let help = if let Some(near) = near_label {
        near
    } else if found.is_empty() {
        let mut types: Vec<&str> = world.objects.iter().map(|o| o.ty.as_str()).collect();
        types.sort_unstable();
        types.dedup();
        format!("the world's object types are: {}", types.join(", "))
    } else {
        format!(
            "several objects fit ({}); name the parameter after one, or give a label: `{name}: {ty}(\"{}\")`",
            found
                .iter()
                .map(|&o| world.objects[o].name.as_str())
                .collect::<Vec<_>>()
                .join(", "),
            world.objects[found[0]].label
        )
    };
    let msg = if found.is_empty() {
        format!("parameter `{name}` grounds in no object: the world has none of {what}")
    } else {
        format!(
            "parameter `{name}` could ground in {} objects of {what}",
            found.len()
        )
    };
    Diagnostic::error(Code::Grounding, msg)
        .label(span, "declared here")
        .help(help)
}

/// Replaces every pending test of `nodes` by the truth of its fact.
pub(crate) fn decide_facts(
    world: &World,
    facts: &[Fact],
    blackboard: &[BlackboardValue],
    nodes: &mut [Node],
) {
    let decided: Vec<bool> = facts.iter().map(|f| decide(world, blackboard, f)).collect();
    for node in nodes {
        for c in node.pre.iter_mut().chain(node.post.iter_mut()) {
            if let Test::Pending(i) = c.cond {
                c.cond = Test::Fixed(decided[i as usize]);
            }
        }
    }
}

/// Whether fact `f` holds of the grounded objects.
fn decide(w: &World, bb: &[BlackboardValue], f: &Fact) -> bool {
    let object = |s: u32| object_in(bb, s);
    match f {
        Fact::IsType(s, ty) => object(*s).is_some_and(|o| w.objects[o].ty == *ty),
        Fact::IsGrounded(s) => object(*s).is_some_and(|o| w.objects[o].id >= 0),
        Fact::HasProperty(s, p) => object(*s).is_some_and(|o| has_property(w, o, p)),
        Fact::Property(s, p, op, lit) => object(*s).is_some_and(|o| property(w, o, p, *op, lit)),
        Fact::Scene(d, edge, s) => match (object(*d), object(*s)) {
            (Some(d), Some(s)) => w.related(d, *edge, s),
            _ => false,
        },
    }
}

/// Whether object `o` declares property `p`, or `p` is sensed and some runtime
/// senses it of `o` (the end effector and what it holds, or a script's readings).
fn has_property(w: &World, o: usize, p: &str) -> bool {
    let sensed_here = || {
        w.ee.is_some_and(|ee| ee == o || w.related(ee, Edge::Contain, o))
            || w.script.iter().any(|e| {
                matches!(&e.what, ebt_world::ScriptKind::Sensed { object, property, .. }
                    if *object == o && property == p)
            })
    };
    w.objects[o].properties.iter().any(|(k, _)| k == p)
        || (ebt_lang::sensed::parse(p).is_some() && sensed_here())
}

/// Whether object `o`'s declared property `p` compares with `lit` as `op` says
/// (false where it has none, or of another kind).
fn property(w: &World, o: usize, p: &str, op: Cmp, lit: &Literal) -> bool {
    let Some((_, v)) = w.objects[o].properties.iter().find(|(k, _)| k == p) else {
        return false;
    };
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
}

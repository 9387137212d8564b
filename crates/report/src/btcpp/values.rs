//! How ebt's operands are written as attribute values: literals in SI units,
//! parameters as blackboard keys, durations in milliseconds, relations by name.

use ebt_lang::{Literal, Operand, Relation, Skill};

/// A literal, or a parameter's blackboard key; `broadcast` writes one number for a
/// whole vector as its three equal components.
pub(crate) fn operand(s: &Skill, o: &Operand, broadcast: bool) -> String {
    match o {
        Operand::Param(k) => key(s, *k),
        Operand::Literal(l) => literal(l, broadcast),
    }
}

/// Numbers as the shortest decimal that reads back as the same double.
pub(crate) fn literal(l: &Literal, broadcast: bool) -> String {
    match l {
        Literal::Number { value, .. } if broadcast => [*value; 3].map(|v| v.to_string()).join(";"),
        Literal::Number { value, .. } => value.to_string(),
        Literal::Vector { value, .. } => value.map(|v| v.to_string()).join(";"),
        Literal::Bool(b) => b.to_string(),
        Literal::Str(s) => s.clone(),
    }
}

/// The C++ type a literal's port takes.
pub(crate) fn literal_type(l: &Literal) -> Option<&'static str> {
    Some(match l {
        Literal::Number { .. } => "double",
        Literal::Vector { .. } => "std::vector<double>",
        Literal::Bool(_) => "bool",
        Literal::Str(_) => "std::string",
    })
}

/// A duration in whole milliseconds, as BT.CPP's `Timeout` takes it (at least 1).
pub(crate) fn msec(seconds: f64) -> String {
    format!("{}", (seconds * 1000.0).round().max(1.0))
}

/// The blackboard key of the `k`-th parameter of `s`: `{name}`.
pub(crate) fn key(s: &Skill, k: usize) -> String {
    format!("{{{}}}", s.params[k].name)
}

/// A relation as the skill file names it: `dx`, `contain`, `hasA`.
pub(crate) fn relation_name(r: Relation) -> String {
    match r {
        Relation::Allen(rel, axis) => format!("{}{}", rel.short(), axis.name()),
        Relation::Contain => "contain".into(),
        Relation::HasA => "hasA".into(),
    }
}

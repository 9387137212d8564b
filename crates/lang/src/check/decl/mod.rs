//! Resolving one declaration: its parameters, conditions, processor and children.
//!
//! Every problem becomes a diagnostic and resolution goes on, so that one run
//! reports everything; a broken part is left out of the resolved skill.

use crate::Code;
use std::collections::{HashMap, HashSet};

use super::program::*;
use crate::allen;
use crate::diag::{Diagnostic, Span};
use crate::params::{self, Bound, ParamShape};
use crate::sensed;
use crate::suggest::did_you_mean;
use crate::syntax::ast;
use crate::units::Dim;

pub(crate) use crate::vocab::builtins::{BUILTINS, CONDITIONS, PROCESSORS};

mod call;
mod condition;
mod config_motion;
mod processor;

/// What resolving a declaration needs to know about the others.
pub(super) struct Scope<'a> {
    pub ids: &'a HashMap<String, SkillId>,
    pub sigs: &'a [Signature],
    /// Declared, but did not parse: a use of one is not unknown.
    pub broken: &'a HashSet<String>,
}

/// What the uses of a skill need to know of it, so that its AST can be dropped once resolved.
pub(super) struct Signature {
    pub name_span: Span,
    pub params: Vec<SigParam>,
}

pub(super) struct SigParam {
    pub name: compact_str::CompactString,
    /// As [`type_of`] describes it.
    pub ty: String,
    pub span: Span,
}

pub(super) fn signature(d: &ast::Decl) -> Signature {
    Signature {
        name_span: d.name.span,
        params: d
            .params
            .iter()
            .map(|p| SigParam {
                name: p.name.text.clone(),
                ty: type_of_ast(&p.kind),
                span: p.name.span,
            })
            .collect(),
    }
}

pub(super) fn resolve(decl: &ast::Decl, scope: &Scope, diags: &mut Vec<Diagnostic>) -> Skill {
    let mut r = Resolver { decl, scope, diags };
    let params = r.params();
    let pre = decl
        .pre
        .iter()
        .filter_map(|c| r.condition(c, &params))
        .collect();
    let post = decl
        .post
        .iter()
        .filter_map(|c| r.condition(c, &params))
        .collect();
    let body = r.body(&params);
    Skill {
        name: decl.name.text.to_string(),
        ty: decl.ty.as_ref().map(|t| t.text.to_string()),
        span: decl.name.span,
        params,
        pre,
        post,
        body,
    }
}

pub(super) struct Resolver<'a, 'd> {
    pub(super) decl: &'a ast::Decl,
    pub(super) scope: &'a Scope<'a>,
    pub(super) diags: &'d mut Vec<Diagnostic>,
}

pub(super) fn literal(v: &ast::Value) -> Literal {
    match v {
        ast::Value::Quantity(q) => Literal::Number {
            value: q.value,
            dim: q.dim,
        },
        ast::Value::Vector { items, .. } => {
            let mut value = [0.0; 3];
            for (slot, q) in value.iter_mut().zip(items) {
                *slot = q.value;
            }
            Literal::Vector {
                value,
                dim: items.iter().find_map(|q| q.dim),
            }
        }
        ast::Value::Str(s) => Literal::Str(s.text.clone()),
        ast::Value::Bool { value, .. } => Literal::Bool(*value),
    }
}

pub(super) fn describe_literal(l: &Literal) -> String {
    match l {
        Literal::Number { dim: Some(d), .. } => d.describe(),
        Literal::Number { dim: None, .. } => "a number".into(),
        Literal::Vector { dim: Some(d), .. } => format!("a vector of {}", d.describe()),
        Literal::Vector { dim: None, .. } => "a vector".into(),
        Literal::Str(_) => "a string".into(),
        Literal::Bool(_) => "a boolean".into(),
    }
}

/// A vector's elements must share one dimension.
pub(super) fn vector_dims_agree(v: &ast::Value, diags: &mut Vec<Diagnostic>) -> bool {
    let ast::Value::Vector { items, .. } = v else {
        return true;
    };
    let mut first: Option<&ast::Quantity> = None;
    for q in items.iter().filter(|q| q.dim.is_some()) {
        match first {
            None => first = Some(q),
            Some(f) if f.dim != q.dim => {
                diags.push(
                    Diagnostic::error(
                        Code::MixedUnits,
                        "the elements of this vector have different dimensions",
                    )
                    .label(q.span, q.dim.map(Dim::describe).unwrap_or_default().clone())
                    .label(
                        f.span,
                        format!(
                            "but this is {}",
                            f.dim.map(Dim::describe).unwrap_or_default()
                        ),
                    )
                    .help("a vector's three elements are one kind of quantity"),
                );
                return false;
            }
            Some(_) => {}
        }
    }
    true
}

impl Resolver<'_, '_> {
    pub(super) fn err(&mut self, d: Diagnostic) {
        self.diags.push(d);
    }

    /// The loader reported each unit of `v` that is not one, not knowing where it
    /// stood: its help now offers the units of `dim`, what this place expects.
    pub(super) fn unit_typos(&mut self, v: &ast::Value, dim: Dim) {
        let quantities = match v {
            ast::Value::Quantity(q) => std::slice::from_ref(q),
            ast::Value::Vector { items, .. } => items.as_slice(),
            _ => return,
        };
        for word in quantities.iter().filter_map(|q| q.unknown_unit.as_ref()) {
            let at = |s: Span| (s.file, s.start, s.end);
            let reported = self.diags.iter_mut().find(|d| {
                d.code == Code::UnknownUnit
                    && d.primary().is_some_and(|l| at(l.span) == at(word.span))
            });
            if let Some(d) = reported {
                d.help = Some(crate::suggest::unit_help(&word.text, Some(dim)));
            }
        }
    }

    pub(super) fn params(&mut self) -> Vec<Param> {
        let mut out: Vec<Param> = Vec::new();
        for p in &self.decl.params {
            if let Some(first) = out.iter().find(|q| q.name == p.name.text) {
                let first = first.span;
                self.err(
                    Diagnostic::error(
                        Code::DuplicateParam,
                        format!("parameter `{}` is declared twice", p.name.text),
                    )
                    .label(p.name.span, "declared again here")
                    .label(first, "first declared here")
                    .help("give each parameter of a skill its own name"),
                );
                continue;
            }
            let kind = match &p.kind {
                ast::ParamKind::Object { ty, label } => ParamType::Object {
                    ty: ty.text.to_string(),
                    label: label.as_ref().map(|l| l.text.clone()),
                },
                ast::ParamKind::Value(v) => {
                    vector_dims_agree(v, self.diags);
                    ParamType::Value(literal(v))
                }
            };
            out.push(Param {
                name: p.name.text.to_string(),
                kind,
                span: p.name.span,
            });
        }
        out
    }

    /// The parameter named by `id`, reported when it is not one of this skill's.
    pub(super) fn param_ref(
        &mut self,
        id: &ast::Ident,
        params: &[Param],
        what: &str,
    ) -> Option<ParamIdx> {
        if let Some(i) = params.iter().position(|p| p.name == id.text) {
            return Some(i);
        }
        let names = params.iter().map(|p| p.name.as_str());
        let help = did_you_mean(&id.text, names).unwrap_or_else(|| {
            if params.is_empty() {
                format!(
                    "`{}` has no parameters; declare it: `params {{ {}: Type }}`",
                    self.decl.name.text, id.text
                )
            } else {
                format!(
                    "the parameters of `{}` are: {}",
                    self.decl.name.text,
                    params
                        .iter()
                        .map(|p| p.name.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            }
        });
        self.err(
            Diagnostic::error(
                Code::UnknownParam,
                format!(
                    "`{}` is not a parameter of `{}`",
                    id.text, self.decl.name.text
                ),
            )
            .label(id.span, format!("{what} names an undeclared parameter"))
            .help(help),
        );
        None
    }

    /// An object parameter for a condition: the paper allows conditions only over objects.
    pub(super) fn object_ref(&mut self, id: &ast::Ident, params: &[Param]) -> Option<ParamIdx> {
        let i = self.param_ref(id, params, "the condition")?;
        if let ParamType::Value(v) = &params[i].kind {
            let declared = params[i].span;
            self.err(
                Diagnostic::error(
                    Code::ConditionOnValue,
                    format!("conditions apply only to world objects, and `{}` is {}", id.text, describe_literal(v)),
                )
                .label(id.span, "not an object parameter")
                .label(declared, "declared as a value here")
                .help("declare it with an object type (`target: Cylinder`), or compare a property of an object"),
            );
            return None;
        }
        Some(i)
    }

    /// What the skill does: a compound's processor and children, or a primitive's built-in.
    pub(super) fn body(&mut self, params: &[Param]) -> SkillBody {
        match self.decl.kind {
            ast::DeclKind::Skill => self.compound(params),
            ast::DeclKind::Primitive => self.primitive(params),
        }
    }

    /// A compound skill: no `exec`, a processor (Serial unless given) and children.
    fn compound(&mut self, params: &[Param]) -> SkillBody {
        let d = self.decl;
        if let Some(exec) = &d.exec {
            self.err(
                Diagnostic::error(
                    Code::ExecInSkill,
                    format!("skill `{}` has an `exec`", d.name.text),
                )
                .label(exec.span, "only a primitive runs a built-in function")
                .label(d.keyword, "declared as a skill here")
                .help("declare it `primitive`, or list the built-in under `children { ... }`"),
            );
        }
        let processor = d
            .processor
            .as_ref()
            .and_then(|p| self.processor(p))
            .unwrap_or(Processor::Serial { memory: false });
        let children = match &d.children {
            Some(c) if !c.is_empty() => c.iter().filter_map(|c| self.child(c, params)).collect(),
            _ => {
                self.err(
                    Diagnostic::error(
                        Code::NoChildren,
                        format!("compound skill `{}` has no children", d.name.text),
                    )
                    .label(d.name.span, "a compound skill needs children to tick")
                    .help("add `children { ... }`, or declare it `primitive` with an `exec:`"),
                );
                Vec::new()
            }
        };
        SkillBody::Compound {
            processor,
            children,
        }
    }

    /// A primitive: a leaf, without processor or children, that runs its `exec`.
    fn primitive(&mut self, params: &[Param]) -> SkillBody {
        let d = self.decl;
        if let Some(p) = &d.processor {
            self.err(
                Diagnostic::error(
                    Code::PrimitiveField,
                    format!("primitive `{}` has a processor", d.name.text),
                )
                .label(p.span, "primitives are leaves: they have no processor")
                .help("remove it, or declare a `skill` with children"),
            );
        }
        if let Some(c) = d.children.as_ref().and_then(|c| c.first()) {
            self.err(
                Diagnostic::error(
                    Code::PrimitiveField,
                    format!("primitive `{}` has children", d.name.text),
                )
                .label(c.span, "primitives are leaves: they have no children")
                .help("declare a `skill` for a node with children"),
            );
        }
        let builtin = match &d.exec {
            Some(call) => self.builtin_call(call, params),
            None => {
                self.err(
                    Diagnostic::error(
                        Code::NoExec,
                        format!("primitive `{}` has no `exec`", d.name.text),
                    )
                    .label(d.name.span, "what should it run?")
                    .help("add `exec: ConfigMotion(...)`, `exec: MotionCtrl` or `exec: Wait(...)`"),
                );
                None
            }
        };
        // A broken exec still yields a primitive, so that its uses resolve.
        SkillBody::Primitive(builtin.unwrap_or(Builtin {
            kind: BuiltinKind::MotionCtrl,
            span: d.name.span,
        }))
    }
}

/// How a parameter's type reads in messages, and compares for bindings.
pub(super) fn type_of(kind: &ParamType) -> String {
    match kind {
        ParamType::Object { ty, .. } => format!("an object of type {ty}"),
        ParamType::Value(l) => describe_literal(l),
    }
}

pub(super) fn type_of_ast(kind: &ast::ParamKind) -> String {
    match kind {
        ast::ParamKind::Object { ty, .. } => format!("an object of type {}", ty.text),
        ast::ParamKind::Value(v) => describe_literal(&literal(v)),
    }
}

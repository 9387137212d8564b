//! Resolving one declaration: its parameters, conditions, processor and children.
//!
//! Every problem becomes a diagnostic and resolution goes on, so that one run
//! reports everything; a broken part is left out of the resolved skill.

use std::collections::HashMap;

use super::program::*;
use crate::suggest::did_you_mean;
use crate::allen;
use crate::diag::{Diagnostic, Span};
use crate::params::{self, Bound, ParamShape};
use crate::sensed;
use crate::syntax::ast;
use crate::units::Dim;

pub const BUILTINS: [&str; 3] = ["ConfigMotion", "MotionCtrl", "Wait"];
const CONDITIONS: [&str; 5] = [
    "isType",
    "isGrounded",
    "hasProperty",
    "property",
    "relation",
];
const PROCESSORS: [&str; 11] = [
    "Serial",
    "Serial*",
    "Selector",
    "Selector*",
    "ParallelFf",
    "ParallelFs",
    "Parallel",
    "NoFail",
    "RetryOnFail",
    "->",
    "?",
];

/// What resolving a declaration needs to know about the others.
pub struct Scope<'a> {
    pub ids: &'a HashMap<String, SkillId>,
    pub sigs: &'a [Signature],
}

/// What the uses of a skill need to know of it, so that its AST can be dropped once resolved.
pub struct Signature {
    pub name_span: Span,
    pub params: Vec<SigParam>,
}

pub struct SigParam {
    pub name: compact_str::CompactString,
    /// As [`type_of`] describes it.
    pub ty: String,
    pub span: Span,
}

pub fn signature(d: &ast::Decl) -> Signature {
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

pub fn resolve(decl: &ast::Decl, scope: &Scope, diags: &mut Vec<Diagnostic>) -> Skill {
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

struct Resolver<'a, 'd> {
    decl: &'a ast::Decl,
    scope: &'a Scope<'a>,
    diags: &'d mut Vec<Diagnostic>,
}

fn literal(v: &ast::Value) -> Literal {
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

fn describe_literal(l: &Literal) -> String {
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
fn vector_dims_agree(v: &ast::Value, diags: &mut Vec<Diagnostic>) -> bool {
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
                        "mixed-units",
                        "the elements of this vector have different dimensions",
                    )
                    .label(
                        q.span,
                        q.dim.map(|d| d.describe()).unwrap_or_default().to_string(),
                    )
                    .label(
                        f.span,
                        format!(
                            "but this is {}",
                            f.dim.map(|d| d.describe()).unwrap_or_default()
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
    fn err(&mut self, d: Diagnostic) {
        self.diags.push(d);
    }

    fn params(&mut self) -> Vec<Param> {
        let mut out: Vec<Param> = Vec::new();
        for p in &self.decl.params {
            if let Some(first) = out.iter().find(|q| q.name == p.name.text) {
                let first = first.span;
                self.err(
                    Diagnostic::error(
                        "duplicate-param",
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
    fn param_ref(&mut self, id: &ast::Ident, params: &[Param], what: &str) -> Option<ParamIdx> {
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
                "unknown-param",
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
    fn object_ref(&mut self, id: &ast::Ident, params: &[Param]) -> Option<ParamIdx> {
        let i = self.param_ref(id, params, "the condition")?;
        if let ParamType::Value(v) = &params[i].kind {
            let declared = params[i].span;
            self.err(
                Diagnostic::error(
                    "condition-on-value",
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

    fn condition(&mut self, c: &ast::Condition, params: &[Param]) -> Option<Condition> {
        let name = c.name.text.as_str();
        let (form, arity) = match name {
            "isType" => ("isType(object, Type)", 2),
            "isGrounded" => ("isGrounded(object)", 1),
            "hasProperty" => ("hasProperty(object, Property)", 2),
            "property" => ("property(> object[Property] value)", 3),
            "relation" => ("relation(dst, relation, src)", 3),
            _ => {
                self.err(
                    Diagnostic::error("unknown-condition", format!("unknown condition `{name}`"))
                        .label(c.name.span, "not a condition")
                        .help(did_you_mean(name, CONDITIONS).unwrap_or_else(|| {
                            "the conditions are isType, isGrounded, hasProperty, property and relation".into()
                        })),
                );
                return None;
            }
        };
        if c.args.len() != arity {
            self.err(
                Diagnostic::error(
                    "arity",
                    format!(
                        "`{name}` takes {arity} argument{}, found {}",
                        if arity == 1 { "" } else { "s" },
                        c.args.len()
                    ),
                )
                .label(c.span, format!("expected `{form}`"))
                .help(format!("write it as `{form}`")),
            );
            return None;
        }
        let bad_arg = |this: &mut Self, arg: &ast::CondArg, expected: &str| {
            this.err(
                Diagnostic::error("condition-arg", format!("`{name}` expects {expected} here"))
                    .label(arg.span(), format!("expected {expected}"))
                    .help(format!("write it as `{form}`")),
            );
        };
        let a = &c.args;
        let kind = match name {
            "isGrounded" => {
                let ast::CondArg::Name(x) = &a[0] else {
                    bad_arg(self, &a[0], "an object parameter");
                    return None;
                };
                CondKind::IsGrounded {
                    x: self.object_ref(x, params)?,
                }
            }
            "isType" | "hasProperty" => {
                let ast::CondArg::Name(x) = &a[0] else {
                    bad_arg(self, &a[0], "an object parameter");
                    return None;
                };
                let ast::CondArg::Name(what) = &a[1] else {
                    bad_arg(
                        self,
                        &a[1],
                        if name == "isType" {
                            "a type name"
                        } else {
                            "a property name"
                        },
                    );
                    return None;
                };
                let x = self.object_ref(x, params)?;
                if name == "isType" {
                    CondKind::IsType {
                        x,
                        ty: what.text.to_string(),
                    }
                } else {
                    CondKind::HasProperty {
                        x,
                        property: what.text.to_string(),
                    }
                }
            }
            "property" => {
                let ast::CondArg::Comparator { op, .. } = &a[0] else {
                    bad_arg(
                        self,
                        &a[0],
                        "a comparison operator first (`=`, `!=`, `<`, `<=`, `>`, `>=`)",
                    );
                    return None;
                };
                let ast::CondArg::Access {
                    object, property, ..
                } = &a[1]
                else {
                    bad_arg(self, &a[1], "`object[Property]`");
                    return None;
                };
                let ast::CondArg::Value(v) = &a[2] else {
                    bad_arg(self, &a[2], "a value");
                    return None;
                };
                let x = self.object_ref(object, params);
                let value = literal(v);
                if let (Some(known), Some(given)) = (sensed::dimension(&property.text), value.dim())
                    && known != given
                {
                    self.err(
                        Diagnostic::error(
                            "dimension",
                            format!(
                                "`{}` is {}, compared here with {}",
                                property.text,
                                known.describe(),
                                given.describe()
                            ),
                        )
                        .label(v.span(), format!("expected {}", known.describe()))
                        .help(format!("write the value in {known}")),
                    );
                    return None;
                }
                CondKind::Property {
                    op: Cmp::parse(op).expect("the grammar only yields known operators"),
                    x: x?,
                    property: property.text.to_string(),
                    value,
                }
            }
            "relation" => {
                let (ast::CondArg::Name(dst), ast::CondArg::Name(rel), ast::CondArg::Name(src)) =
                    (&a[0], &a[1], &a[2])
                else {
                    let wrong = a
                        .iter()
                        .find(|x| !matches!(x, ast::CondArg::Name(_)))
                        .unwrap_or(&a[0]);
                    bad_arg(self, wrong, "a name");
                    return None;
                };
                let relation = match rel.text.as_str() {
                    "contain" => Some(Relation::Contain),
                    "hasA" => Some(Relation::HasA),
                    r => allen::parse(r).map(|(r, k)| Relation::Allen(r, k)),
                };
                let (dst, src) = (self.object_ref(dst, params), self.object_ref(src, params));
                let Some(relation) = relation else {
                    let names: Vec<String> = allen::names()
                        .chain(["contain".into(), "hasA".into()])
                        .collect();
                    self.err(
                        Diagnostic::error("unknown-relation", format!("unknown relation `{}`", rel.text))
                            .label(rel.span, "not a relation")
                            .help(did_you_mean(&rel.text, names.iter().map(|s| s.as_str())).unwrap_or_else(|| {
                                "a relation is `contain`, `hasA`, or an Allen relation \
                                 (p pi m mi o oi s si d di f fi eq) followed by an axis (x, y, z), e.g. `dy`"
                                    .into()
                            })),
                    );
                    return None;
                };
                CondKind::Relation {
                    dst: dst?,
                    relation,
                    src: src?,
                }
            }
            _ => unreachable!("condition names were matched above"),
        };
        Some(Condition {
            kind,
            negated: c.negations % 2 == 1,
            span: c.span,
        })
    }

    fn body(&mut self, params: &[Param]) -> SkillBody {
        let d = self.decl;
        match d.kind {
            ast::DeclKind::Skill => {
                if let Some(exec) = &d.exec {
                    self.err(
                        Diagnostic::error(
                            "exec-in-skill",
                            format!("skill `{}` has an `exec`", d.name.text),
                        )
                        .label(exec.span, "only a primitive runs a built-in function")
                        .label(d.keyword, "declared as a skill here")
                        .help(
                            "declare it `primitive`, or list the built-in under `children { ... }`",
                        ),
                    );
                }
                let processor = d
                    .processor
                    .as_ref()
                    .and_then(|p| self.processor(p))
                    .unwrap_or(Processor::Serial { memory: false });
                let children = match &d.children {
                    Some(c) if !c.is_empty() => {
                        c.iter().filter_map(|c| self.child(c, params)).collect()
                    }
                    other => {
                        let at = other.as_ref().map(|_| d.name.span).unwrap_or(d.name.span);
                        self.err(
                            Diagnostic::error(
                                "no-children",
                                format!("compound skill `{}` has no children", d.name.text),
                            )
                            .label(at, "a compound skill needs children to tick")
                            .help(
                                "add `children { ... }`, or declare it `primitive` with an `exec:`",
                            ),
                        );
                        Vec::new()
                    }
                };
                SkillBody::Compound {
                    processor,
                    children,
                }
            }
            ast::DeclKind::Primitive => {
                if let Some(p) = &d.processor {
                    self.err(
                        Diagnostic::error(
                            "primitive-field",
                            format!("primitive `{}` has a processor", d.name.text),
                        )
                        .label(p.span, "primitives are leaves: they have no processor")
                        .help("remove it, or declare a `skill` with children"),
                    );
                }
                if let Some(c) = d.children.as_ref().and_then(|c| c.first()) {
                    self.err(
                        Diagnostic::error(
                            "primitive-field",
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
                            Diagnostic::error("no-exec", format!("primitive `{}` has no `exec`", d.name.text))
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
    }

    fn processor(&mut self, p: &ast::ProcExpr) -> Option<Processor> {
        let name = p.name.text.as_str();
        let args = p.args.as_deref();
        let simple = |proc: Processor, this: &mut Self| {
            if let Some(a) = args {
                this.err(
                    Diagnostic::error("arity", format!("`{name}` takes no arguments"))
                        .label(p.span, "arguments given here")
                        .help(format!("write `processor: {name}`")),
                );
                if !a.is_empty() {
                    return None;
                }
            }
            Some(proc)
        };
        match name {
            "Serial" | "->" => simple(Processor::Serial { memory: false }, self),
            "Serial*" | "->*" => simple(Processor::Serial { memory: true }, self),
            "Selector" | "?" => simple(Processor::Selector { memory: false }, self),
            "Selector*" | "?*" => simple(Processor::Selector { memory: true }, self),
            "ParallelFf" => simple(Processor::ParallelFf, self),
            "ParallelFs" => simple(Processor::ParallelFs, self),
            "Parallel" => simple(Processor::Parallel, self),
            "NoFail" | "RetryOnFail" => {
                let form = if name == "NoFail" {
                    "NoFail(Serial)"
                } else {
                    "RetryOnFail(Serial, 3)"
                };
                let want = if name == "NoFail" { 1 } else { 2 };
                let a = args.unwrap_or(&[]);
                if a.len() != want {
                    self.err(
                        Diagnostic::error(
                            "arity",
                            format!(
                                "`{name}` takes {want} argument{}, found {}",
                                if want == 1 { "" } else { "s" },
                                a.len()
                            ),
                        )
                        .label(p.span, format!("expected `{form}`"))
                        .help(format!(
                            "`{name}` decorates a processor: `processor: {form}`"
                        )),
                    );
                    return None;
                }
                let inner = match &a[0] {
                    ast::ProcArg::Proc(inner) => self.processor(inner)?,
                    ast::ProcArg::Number { span, .. } => {
                        self.err(
                            Diagnostic::error(
                                "processor-arg",
                                format!("`{name}` decorates a processor, not a number"),
                            )
                            .label(*span, "expected a processor")
                            .help(format!("write `processor: {form}`")),
                        );
                        return None;
                    }
                };
                if name == "NoFail" {
                    return Some(Processor::NoFail(Box::new(inner)));
                }
                match &a[1] {
                    ast::ProcArg::Number { value, .. }
                        if *value >= 1.0 && value.fract() == 0.0 && *value <= u32::MAX as f64 =>
                    {
                        Some(Processor::RetryOnFail(Box::new(inner), *value as u32))
                    }
                    other => {
                        let span = match other {
                            ast::ProcArg::Number { span, .. } => *span,
                            ast::ProcArg::Proc(e) => e.span,
                        };
                        self.err(
                            Diagnostic::error(
                                "retry-count",
                                "the number of tries must be a whole number of at least 1",
                            )
                            .label(span, "not a count of tries")
                            .help("write `RetryOnFail(Serial, 3)` to try up to 3 times"),
                        );
                        None
                    }
                }
            }
            _ => {
                let hint = match name {
                    "Sequence" | "ReactiveSequence" => {
                        Some("did you mean `Serial`? (ebt uses the paper's names)".to_string())
                    }
                    "SequenceWithMemory" | "SequenceStar" | "SerialStar" => {
                        Some("did you mean `Serial*`?".to_string())
                    }
                    "Fallback" | "ReactiveFallback" => {
                        Some("did you mean `Selector`? (ebt uses the paper's names)".to_string())
                    }
                    "SelectorStar" => Some("did you mean `Selector*`?".to_string()),
                    _ => did_you_mean(name, PROCESSORS),
                };
                self.err(
                    Diagnostic::error("unknown-processor", format!("unknown processor `{name}`"))
                        .label(p.name.span, "not a processor")
                        .help(hint.unwrap_or_else(|| {
                            "the processors are Serial, Serial*, Selector, Selector*, ParallelFf, ParallelFs, \
                             Parallel, NoFail(p) and RetryOnFail(p, n)"
                                .into()
                        })),
                );
                None
            }
        }
    }

    fn child(&mut self, call: &ast::Call, params: &[Param]) -> Option<Child> {
        let name = call.name.text.as_str();
        if BUILTINS.contains(&name) {
            return self.builtin_call(call, params).map(Child::Builtin);
        }
        let Some(&id) = self.scope.ids.get(name) else {
            let names = self.scope.ids.keys().map(|k| k.as_str()).chain(BUILTINS);
            self.err(
                Diagnostic::error("unknown-child", format!("no skill or primitive is called `{name}`"))
                    .label(call.name.span, "unknown child")
                    .help(did_you_mean(name, names).unwrap_or_else(|| {
                        format!("declare `skill {name} {{ ... }}`, `use` the file that has it, or use a built-in: ConfigMotion, MotionCtrl, Wait")
                    })),
            );
            return None;
        };
        let target = &self.scope.sigs[id.0 as usize];
        let mut bindings = Vec::new();
        for arg in &call.args {
            let Some(pname) = &arg.name else {
                self.err(
                    Diagnostic::error(
                        "positional-binding",
                        format!("arguments to skill `{name}` must be named"),
                    )
                    .label(arg.span, "which parameter does this set?")
                    .help(format!("write `{name}(param: value)`")),
                );
                continue;
            };
            let Some(pi) = target.params.iter().position(|p| p.name == pname.text) else {
                let names = target.params.iter().map(|p| p.name.as_str());
                self.err(
                    Diagnostic::error(
                        "unknown-param",
                        format!("`{}` is not a parameter of `{name}`", pname.text),
                    )
                    .label(pname.span, "unknown parameter")
                    .label(target.name_span, format!("`{name}` is declared here"))
                    .help(did_you_mean(&pname.text, names).unwrap_or_else(|| {
                        format!(
                            "the parameters of `{name}` are: {}",
                            target
                                .params
                                .iter()
                                .map(|p| p.name.as_str())
                                .collect::<Vec<_>>()
                                .join(", ")
                        )
                    })),
                );
                continue;
            };
            let want = &target.params[pi];
            let value = match &arg.value {
                ast::ArgValue::Name(key) => {
                    let Some(k) = self.param_ref(key, params, "the binding") else {
                        continue;
                    };
                    let (have, want_t) = (type_of(&params[k].kind), want.ty.clone());
                    if have != want_t {
                        self.err(
                            Diagnostic::error(
                                "binding-type",
                                format!(
                                    "`{}` is {have}, but `{name}`'s `{}` is {want_t}",
                                    key.text, pname.text
                                ),
                            )
                            .label(key.span, have.to_string())
                            .label(want.span, format!("declared as {want_t} here"))
                            .help("bind a parameter of the same type"),
                        );
                        continue;
                    }
                    Operand::Param(k)
                }
                ast::ArgValue::Value(v) => {
                    let lit = literal(v);
                    let want_t = want.ty.clone();
                    let have = type_of(&ParamType::Value(lit.clone()));
                    if have != want_t {
                        self.err(
                            Diagnostic::error("binding-type", format!("`{name}`'s `{}` is {want_t}, given {have}", pname.text))
                                .label(v.span(), have.to_string())
                                .label(want.span, format!("declared as {want_t} here"))
                                .help("object parameters ground in the world and take no literal; give a value of the declared kind"),
                        );
                        continue;
                    }
                    Operand::Literal(lit)
                }
            };
            bindings.push(Binding { param: pi, value });
        }
        Some(Child::Skill {
            id,
            bindings,
            span: call.span,
        })
    }

    fn builtin_call(&mut self, call: &ast::Call, params: &[Param]) -> Option<Builtin> {
        let kind = match call.name.text.as_str() {
            "ConfigMotion" => BuiltinKind::ConfigMotion(self.config_motion(call, params)),
            "MotionCtrl" => {
                if let Some(a) = call.args.first() {
                    self.err(
                        Diagnostic::error("arity", "`MotionCtrl` takes no arguments")
                            .label(a.span, "unexpected argument")
                            .help("MotionCtrl runs the motion generator with the superposed configuration; configure it with ConfigMotion"),
                    );
                }
                BuiltinKind::MotionCtrl
            }
            "Wait" => BuiltinKind::Wait(self.wait(call, params)?),
            other => {
                self.err(
                    Diagnostic::error(
                        "exec-not-builtin",
                        format!("`{other}` is not a built-in primitive"),
                    )
                    .label(call.name.span, "exec runs a built-in function")
                    .help(did_you_mean(other, BUILTINS).unwrap_or_else(|| {
                        "the built-ins are ConfigMotion, MotionCtrl and Wait".into()
                    })),
                );
                return None;
            }
        };
        Some(Builtin {
            kind,
            span: call.span,
        })
    }

    fn wait(&mut self, call: &ast::Call, params: &[Param]) -> Option<Operand> {
        let [arg] = call.args.as_slice() else {
            self.err(
                Diagnostic::error(
                    "arity",
                    format!("`Wait` takes 1 argument, found {}", call.args.len()),
                )
                .label(call.span, "expected `Wait(duration)`")
                .help("write `Wait(5 s)`"),
            );
            return None;
        };
        if let Some(n) = &arg.name
            && n.text != "duration"
        {
            self.err(
                Diagnostic::error(
                    "unknown-arg",
                    format!("`Wait` has no argument `{}`", n.text),
                )
                .label(n.span, "unknown argument")
                .help("`Wait` takes one duration: `Wait(5 s)` or `Wait(duration: 5 s)`"),
            );
            return None;
        }
        let value = self.operand(&arg.value, params, Dim::TIME, false)?;
        if let Operand::Literal(Literal::Number { value, .. }) = value
            && value < 0.0
        {
            self.err(
                Diagnostic::error("impossible-value", "a negative duration")
                    .label(arg.value.span(), "must be at least 0 s")
                    .help("Wait waits on simulated time; give how long, e.g. `5 s`"),
            );
            return None;
        }
        Some(value)
    }

    /// A scalar operand of a known dimension: a literal or a value parameter.
    fn operand(
        &mut self,
        v: &ast::ArgValue,
        params: &[Param],
        dim: Dim,
        vector_ok: bool,
    ) -> Option<Operand> {
        match v {
            ast::ArgValue::Value(val) => {
                let lit = literal(val);
                let ok_shape = match &lit {
                    Literal::Number { .. } => true,
                    Literal::Vector { .. } => vector_ok,
                    _ => false,
                };
                if !ok_shape {
                    self.err(
                        Diagnostic::error(
                            "value-kind",
                            format!(
                                "expected {}, found {}",
                                dim.describe(),
                                describe_literal(&lit)
                            ),
                        )
                        .label(val.span(), format!("expected {}", dim.describe()))
                        .help(format!("write a number in {dim}")),
                    );
                    return None;
                }
                if !vector_dims_agree(val, self.diags) {
                    return None;
                }
                if let Some(given) = lit.dim()
                    && given != dim
                {
                    self.err(
                        Diagnostic::error(
                            "dimension",
                            format!("expected {}, found {}", dim.describe(), given.describe()),
                        )
                        .label(val.span(), format!("this is {}", given.describe()))
                        .help(format!("write it in {dim}")),
                    );
                    return None;
                }
                Some(Operand::Literal(lit))
            }
            ast::ArgValue::Name(id) => {
                let i = self.param_ref(id, params, "the argument")?;
                match &params[i].kind {
                    ParamType::Value(lit @ (Literal::Number { .. } | Literal::Vector { .. })) => {
                        let is_vec = matches!(lit, Literal::Vector { .. });
                        if (is_vec && !vector_ok) || lit.dim().is_some_and(|d| d != dim) {
                            let declared = params[i].span;
                            self.err(
                                Diagnostic::error(
                                    "dimension",
                                    format!(
                                        "expected {}, but `{}` is {}",
                                        dim.describe(),
                                        id.text,
                                        describe_literal(lit)
                                    ),
                                )
                                .label(id.span, format!("expected {}", dim.describe()))
                                .label(declared, "declared here")
                                .help("pass a parameter of the expected dimension"),
                            );
                            return None;
                        }
                        Some(Operand::Param(i))
                    }
                    other => {
                        let what = match other {
                            ParamType::Object { ty, .. } => format!("an object of type {ty}"),
                            ParamType::Value(l) => describe_literal(l),
                        };
                        self.err(
                            Diagnostic::error(
                                "value-kind",
                                format!("expected {}, but `{}` is {what}", dim.describe(), id.text),
                            )
                            .label(id.span, format!("expected {}", dim.describe()))
                            .help("only `x_g` and `q_g` take an object (its position or attitude)"),
                        );
                        None
                    }
                }
            }
        }
    }

    fn config_motion(&mut self, call: &ast::Call, params: &[Param]) -> Vec<Setting> {
        let mut out: Vec<Setting> = Vec::new();
        for arg in &call.args {
            let Some(name) = &arg.name else {
                self.err(
                    Diagnostic::error("positional-config", "ConfigMotion takes named parameters")
                        .label(arg.span, "which parameter does this set?")
                        .help(
                            "name the Table I parameter: `ConfigMotion(k.z: 0 N/m, c_F.z: -80 N)`",
                        ),
                );
                continue;
            };
            let (base, axis_text) = match name.text.split_once('.') {
                Some((b, a)) => (b, Some(a)),
                None => (name.text.as_str(), None),
            };
            let Some(info) = params::by_name(base) else {
                let base_span = Span {
                    end: name.span.start + base.len() as u32,
                    ..name.span
                };
                self.err(
                    Diagnostic::error(
                        "unknown-config",
                        format!("ConfigMotion has no parameter `{base}`"),
                    )
                    .label(base_span, "not a motion generator parameter")
                    .help(
                        did_you_mean(base, params::TABLE.iter().map(|i| i.name)).unwrap_or_else(
                            || {
                                format!(
                                    "the parameters (Table I) are: {}",
                                    params::TABLE
                                        .iter()
                                        .map(|i| i.name)
                                        .collect::<Vec<_>>()
                                        .join(", ")
                                )
                            },
                        ),
                    ),
                );
                continue;
            };
            let axis = match axis_text {
                None => None,
                Some(a) => {
                    if info.shape != ParamShape::PerAxis {
                        self.err(
                            Diagnostic::error("no-axes", format!("`{base}` has no axes"))
                                .label(name.span, "set per axis")
                                .help(format!("set `{base}` as a whole: `{base}: ...`")),
                        );
                        continue;
                    }
                    match params::axis_index(a) {
                        Some(i) => Some(i),
                        None => {
                            self.err(
                                Diagnostic::error("unknown-axis", format!("unknown axis `{a}`"))
                                    .label(name.span, "not an axis")
                                    .help(format!("the axes are x, y, z (or 1, 2, 3): `{base}.z`")),
                            );
                            continue;
                        }
                    }
                }
            };
            let Some(value) = self.setting_value(info, axis, &arg.value, params) else {
                continue;
            };
            let clash = out.iter().find(|s| {
                s.param == info.param && (s.axis.is_none() || axis.is_none() || s.axis == axis)
            });
            if let Some(first) = clash {
                let first = first.span;
                self.err(
                    Diagnostic::error("set-twice", format!("`{base}` is set twice in one ConfigMotion"))
                        .label(arg.span, "set again here")
                        .label(first, "first set here")
                        .help("keep one; to combine motions, put them in separate ConfigMotion children of a Parallel"),
                );
                continue;
            }
            out.push(Setting {
                param: info.param,
                axis,
                value,
                span: arg.span,
            });
        }
        out
    }

    fn setting_value(
        &mut self,
        info: &params::ParamInfo,
        axis: Option<u8>,
        v: &ast::ArgValue,
        params: &[Param],
    ) -> Option<Operand> {
        if info.shape == ParamShape::Flag {
            return match v {
                ast::ArgValue::Value(ast::Value::Bool { value, .. }) => {
                    Some(Operand::Literal(Literal::Bool(*value)))
                }
                _ => {
                    self.err(
                        Diagnostic::error(
                            "value-kind",
                            format!("`{}` is `true` or `false`", info.name),
                        )
                        .label(v.span(), "expected a boolean")
                        .help(format!("write `{}: true`", info.name)),
                    );
                    None
                }
            };
        }
        // An object gives its position (x_g) or attitude (q_g).
        if let ast::ArgValue::Name(id) = v
            && let Some(i) = params.iter().position(|p| p.name == id.text)
            && let ParamType::Object { .. } = params[i].kind
        {
            if info.from_object && axis.is_none() {
                return Some(Operand::Param(i));
            }
            self.err(
                        Diagnostic::error("value-kind", format!("`{}` takes {}, not an object", info.name, info.dim.describe()))
                            .label(id.span, "an object parameter")
                            .help("only `x_g` and `q_g` (whole, not per axis) take an object: its position or attitude"),
                    );
            return None;
        }
        let vector_ok = axis.is_none() && info.shape != ParamShape::Scalar;
        let value = self.operand(v, params, info.dim, vector_ok)?;
        if info.shape == ParamShape::Attitude
            && let Operand::Literal(Literal::Number { .. }) = value
        {
            self.err(
                Diagnostic::error(
                    "value-kind",
                    format!("`{}` is an attitude: roll, pitch and yaw", info.name),
                )
                .label(v.span(), "expected a 3-vector of angles")
                .help(format!("write `{}: [0, 0, 90] deg`", info.name)),
            );
            return None;
        }
        if let Operand::Literal(lit) = &value {
            let values: Vec<f64> = match lit {
                Literal::Number { value, .. } => vec![*value],
                Literal::Vector { value, .. } => value.to_vec(),
                _ => vec![],
            };
            let bad = match info.bound {
                Bound::Any => None,
                Bound::NonNegative => values
                    .iter()
                    .any(|x| *x < 0.0)
                    .then_some("must not be negative"),
                Bound::Positive => values
                    .iter()
                    .any(|x| *x <= 0.0)
                    .then_some("must be greater than zero"),
            };
            if let Some(why) = bad {
                self.err(
                    Diagnostic::error(
                        "impossible-value",
                        format!("{} `{}` {why}", info.meaning, info.name),
                    )
                    .label(v.span(), why)
                    .help(match info.bound {
                        Bound::Positive => format!(
                            "a limit of zero would stop the robot; give {} above zero",
                            info.dim.describe()
                        ),
                        _ => format!("give a value of at least 0 {}", info.dim),
                    }),
                );
                return None;
            }
        }
        Some(value)
    }
}

/// How a parameter's type reads in messages, and compares for bindings.
pub fn type_of(kind: &ParamType) -> String {
    match kind {
        ParamType::Object { ty, .. } => format!("an object of type {ty}"),
        ParamType::Value(l) => describe_literal(l),
    }
}

fn type_of_ast(kind: &ast::ParamKind) -> String {
    match kind {
        ast::ParamKind::Object { ty, .. } => format!("an object of type {}", ty.text),
        ast::ParamKind::Value(v) => describe_literal(&literal(v)),
    }
}

//! Pre- and post-conditions: `isType`, `isGrounded`, properties, Allen relations and the scene graph.

use super::*;

/// The conditions the language knows, by name.
#[derive(Clone, Copy)]
enum CondName {
    IsType,
    IsGrounded,
    HasProperty,
    Property,
    Relation,
}

impl CondName {
    /// The condition called `name`, if any.
    fn parse(name: &str) -> Option<CondName> {
        Some(match name {
            "isType" => CondName::IsType,
            "isGrounded" => CondName::IsGrounded,
            "hasProperty" => CondName::HasProperty,
            "property" => CondName::Property,
            "relation" => CondName::Relation,
            _ => return None,
        })
    }

    /// How the condition is written, for messages.
    fn form(self) -> &'static str {
        match self {
            CondName::IsType => "isType(object, Type)",
            CondName::IsGrounded => "isGrounded(object)",
            CondName::HasProperty => "hasProperty(object, Property)",
            CondName::Property => "property(> object[Property] value)",
            CondName::Relation => "relation(dst, relation, src)",
        }
    }

    /// How many arguments it takes.
    fn arity(self) -> usize {
        match self {
            CondName::IsGrounded => 1,
            CondName::IsType | CondName::HasProperty => 2,
            CondName::Property | CondName::Relation => 3,
        }
    }
}

/// A condition of a known name and the right number of arguments, being resolved.
struct Cond<'c> {
    name: &'c str,
    form: &'static str,
    args: &'c [ast::CondArg],
}

impl Resolver<'_, '_> {
    /// A pre- or post-condition, checked against its form and this skill's parameters.
    pub(super) fn condition(&mut self, c: &ast::Condition, params: &[Param]) -> Option<Condition> {
        let which = self.condition_name(&c.name)?;
        let cond = Cond {
            name: c.name.text.as_str(),
            form: which.form(),
            args: &c.args,
        };
        if c.args.len() != which.arity() {
            self.condition_arity(&cond, which.arity(), c.span);
            return None;
        }
        let kind = match which {
            CondName::IsGrounded => self.is_grounded(&cond, params)?,
            CondName::IsType | CondName::HasProperty => self.type_or_property(&cond, params)?,
            CondName::Property => self.property_condition(&cond, params)?,
            CondName::Relation => self.relation_condition(&cond, params)?,
        };
        Some(Condition {
            kind,
            negated: c.negations % 2 == 1,
            span: c.span,
        })
    }

    /// Which condition `name` names, reported when it is none.
    fn condition_name(&mut self, name: &ast::Ident) -> Option<CondName> {
        let which = CondName::parse(&name.text);
        if which.is_none() {
            let text = name.text.as_str();
            self.err(
                Diagnostic::error(
                    Code::UnknownCondition,
                    format!("unknown condition `{text}`"),
                )
                .label(name.span, "not a condition")
                .help(did_you_mean(text, CONDITIONS).unwrap_or_else(|| {
                    "the conditions are isType, isGrounded, hasProperty, property and relation"
                        .into()
                })),
            );
        }
        which
    }

    /// A condition given the wrong number of arguments.
    fn condition_arity(&mut self, cond: &Cond, arity: usize, span: Span) {
        let name = cond.name;
        self.err(
            Diagnostic::error(
                Code::Arity,
                format!(
                    "`{name}` takes {arity} argument{}, found {}",
                    if arity == 1 { "" } else { "s" },
                    cond.args.len()
                ),
            )
            .label(span, format!("expected `{}`", cond.form))
            .help(format!("write it as `{}`", cond.form)),
        );
    }

    /// An argument of the wrong kind: the condition is dropped.
    fn bad_condition_arg(&mut self, cond: &Cond, arg: &ast::CondArg, expected: &str) {
        self.err(
            Diagnostic::error(
                Code::ConditionArg,
                format!("`{}` expects {expected} here", cond.name),
            )
            .label(arg.span(), format!("expected {expected}"))
            .help(format!("write it as `{}`", cond.form)),
        );
    }

    /// The object argument at `i`, by name.
    fn object_arg<'c>(&mut self, cond: &Cond<'c>, i: usize) -> Option<&'c ast::Ident> {
        let ast::CondArg::Name(x) = &cond.args[i] else {
            self.bad_condition_arg(cond, &cond.args[i], "an object parameter");
            return None;
        };
        Some(x)
    }

    /// `isGrounded(object)`.
    fn is_grounded(&mut self, cond: &Cond, params: &[Param]) -> Option<CondKind> {
        let x = self.object_arg(cond, 0)?;
        Some(CondKind::IsGrounded {
            x: self.object_ref(x, params)?,
        })
    }

    /// `isType(object, Type)` and `hasProperty(object, Property)`: an object and a name.
    fn type_or_property(&mut self, cond: &Cond, params: &[Param]) -> Option<CondKind> {
        let is_type = cond.name == "isType";
        let x = self.object_arg(cond, 0)?;
        let ast::CondArg::Name(what) = &cond.args[1] else {
            let expected = if is_type {
                "a type name"
            } else {
                "a property name"
            };
            self.bad_condition_arg(cond, &cond.args[1], expected);
            return None;
        };
        let x = self.object_ref(x, params)?;
        Some(if is_type {
            CondKind::IsType {
                x,
                ty: what.text.to_string(),
            }
        } else {
            CondKind::HasProperty {
                x,
                property: what.text.to_string(),
            }
        })
    }

    /// `property(op object[Property] value)`: the property is warned of when no runtime
    /// senses it, and the value must have the dimension of a sensed one.
    fn property_condition(&mut self, cond: &Cond, params: &[Param]) -> Option<CondKind> {
        let a = cond.args;
        let ast::CondArg::Comparator { op, .. } = &a[0] else {
            let expected = "a comparison operator first (`=`, `!=`, `<`, `<=`, `>`, `>=`)";
            self.bad_condition_arg(cond, &a[0], expected);
            return None;
        };
        let ast::CondArg::Access {
            object, property, ..
        } = &a[1]
        else {
            self.bad_condition_arg(cond, &a[1], "`object[Property]`");
            return None;
        };
        let ast::CondArg::Value(v) = &a[2] else {
            self.bad_condition_arg(cond, &a[2], "a value");
            return None;
        };
        let x = self.object_ref(object, params);
        let value = literal(v);
        self.sensed_property(property);
        if !self.sensed_dimension(property, v, &value) {
            return None;
        }
        Some(CondKind::Property {
            op: Cmp::parse(op).expect("the grammar only yields known operators"),
            x: x?,
            property: property.text.to_string(),
            value,
        })
    }

    /// Warns of a property no runtime senses: the world may still declare it.
    fn sensed_property(&mut self, property: &ast::Ident) {
        if sensed::parse(&property.text).is_some() {
            return;
        }
        let names = sensed::SENSED.iter().map(|s| s.1);
        self.err(
            Diagnostic::warning(
                Code::UnknownProperty,
                format!("no runtime senses `{}`", property.text),
            )
            .label(property.span, "not a sensed property")
            .help(match did_you_mean(&property.text, names) {
                Some(near) => near,
                None => format!(
                    "the sensed properties are {}; any other must be declared under the object's `properties:` in the world (check with `--world`)",
                    sensed::SENSED.iter().map(|s| s.1).collect::<Vec<_>>().join(", ")
                ),
            }),
        );
    }

    /// A sensed property is compared with a value of its own dimension (or a bare number).
    fn sensed_dimension(&mut self, property: &ast::Ident, v: &ast::Value, value: &Literal) -> bool {
        if let Some(known) = sensed::dimension(&property.text) {
            self.unit_typos(v, known);
        }
        let (Some(known), Some(given)) = (sensed::dimension(&property.text), value.dim()) else {
            return true;
        };
        if known == given {
            return true;
        }
        self.err(
            Diagnostic::error(
                Code::Dimension,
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
        false
    }

    /// `relation(dst, relation, src)`: two objects and a scene-graph or Allen relation.
    fn relation_condition(&mut self, cond: &Cond, params: &[Param]) -> Option<CondKind> {
        let a = cond.args;
        let (ast::CondArg::Name(dst), ast::CondArg::Name(rel), ast::CondArg::Name(src)) =
            (&a[0], &a[1], &a[2])
        else {
            let wrong = a
                .iter()
                .find(|x| !matches!(x, ast::CondArg::Name(_)))
                .unwrap_or(&a[0]);
            self.bad_condition_arg(cond, wrong, "a name");
            return None;
        };
        let relation = relation_named(&rel.text);
        let (dst, src) = (self.object_ref(dst, params), self.object_ref(src, params));
        let Some(relation) = relation else {
            self.unknown_relation(rel);
            return None;
        };
        Some(CondKind::Relation {
            dst: dst?,
            relation,
            src: src?,
        })
    }

    /// A relation of no known name, with the nearest known one.
    fn unknown_relation(&mut self, rel: &ast::Ident) {
        let names: Vec<String> = allen::names()
            .chain(["contain".into(), "hasA".into()])
            .collect();
        self.err(
            Diagnostic::error(
                Code::UnknownRelation,
                format!("unknown relation `{}`", rel.text),
            )
            .label(rel.span, "not a relation")
            .help(
                did_you_mean(&rel.text, names.iter().map(String::as_str)).unwrap_or_else(|| {
                    "a relation is `contain`, `hasA`, or an Allen relation \
                     (p pi m mi o oi s si d di f fi eq) followed by an axis (x, y, z), e.g. `dy`"
                        .into()
                }),
            ),
        );
    }
}

/// The scene-graph relations `contain` and `hasA`, or an Allen relation on an axis.
fn relation_named(name: &str) -> Option<Relation> {
    match name {
        "contain" => Some(Relation::Contain),
        "hasA" => Some(Relation::HasA),
        r => allen::parse(r).map(|(r, k)| Relation::Allen(r, k)),
    }
}

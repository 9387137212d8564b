//! Pre- and post-conditions: `isType`, `isGrounded`, properties, Allen relations and the scene graph.

use super::*;

impl Resolver<'_, '_> {
    pub(super) fn condition(&mut self, c: &ast::Condition, params: &[Param]) -> Option<Condition> {
        let name = c.name.text.as_str();
        let (form, arity) = match name {
            "isType" => ("isType(object, Type)", 2),
            "isGrounded" => ("isGrounded(object)", 1),
            "hasProperty" => ("hasProperty(object, Property)", 2),
            "property" => ("property(> object[Property] value)", 3),
            "relation" => ("relation(dst, relation, src)", 3),
            _ => {
                self.err(
                    Diagnostic::error(Code::UnknownCondition, format!("unknown condition `{name}`"))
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
                    Code::Arity,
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
                Diagnostic::error(
                    Code::ConditionArg,
                    format!("`{name}` expects {expected} here"),
                )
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
                if sensed::parse(&property.text).is_none() {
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
                if let (Some(known), Some(given)) = (sensed::dimension(&property.text), value.dim())
                    && known != given
                {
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
                        Diagnostic::error(Code::UnknownRelation, format!("unknown relation `{}`", rel.text))
                            .label(rel.span, "not a relation")
                            .help(did_you_mean(&rel.text, names.iter().map(String::as_str)).unwrap_or_else(|| {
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
}

//! Children: calls of skills and built-ins, bindings of their parameters, `Wait`, operands.

use super::*;

impl Resolver<'_, '_> {
    /// A child: the call of a built-in, or of a skill with its parameters bound.
    pub(super) fn child(&mut self, call: &ast::Call, params: &[Param]) -> Option<Child> {
        let name = call.name.text.as_str();
        if BUILTINS.contains(&name) {
            return self.builtin_call(call, params).map(Child::Builtin);
        }
        let id = self.child_skill(call)?;
        let target = &self.scope.sigs[id.0 as usize];
        let bindings = call
            .args
            .iter()
            .filter_map(|arg| self.binding(name, target, arg, params))
            .collect();
        Some(Child::Skill {
            id,
            bindings,
            span: call.span,
        })
    }

    /// The skill a child calls, reported when no skill or primitive has its name.
    fn child_skill(&mut self, call: &ast::Call) -> Option<SkillId> {
        let name = call.name.text.as_str();
        let found = self.scope.ids.get(name).copied();
        // A skill whose declaration did not parse has its syntax error already.
        if found.is_none() && !self.scope.broken.contains(name) {
            let names = self.scope.ids.keys().map(String::as_str).chain(BUILTINS);
            self.err(
                Diagnostic::error(Code::UnknownChild, format!("no skill or primitive is called `{name}`"))
                    .label(call.name.span, "unknown child")
                    .help(did_you_mean(name, names).unwrap_or_else(|| {
                        format!("declare `skill {name} {{ ... }}`, `use` the file that has it, or use a built-in: ConfigMotion, MotionCtrl, Wait")
                    })),
            );
        }
        found
    }

    /// One argument of a call of skill `name`: a parameter of `target` bound to one of
    /// this skill's parameters or to a literal of its type.
    fn binding(
        &mut self,
        name: &str,
        target: &Signature,
        arg: &ast::Arg,
        params: &[Param],
    ) -> Option<Binding> {
        let pi = self.bound_param(name, target, arg)?;
        let want = &target.params[pi];
        let value = match &arg.value {
            ast::ArgValue::Name(key) => self.bound_key(name, want, key, params)?,
            ast::ArgValue::Value(v) => self.bound_literal(name, want, v)?,
        };
        Some(Binding { param: pi, value })
    }

    /// Which of `target`'s parameters an argument sets: it must be named, and the name declared.
    fn bound_param(&mut self, name: &str, target: &Signature, arg: &ast::Arg) -> Option<ParamIdx> {
        let Some(pname) = &arg.name else {
            self.err(
                Diagnostic::error(
                    Code::PositionalBinding,
                    format!("arguments to skill `{name}` must be named"),
                )
                .label(arg.span, "which parameter does this set?")
                .help(format!("write `{name}(param: value)`")),
            );
            return None;
        };
        if let Some(pi) = target.params.iter().position(|p| p.name == pname.text) {
            return Some(pi);
        }
        let names = target.params.iter().map(|p| p.name.as_str());
        self.err(
            Diagnostic::error(
                Code::UnknownParam,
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
        None
    }

    /// A parameter bound to one of this skill's, `key`, which must have its type.
    fn bound_key(
        &mut self,
        name: &str,
        want: &SigParam,
        key: &ast::Ident,
        params: &[Param],
    ) -> Option<Operand> {
        let k = self.param_ref(key, params, "the binding")?;
        let (have, want_t) = (type_of(&params[k].kind), want.ty.clone());
        if have != want_t {
            self.err(
                Diagnostic::error(
                    Code::BindingType,
                    format!(
                        "`{}` is {have}, but `{name}`'s `{}` is {want_t}",
                        key.text, want.name
                    ),
                )
                .label(key.span, have.clone())
                .label(want.span, format!("declared as {want_t} here"))
                .help("bind a parameter of the same type"),
            );
            return None;
        }
        Some(Operand::Param(k))
    }

    /// A parameter bound to a literal, which must be a value of its type.
    fn bound_literal(&mut self, name: &str, want: &SigParam, v: &ast::Value) -> Option<Operand> {
        let lit = literal(v);
        let want_t = want.ty.clone();
        let have = type_of(&ParamType::Value(lit.clone()));
        if have != want_t {
            self.err(
                Diagnostic::error(Code::BindingType, format!("`{name}`'s `{}` is {want_t}, given {have}", want.name))
                    .label(v.span(), have.clone())
                    .label(want.span, format!("declared as {want_t} here"))
                    .help("object parameters ground in the world and take no literal; give a value of the declared kind"),
            );
            return None;
        }
        Some(Operand::Literal(lit))
    }

    /// A built-in's call: ConfigMotion, MotionCtrl (without arguments) or Wait.
    pub(super) fn builtin_call(&mut self, call: &ast::Call, params: &[Param]) -> Option<Builtin> {
        let kind = match call.name.text.as_str() {
            "ConfigMotion" => BuiltinKind::ConfigMotion(self.config_motion(call, params)),
            "MotionCtrl" => {
                if let Some(a) = call.args.first() {
                    self.err(
                        Diagnostic::error(Code::Arity, "`MotionCtrl` takes no arguments")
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
                        Code::ExecNotBuiltin,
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

    /// `Wait(duration)`: one time, literal or parameter, not negative.
    pub(super) fn wait(&mut self, call: &ast::Call, params: &[Param]) -> Option<Operand> {
        let [arg] = call.args.as_slice() else {
            self.err(
                Diagnostic::error(
                    Code::Arity,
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
                    Code::UnknownArg,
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
                Diagnostic::error(Code::ImpossibleValue, "a negative duration")
                    .label(arg.value.span(), "must be at least 0 s")
                    .help("Wait waits on simulated time; give how long, e.g. `5 s`"),
            );
            return None;
        }
        Some(value)
    }

    /// A scalar operand of a known dimension: a literal or a value parameter.
    pub(super) fn operand(
        &mut self,
        v: &ast::ArgValue,
        params: &[Param],
        dim: Dim,
        vector_ok: bool,
    ) -> Option<Operand> {
        match v {
            ast::ArgValue::Value(val) => self.literal_operand(val, dim, vector_ok),
            ast::ArgValue::Name(id) => self.param_operand(id, params, dim, vector_ok),
        }
    }

    /// A literal operand: a number (or a vector where one is allowed) of dimension `dim`.
    fn literal_operand(&mut self, val: &ast::Value, dim: Dim, vector_ok: bool) -> Option<Operand> {
        self.unit_typos(val, dim);
        let lit = literal(val);
        let ok_shape = match &lit {
            Literal::Number { .. } => true,
            Literal::Vector { .. } => vector_ok,
            _ => false,
        };
        if !ok_shape {
            self.err(
                Diagnostic::error(
                    Code::ValueKind,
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
                    Code::Dimension,
                    format!("expected {}, found {}", dim.describe(), given.describe()),
                )
                .label(val.span(), format!("this is {}", given.describe()))
                .help(format!("write it in {dim}")),
            );
            return None;
        }
        Some(Operand::Literal(lit))
    }

    /// A parameter operand: a value parameter of dimension `dim` (a vector where one is allowed).
    fn param_operand(
        &mut self,
        id: &ast::Ident,
        params: &[Param],
        dim: Dim,
        vector_ok: bool,
    ) -> Option<Operand> {
        let i = self.param_ref(id, params, "the argument")?;
        match &params[i].kind {
            ParamType::Value(lit @ (Literal::Number { .. } | Literal::Vector { .. })) => {
                let is_vec = matches!(lit, Literal::Vector { .. });
                if (is_vec && !vector_ok) || lit.dim().is_some_and(|d| d != dim) {
                    let declared = params[i].span;
                    self.err(
                        Diagnostic::error(
                            Code::Dimension,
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
                        Code::ValueKind,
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

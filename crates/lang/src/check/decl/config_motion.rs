//! `ConfigMotion` settings: Table I parameters, axes, units and bounds.

use super::*;

impl Resolver<'_, '_> {
    /// A ConfigMotion's settings; each broken one is reported and left out.
    pub(super) fn config_motion(&mut self, call: &ast::Call, params: &[Param]) -> Vec<Setting> {
        let mut out: Vec<Setting> = Vec::new();
        for arg in &call.args {
            if let Some(setting) = self.setting(arg, params, &out) {
                out.push(setting);
            }
        }
        out
    }

    /// One argument of a ConfigMotion: a Table I parameter (or one axis of it), its
    /// value, and not set before by `earlier`.
    fn setting(
        &mut self,
        arg: &ast::Arg,
        params: &[Param],
        earlier: &[Setting],
    ) -> Option<Setting> {
        let Some(name) = &arg.name else {
            self.err(
                Diagnostic::error(
                    Code::PositionalConfig,
                    "ConfigMotion takes named parameters",
                )
                .label(arg.span, "which parameter does this set?")
                .help("name the Table I parameter: `ConfigMotion(k.z: 0 N/m, c_F.z: -80 N)`"),
            );
            return None;
        };
        let (base, axis_text) = match name.text.split_once('.') {
            Some((b, a)) => (b, Some(a)),
            None => (name.text.as_str(), None),
        };
        let info = self.table_param(name, base)?;
        let axis = match axis_text {
            None => None,
            Some(a) => Some(self.setting_axis(info, name, base, a)?),
        };
        let value = self.setting_value(info, axis, &arg.value, params)?;
        let clash = earlier.iter().find(|s| {
            s.param == info.param && (s.axis.is_none() || axis.is_none() || s.axis == axis)
        });
        if let Some(first) = clash {
            self.err(
                Diagnostic::error(Code::SetTwice, format!("`{base}` is set twice in one ConfigMotion"))
                    .label(arg.span, "set again here")
                    .label(first.span, "first set here")
                    .help("keep one; to combine motions, put them in separate ConfigMotion children of a Parallel"),
            );
            return None;
        }
        Some(Setting {
            param: info.param,
            axis,
            value,
            span: arg.span,
        })
    }

    /// The Table I parameter `base` (the part of `name` before any axis), reported
    /// at `base` when there is none.
    fn table_param(&mut self, name: &ast::Ident, base: &str) -> Option<&'static params::ParamInfo> {
        let info = params::by_name(base);
        if info.is_none() {
            let base_span = Span {
                end: name.span.start + base.len() as u32,
                ..name.span
            };
            self.err(
                Diagnostic::error(
                    Code::UnknownConfig,
                    format!("ConfigMotion has no parameter `{base}`"),
                )
                .label(base_span, "not a motion generator parameter")
                .help(
                    did_you_mean(base, params::TABLE.iter().map(|i| i.name)).unwrap_or_else(|| {
                        format!(
                            "the parameters (Table I) are: {}",
                            params::TABLE
                                .iter()
                                .map(|i| i.name)
                                .collect::<Vec<_>>()
                                .join(", ")
                        )
                    }),
                ),
            );
        }
        info
    }

    /// The axis `a` of `name`: the parameter must have axes, and `a` be one.
    fn setting_axis(
        &mut self,
        info: &params::ParamInfo,
        name: &ast::Ident,
        base: &str,
        a: &str,
    ) -> Option<u8> {
        if info.shape != ParamShape::PerAxis {
            self.err(
                Diagnostic::error(Code::NoAxes, format!("`{base}` has no axes"))
                    .label(name.span, "set per axis")
                    .help(format!("set `{base}` as a whole: `{base}: ...`")),
            );
            return None;
        }
        let axis = params::axis_index(a);
        if axis.is_none() {
            self.err(
                Diagnostic::error(Code::UnknownAxis, format!("unknown axis `{a}`"))
                    .label(name.span, "not an axis")
                    .help(format!("the axes are x, y, z (or 1, 2, 3): `{base}.z`")),
            );
        }
        axis
    }

    /// The value a setting gives its parameter (or the axis of it): of the kind, shape
    /// and dimension Table I says, and within its bound.
    pub(super) fn setting_value(
        &mut self,
        info: &params::ParamInfo,
        axis: Option<u8>,
        v: &ast::ArgValue,
        params: &[Param],
    ) -> Option<Operand> {
        if info.shape == ParamShape::Flag {
            return self.flag_value(info, v);
        }
        if let ast::ArgValue::Name(id) = v
            && let Some(i) = params.iter().position(|p| p.name == id.text)
            && let ParamType::Object { .. } = params[i].kind
        {
            return self.object_value(info, axis, id, i);
        }
        let vector_ok = axis.is_none() && info.shape != ParamShape::Scalar;
        let value = self.operand(v, params, info.dim, vector_ok)?;
        if info.shape == ParamShape::Attitude
            && let Operand::Literal(Literal::Number { .. }) = value
        {
            self.err(
                Diagnostic::error(
                    Code::ValueKind,
                    format!("`{}` is an attitude: roll, pitch and yaw", info.name),
                )
                .label(v.span(), "expected a 3-vector of angles")
                .help(format!("write `{}: [0, 0, 90] deg`", info.name)),
            );
            return None;
        }
        if let Operand::Literal(lit) = &value
            && !self.within_bound(info, v, lit)
        {
            return None;
        }
        Some(value)
    }

    /// A flag's value: `true` or `false`.
    fn flag_value(&mut self, info: &params::ParamInfo, v: &ast::ArgValue) -> Option<Operand> {
        match v {
            ast::ArgValue::Value(ast::Value::Bool { value, .. }) => {
                Some(Operand::Literal(Literal::Bool(*value)))
            }
            _ => {
                self.err(
                    Diagnostic::error(
                        Code::ValueKind,
                        format!("`{}` is `true` or `false`", info.name),
                    )
                    .label(v.span(), "expected a boolean")
                    .help(format!("write `{}: true`", info.name)),
                );
                None
            }
        }
    }

    /// The object parameter `i` as a value: an object gives its position (x_g) or
    /// attitude (q_g), whole, and nothing else.
    fn object_value(
        &mut self,
        info: &params::ParamInfo,
        axis: Option<u8>,
        id: &ast::Ident,
        i: ParamIdx,
    ) -> Option<Operand> {
        if info.from_object && axis.is_none() {
            return Some(Operand::Param(i));
        }
        self.err(
            Diagnostic::error(Code::ValueKind, format!("`{}` takes {}, not an object", info.name, info.dim.describe()))
                .label(id.span, "an object parameter")
                .help("only `x_g` and `q_g` (whole, not per axis) take an object: its position or attitude"),
        );
        None
    }

    /// Whether a literal's numbers lie within the parameter's bound; reported when not.
    fn within_bound(&mut self, info: &params::ParamInfo, v: &ast::ArgValue, lit: &Literal) -> bool {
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
        let Some(why) = bad else {
            return true;
        };
        self.err(
            Diagnostic::error(
                Code::ImpossibleValue,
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
        false
    }
}

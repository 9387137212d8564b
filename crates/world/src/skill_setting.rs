//! `--set skill.NAME.PARAM[.AXIS]=VALUE`: a value a skill's `ConfigMotion` writes,
//! replaced for one run or one sweep trial, so that an experiment can vary a
//! skill's literal (Push's force) as it varies the world.

use ebt_lang::params::{self, MgParam, ParamShape};
use ebt_lang::{Code, Diagnostic};

/// A replaced setting: in every instance of skill `skill`, the `ConfigMotion`
/// setting of `param` (on `axis`) takes `value` (SI) instead of its literal.
#[derive(Clone, Debug, PartialEq)]
pub struct SkillSetting {
    /// The override as given, for messages.
    pub key: String,
    /// The skill whose `ConfigMotion` children it changes.
    pub skill: String,
    /// The Table I parameter.
    pub param: MgParam,
    /// The axis (0, 1, 2) of a per-axis parameter; none for a scalar.
    pub axis: Option<u8>,
    /// The value (SI).
    pub value: f64,
}

impl SkillSetting {
    /// Reads `set` if its key starts with `skill.`; none for a world key.
    pub fn parse(set: &str) -> Option<Result<SkillSetting, Diagnostic>> {
        let (key, value) = set.split_once('=')?;
        let rest = key.trim().strip_prefix("skill.")?;
        let bad = |why: String| {
            Diagnostic::error(Code::BadSet, format!("cannot apply `--set {set}`: {why}"))
                .help("a skill's setting is `skill.NAME.PARAM[.AXIS]=VALUE`, e.g. `--set skill.push.c_F.z=-60N`")
        };
        Some((|| {
            let mut parts = rest.split('.');
            let skill = parts.next().filter(|s| !s.is_empty());
            let name = parts.next();
            let axis = parts.next();
            let (Some(skill), Some(name), None) = (skill, name, parts.next()) else {
                return Err(bad(
                    "expected a skill, a parameter and perhaps an axis".into()
                ));
            };
            let info = params::by_name(name).ok_or_else(|| {
                let names = params::TABLE.iter().map(|i| i.name);
                let d = bad(format!("`{name}` is not a ConfigMotion parameter"));
                match ebt_lang::did_you_mean(name, names) {
                    Some(near) => d.help(near),
                    None => d,
                }
            })?;
            let axis = match (info.shape, axis) {
                (ParamShape::PerAxis, Some(a)) => Some(
                    params::axis_index(a)
                        .ok_or_else(|| bad(format!("`{a}` is not an axis (x, y, z)")))?,
                ),
                (ParamShape::PerAxis, None) => {
                    return Err(bad(format!(
                        "`{name}` has three components: name one (`{name}.z`)"
                    )));
                }
                (ParamShape::Scalar, None) => None,
                (ParamShape::Scalar, Some(_)) => {
                    return Err(bad(format!("`{name}` is one number: it has no axis")));
                }
                _ => return Err(bad(format!("`{name}` is not a number a sweep can vary"))),
            };
            let (value, dim) =
                crate::parse_quantity(value.trim()).map_err(|e| bad(e.to_string()))?;
            if let Some(d) = dim
                && d != info.dim()
            {
                return Err(Diagnostic::error(
                    Code::Dimension,
                    format!(
                        "cannot apply `--set {set}`: `{name}` is {}, not {}",
                        info.dim().describe(),
                        d.describe()
                    ),
                ));
            }
            if !value.is_finite() {
                return Err(bad("the value is not a finite number".into()));
            }
            Ok(SkillSetting {
                key: key.trim().to_string(),
                skill: skill.to_string(),
                param: info.param(),
                axis,
                value,
            })
        })())
    }
}

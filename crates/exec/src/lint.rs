//! What the checker can tell only with a world: a compared property that no
//! runtime senses and no object declares (an error: the guard could never be
//! decided), and a constant force or torque the motion generator would saturate.
//! (A `Timeout` that cannot fire needs no world: the checker warns of it.)

use ebt_lang::{
    BuiltinKind, Code, CondKind, Diagnostic, Literal, Operand, Program, params::MgParam, sensed,
};
use ebt_world::World;

/// The world's verdicts on every skill of `program`, errors and warnings.
pub fn world_lint(program: &Program, world: &World) -> Vec<Diagnostic> {
    let mut diags = Vec::new();
    let declared: Vec<&str> = world
        .objects
        .iter()
        .flat_map(|o| o.properties.iter().map(|(k, _)| k.as_str()))
        .collect();
    for skill in &program.skills {
        for c in skill.pre.iter().chain(&skill.post) {
            let CondKind::Property { property, .. } = &c.kind else {
                continue;
            };
            if sensed::parse(property).is_some() || declared.contains(&property.as_str()) {
                continue;
            }
            let names = sensed::SENSED
                .iter()
                .map(|s| s.1)
                .chain(declared.iter().copied());
            diags.push(
                Diagnostic::error(
                    Code::UnknownProperty,
                    format!("no runtime senses `{property}` and no object of the world declares it"),
                )
                .label(c.span, "this condition could never be decided")
                .help(ebt_lang::did_you_mean(property, names).unwrap_or_else(|| {
                    format!("declare it under the object's `properties:` in the world, or compare a sensed property: {}",
                        sensed::SENSED.iter().map(|s| s.1).collect::<Vec<_>>().join(", "))
                })),
            );
        }
        for b in skill.builtins() {
            if let BuiltinKind::ConfigMotion(settings) = &b.kind {
                saturation(settings, world, &mut diags);
            }
        }
    }
    diags
}

/// The relative slack of a value against the limit it may not pass: the limit is
/// computed (`m a_max / 2`), so a value written as exactly the limit can sit an
/// ulp or two above it; one part in a billion covers that rounding and is far
/// below any excess worth a warning.
const LIMIT_SLACK: f64 = 1e-9;

/// A literal constant force (torque) above F_max = m a_max / 2 (T_max = I alpha_max / 2),
/// with the limits this ConfigMotion sets or else the world's.
fn saturation(settings: &[ebt_lang::Setting], world: &World, diags: &mut Vec<Diagnostic>) {
    let literal = |param: MgParam| {
        settings.iter().find_map(|s| match (&s.param, &s.value) {
            (p, Operand::Literal(Literal::Number { value, .. })) if *p == param => Some(*value),
            _ => None,
        })
    };
    let r = &world.robot;
    let a_max = literal(MgParam::MaxAcceleration).unwrap_or(r.a_max);
    let alpha_max = literal(MgParam::MaxAngularAcceleration).unwrap_or(r.alpha_max);
    for s in settings {
        let (limit, name, unit, why) = match s.param {
            MgParam::ForceConstant => (
                r.mass * a_max / 2.0,
                "F_max",
                "N",
                format!(
                    "F_max = m a_max / 2 with m = {} kg and a_max = {} m/s^2",
                    r.mass, a_max
                ),
            ),
            MgParam::TorqueConstant => (
                r.inertia * alpha_max / 2.0,
                "T_max",
                "N*m",
                format!(
                    "T_max = I alpha_max / 2 with I = {} kg*m^2 and alpha_max = {} rad/s^2",
                    r.inertia, alpha_max
                ),
            ),
            _ => continue,
        };
        let values: Vec<f64> = match &s.value {
            Operand::Literal(Literal::Number { value, .. }) => vec![*value],
            Operand::Literal(Literal::Vector { value, .. }) => value.to_vec(),
            _ => continue,
        };
        let Some(worst) = values.iter().map(|v| v.abs()).reduce(f64::max) else {
            continue;
        };
        if worst > limit * (1.0 + LIMIT_SLACK) {
            diags.push(
                Diagnostic::warning(
                    Code::ForceLimit,
                    format!("{} {unit} exceeds {name} = {} {unit}", fmt(worst), fmt(limit)),
                )
                .label(s.span(), format!("the motion generator saturates at {name}"))
                .help(format!("{why}: the excess is never applied; raise the limit (`a_max`) or lower the value")),
            );
        }
    }
}

/// A number as people write it: `150`, `0.5`, `12.25`.
fn fmt(v: f64) -> String {
    let s = format!("{v:.3}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

//! What the checker can tell only with a world: a compared property that no
//! runtime senses and no object declares (an error: the guard could never be
//! decided), a constant force or torque the motion generator would saturate, and
//! a `Timeout` that cannot fire.

use ebt_lang::{
    Builtin, BuiltinKind, Child, Code, CondKind, Diagnostic, Literal, Operand, Processor, Program,
    Skill, SkillBody, params::MgParam, sensed,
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
        diags.extend(timeout_never_fires(program, skill));
    }
    diags
}

/// A `Timeout(p, d)` fires only on a tick at which `p` is still running since it
/// started (docs/semantics.md). Over children that all finish in the tick they
/// start (ConfigMotion succeeds at once; nothing below waits), `p` never runs,
/// the skill ends every tick and its parent starts it again, clock and all.
fn timeout_never_fires(program: &Program, skill: &Skill) -> Option<Diagnostic> {
    let SkillBody::Compound {
        processor,
        children,
    } = &skill.body
    else {
        return None;
    };
    let d = timeout_of(processor)?;
    let inner = inner_of_timeout(processor)?;
    if runs(program, inner, children, &mut Vec::new()) {
        return None;
    }
    let name = &skill.name;
    Some(
        Diagnostic::warning(
            Code::TimeoutNeverFires,
            format!("the `{}` of `{name}` can never fire", processor.name()),
        )
        .label(
            skill.span,
            format!("nothing below `{name}` runs past the tick it starts"),
        )
        .help(format!(
            "a Timeout fires only on a tick at which its subtree is still running, and `{name}` \
             finishes in the tick it starts (a ConfigMotion succeeds at once), its clock with it. \
             To give up after {d} s, put what runs under the Timeout (a `MotionCtrl` or a `Wait` \
             among `{name}`'s children, or below them); or drop the Timeout"
        )),
    )
}

/// The duration of the first `Timeout` in a processor's decorators.
fn timeout_of(p: &Processor) -> Option<f64> {
    match p {
        Processor::Timeout(_, d) => Some(*d),
        Processor::NoFail(p) | Processor::RetryOnFail(p, _) => timeout_of(p),
        _ => None,
    }
}

/// What the first `Timeout` in a processor's decorators times.
fn inner_of_timeout(p: &Processor) -> Option<&Processor> {
    match p {
        Processor::Timeout(inner, _) => Some(inner),
        Processor::NoFail(p) | Processor::RetryOnFail(p, _) => inner_of_timeout(p),
        _ => None,
    }
}

/// Whether `p` over `children` can return running: a retry can (between its
/// tries), every other processor only when one of its children can.
fn runs(program: &Program, p: &Processor, children: &[Child], seen: &mut Vec<usize>) -> bool {
    match p {
        Processor::RetryOnFail(_, n) if *n > 1 => true,
        Processor::NoFail(p) | Processor::RetryOnFail(p, _) | Processor::Timeout(p, _) => {
            runs(program, p, children, seen)
        }
        _ => children.iter().any(|c| child_runs(program, c, seen)),
    }
}

fn child_runs(program: &Program, child: &Child, seen: &mut Vec<usize>) -> bool {
    match child {
        Child::Builtin(b) => builtin_runs(b),
        Child::Skill { id, .. } => {
            let i = id.0 as usize;
            // A skill met again on this path: suppose it runs (no warning on a guess).
            if seen.contains(&i) {
                return true;
            }
            seen.push(i);
            let runs = match &program.skills[i].body {
                SkillBody::Primitive(b) => builtin_runs(b),
                SkillBody::Compound {
                    processor,
                    children,
                } => runs(program, processor, children, seen),
            };
            seen.pop();
            runs
        }
    }
}

/// `MotionCtrl` and `Wait` run; a ConfigMotion succeeds in the tick it starts, as
/// does a `Wait` of a literal zero.
fn builtin_runs(b: &Builtin) -> bool {
    match &b.kind {
        BuiltinKind::ConfigMotion(_) => false,
        BuiltinKind::MotionCtrl => true,
        BuiltinKind::Wait(Operand::Literal(Literal::Number { value, .. })) => *value > 0.0,
        BuiltinKind::Wait(_) => true,
    }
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

#[cfg(test)]
mod tests {
    const WORLD: &str =
        "robot: { ee: g }\nobjects:\n  g: { id: 0, type: Gripper, size: [0.01, 0.01, 0.01] }\n";

    /// The codes of `world_lint`'s verdicts on `skills`, in the one-gripper world.
    fn codes(skills: &str) -> Vec<&'static str> {
        let checked = ebt_lang::check_bytes("t.skill", skills.as_bytes(), &Default::default());
        assert!(checked.is_valid(), "{:?}", checked.diags);
        let mut sources = ebt_lang::SourceMap::default();
        let file = sources.add("w.yaml".into(), WORLD.into());
        let Ok(world) = ebt_world::parse(file, WORLD, &[]) else {
            panic!("the world parses")
        };
        super::world_lint(&checked.program, &world)
            .iter()
            .map(|d| d.code.as_str())
            .collect()
    }

    /// A root running `MotionCtrl` beside `timed`, whose processor is `processor`.
    fn beside_motion_ctrl(processor: &str, children: &str, more: &str) -> String {
        format!(
            "skill root {{\n    processor: Parallel\n    children {{ timed, MotionCtrl }}\n}}\n\n\
             skill timed {{\n    processor: {processor}\n    children {{ {children} }}\n}}\n{more}"
        )
    }

    #[test]
    fn a_timeout_over_children_that_never_run_warns() {
        let push = "ConfigMotion(c_F.z: -5 N), ConfigMotion(k.z: 0 N/m)";
        for processor in ["Timeout(Parallel, 3 s)", "NoFail(Timeout(Serial*, 1 s))"] {
            let text = beside_motion_ctrl(processor, push, "");
            assert_eq!(codes(&text), ["timeout-never-fires"], "{processor}");
        }
        // Through a child skill of ConfigMotions only.
        let deeper = "\nskill push {\n    processor: Parallel\n    children { ConfigMotion(c_F.z: -5 N) }\n}\n";
        let text = beside_motion_ctrl("Timeout(Parallel, 3 s)", "push", deeper);
        assert_eq!(codes(&text), ["timeout-never-fires"]);
    }

    #[test]
    fn a_timeout_over_something_that_runs_is_fine() {
        let ok = [
            (
                "Timeout(Parallel, 3 s)",
                "ConfigMotion(c_F.z: -5 N), Wait(5 s)",
            ),
            (
                "Timeout(Serial*, 3 s)",
                "ConfigMotion(c_F.z: -5 N), MotionCtrl",
            ),
            // A retry runs between its tries.
            (
                "Timeout(RetryOnFail(Serial, 3), 1 s)",
                "ConfigMotion(c_F.z: -5 N)",
            ),
            ("RetryOnFail(Timeout(Parallel, 1 s), 2)", "hold"),
        ];
        let hold = "\nskill hold {\n    processor: Serial*\n    children { ConfigMotion(c_F.z: -5 N), Wait(2 s) }\n}\n";
        for (processor, children) in ok {
            let more = if children == "hold" { hold } else { "" };
            let text = beside_motion_ctrl(processor, children, more);
            let codes = codes(&text);
            assert!(
                !codes.contains(&"timeout-never-fires"),
                "{processor}: {codes:?}"
            );
        }
    }
}

//! Hover text: a skill's type, params and processor; a ConfigMotion
//! parameter's meaning and unit (Table I); a condition's reading rule; an
//! Allen relation's picture; a processor's semantics (docs/semantics.md).

use ebt_lang::{Child, ParamType, Program, SkillBody, allen, params, sensed};

use crate::find::Hit;

/// The Markdown shown for a hit, if there is something to say.
pub(crate) fn text(
    hit: &Hit,
    program: &Program,
    world: Option<&ebt_world::World>,
) -> Option<String> {
    Some(match hit {
        Hit::Skill(name) => match program.skills.iter().find(|s| s.name == *name) {
            Some(s) => skill(program, s),
            None => builtin(name)?.to_string(),
        },
        Hit::Param { decl, name } => {
            let p = decl.params.iter().find(|p| p.name.text == *name)?;
            let what = match &p.kind {
                ebt_lang::ast::ParamKind::Object { ty, label } => match label {
                    Some(l) => format!("an object of type `{}` labelled `{}`", ty.text, l.text),
                    None => format!("an object of type `{}`", ty.text),
                },
                ebt_lang::ast::ParamKind::Value(_) => "a value parameter".to_string(),
            };
            format!("`{name}`: parameter of `{}`, {what}", decl.name.text)
        }
        Hit::Setting(name) => setting(name)?,
        Hit::Binding { callee, name } => {
            let s = program.skills.iter().find(|s| s.name == *callee)?;
            let p = s.params.iter().find(|p| p.name == *name)?;
            let what = match &p.kind {
                ParamType::Object { ty, .. } => format!("an object of type `{ty}`"),
                ParamType::Value(_) => "a value".into(),
            };
            format!("`{name}`: parameter of `{callee}`, {what}; bound here")
        }
        Hit::Condition(name) => condition(name)?.to_string(),
        Hit::Relation(name) => relation(name)?,
        Hit::Property(name) => property(name, world),
        Hit::Processor(name) => processor(name)?.to_string(),
        Hit::Use(path) => format!("`use \"{path}\"`: every skill of that file is usable here"),
    })
}

fn skill(program: &Program, s: &ebt_lang::Skill) -> String {
    let mut out = format!("```skill\nskill {}", s.name);
    if let Some(ty) = &s.ty {
        out.push_str(&format!(" : {ty}"));
    }
    out.push_str("\n```\n");
    if !s.params.is_empty() {
        let params: Vec<String> = s
            .params
            .iter()
            .map(|p| match &p.kind {
                ParamType::Object { ty, label: Some(l) } => format!("`{}: {ty}(\"{l}\")`", p.name),
                ParamType::Object { ty, label: None } => format!("`{}: {ty}`", p.name),
                ParamType::Value(_) => format!("`{}` (a value)", p.name),
            })
            .collect();
        out.push_str(&format!("\nparams: {}\n", params.join(", ")));
    }
    if !s.pre.is_empty() || !s.post.is_empty() {
        out.push_str(&format!(
            "\n{} pre-condition(s), {} post-condition(s)\n",
            s.pre.len(),
            s.post.len()
        ));
    }
    match &s.body {
        SkillBody::Compound {
            processor,
            children,
        } => {
            let names: Vec<String> = children
                .iter()
                .map(|c| match c {
                    Child::Skill { id, .. } => program.skill(*id).name.clone(),
                    Child::Builtin(b) => b.kind.name().to_string(),
                })
                .collect();
            let name = processor.name();
            out.push_str(&format!(
                "\nprocessor: `{name}`: {}\n",
                processor_text(&name)
            ));
            out.push_str(&format!("\nchildren: {}\n", names.join(", ")));
        }
        SkillBody::Primitive(b) => {
            out.push_str(&format!("\nprimitive, runs `{}`\n", b.kind.name()));
        }
    }
    out
}

fn processor_text(name: &str) -> &'static str {
    let base = name.split('(').next().unwrap_or(name);
    processor(base).unwrap_or("")
}

fn builtin(name: &str) -> Option<&'static str> {
    Some(match name {
        "ConfigMotion" => {
            "`ConfigMotion(param: value, ...)`: contributes a subset of the motion generator's parameters (Table I) while it runs; concurrent contributions superpose (forces add, stiffness and goals from the last writer per axis, docs/semantics.md). Succeeds at once and stays active under a cooperative `Parallel`."
        }
        "MotionCtrl" => {
            "`MotionCtrl`: runs the motion generator with the superposed configuration of every active `ConfigMotion`; running until a `stop: true` goal is reached and settled."
        }
        "Wait" => "`Wait(d)`: running for `d` seconds of simulated time, then success.",
        _ => return None,
    })
}

fn setting(name: &str) -> Option<String> {
    let (base, axis) = match name.split_once('.') {
        Some((b, a)) => (b, Some(a)),
        None => (name, None),
    };
    let info = params::by_name(base)?;
    let axis = axis.map_or(String::new(), |a| format!(", axis `{a}`"));
    Some(format!(
        "`{}`{axis}: {} (Table I), in `{}`",
        info.name,
        info.meaning(),
        info.dim()
    ))
}

fn condition(name: &str) -> Option<&'static str> {
    Some(match name {
        "isType" => "`isType(x, T)`: the object grounding `x` has world type `T`.",
        "isGrounded" => "`isGrounded(x)`: the parameter `x` grounds in an object of the world.",
        "hasProperty" => {
            "`hasProperty(x, P)`: the object grounding `x` has the property `P` (sensed, or declared under `properties:` in the world)."
        }
        "property" => {
            "`property(OP x[P] value)`: `x[P] OP value`, with `OP` one of `=` `!=` `<` `<=` `>` `>=`; sensed properties (`ForceNorm`, `WrenchNorm`, `TorqueNorm`, `Speed`) are read every tick."
        }
        "relation" => {
            "`relation(a, R, b)`: `b` stands in relation `R` to `a`: an Allen relation on one axis (`dx`: `b`'s x-interval during `a`'s), or a scene relation (`contain`, `hasA`)."
        }
        _ => return None,
    })
}

/// An interval pair for each Allen relation on a grid of 8: (b, a), so that `b R a` holds.
fn picture(r: allen::Allen) -> String {
    use allen::Allen::*;
    let (b, a) = match r {
        Precedes => ((0, 2), (4, 7)),
        PrecededBy => ((5, 7), (0, 3)),
        Meets => ((0, 3), (3, 6)),
        MetBy => ((3, 6), (0, 3)),
        Overlaps => ((0, 4), (2, 7)),
        OverlappedBy => ((2, 7), (0, 4)),
        Starts => ((0, 3), (0, 7)),
        StartedBy => ((0, 7), (0, 3)),
        During => ((2, 5), (0, 7)),
        Contains => ((0, 7), (2, 5)),
        Finishes => ((4, 7), (0, 7)),
        FinishedBy => ((0, 7), (4, 7)),
        Equals => ((0, 7), (0, 7)),
    };
    let bar = |(s, e): (usize, usize)| {
        let mut line = " ".repeat(s * 2);
        line.push('├');
        line.push_str(&"─".repeat((e - s) * 2 - 1));
        line.push('┤');
        line
    };
    format!("b {}\na {}", bar(b), bar(a))
}

fn relation(name: &str) -> Option<String> {
    match name {
        "contain" => {
            return Some(
                "`contain`: in the scene graph, the first object contains the third.".into(),
            );
        }
        "hasA" => {
            return Some(
                "`hasA`: in the scene graph, the first object has the third as a part.".into(),
            );
        }
        _ => {}
    }
    let (r, axis) = allen::parse(name)?;
    Some(format!(
        "`{name}`: Allen's *{}* along {}: in `relation(a, {name}, b)`, `b`'s interval is {} `a`'s\n\n```text\n{}\n```",
        r.describe(),
        axis.name(),
        r.describe(),
        picture(r)
    ))
}

fn property(name: &str, world: Option<&ebt_world::World>) -> String {
    if let Some((_, n, dim, meaning)) = sensed::SENSED.iter().find(|s| s.1 == name) {
        return format!("`{n}`: {meaning}, in `{dim}`; sensed every tick");
    }
    let declared = world.and_then(|w| {
        w.objects
            .iter()
            .find(|o| o.properties.iter().any(|(k, _)| k == name))
            .map(|o| o.name.clone())
    });
    match declared {
        Some(o) => format!("`{name}`: declared by the world's `{o}` under `properties:`"),
        None => format!("`{name}`: no runtime senses it and no object of the world declares it"),
    }
}

fn processor(name: &str) -> Option<&'static str> {
    Some(match name {
        "Serial" | "->" => {
            "reactive sequence: every tick starts again at the first child; fails at the first failure, succeeds when all have"
        }
        "Serial*" | "->*" => {
            "sequence with memory: children that succeeded are not ticked again until the sequence ends"
        }
        "Selector" | "?" => {
            "reactive selector: every tick tries the children in order; succeeds at the first success, fails when all have failed"
        }
        "Selector*" | "?*" => {
            "selector with memory: children that failed are not tried again until the selector ends"
        }
        "Parallel" => {
            "the paper's cooperative parallel: every child ticks; skipped children are ignored; their ConfigMotion contributions superpose"
        }
        "ParallelFf" => {
            "every child ticks; fails on the first failure, succeeds when all have succeeded"
        }
        "ParallelFs" => {
            "every child ticks; succeeds on the first success, fails when all have failed"
        }
        "NoFail" => "`NoFail(p)`: `p`, with failure turned into success",
        "RetryOnFail" => "`RetryOnFail(p, n)`: `p`, restarted after a failure, up to `n` tries",
        "Timeout" => {
            "`Timeout(p, d)`: `p`, failed and halted once `d` seconds have passed since it started"
        }
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pictures_hold_their_relation() {
        for r in allen::ALL {
            let p = picture(r);
            let (b, a) = p.split_once('\n').unwrap();
            let span = |l: &str| {
                let l: Vec<char> = l[2..].chars().collect();
                let s = l.iter().position(|&c| c == '├').unwrap();
                let e = l.iter().position(|&c| c == '┤').unwrap();
                (s as f64, e as f64)
            };
            assert_eq!(allen::Allen::between(span(b), span(a), 0.0), r, "{p}");
        }
    }
}

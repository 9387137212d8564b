//! A `Timeout` that can never fire: a fact of the tree's shape, no world needed.
//!
//! A `Timeout(p, d)` fires only on a tick at which `p` is still running since it
//! started (docs/semantics.md). Over children that all finish in the tick they
//! start (ConfigMotion succeeds at once; nothing below waits), `p` never runs,
//! the skill ends every tick and its parent starts it again, clock and all.

use super::{Builtin, BuiltinKind, Child, Literal, Operand, Processor, Program, SkillBody};
use crate::Code;
use crate::diag::Diagnostic;

/// Warns of every skill whose `Timeout` can never fire.
pub(super) fn timeouts_never_firing(program: &Program, diags: &mut Vec<Diagnostic>) {
    let runs = can_run(program);
    for skill in &program.skills {
        let SkillBody::Compound {
            processor,
            children,
        } = &skill.body
        else {
            continue;
        };
        let (Some(d), Some(inner)) = (timeout_of(processor), inner_of_timeout(processor)) else {
            continue;
        };
        if processor_runs(inner, children, &runs) {
            continue;
        }
        let name = &skill.name;
        diags.push(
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
        );
    }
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

/// Whether each skill can return running, found bottom-up by an iterative walk
/// (the skill graph may be deep). A skill met again on the path (a cycle, an
/// error of its own) is supposed to run: no warning on a guess.
fn can_run(program: &Program) -> Vec<bool> {
    #[derive(Clone, Copy, PartialEq)]
    enum State {
        New,
        Open,
        Done,
    }
    let mut state = vec![State::New; program.skills.len()];
    // Unknown (not yet done, or on the path) reads as running.
    let mut runs = vec![true; program.skills.len()];
    for start in 0..program.skills.len() {
        let mut stack = vec![start];
        while let Some(&i) = stack.last() {
            if state[i] == State::Done {
                stack.pop();
                continue;
            }
            if state[i] == State::New {
                state[i] = State::Open;
                let before = stack.len();
                stack.extend(child_ids(program, i).filter(|&c| state[c] == State::New));
                if stack.len() > before {
                    continue;
                }
            }
            runs[i] = match &program.skills[i].body {
                SkillBody::Primitive(b) => builtin_runs(b),
                SkillBody::Compound {
                    processor,
                    children,
                } => processor_runs(processor, children, &runs),
            };
            state[i] = State::Done;
            stack.pop();
        }
    }
    runs
}

/// The skills among skill `i`'s children.
fn child_ids(program: &Program, i: usize) -> impl Iterator<Item = usize> + '_ {
    let children: &[Child] = match &program.skills[i].body {
        SkillBody::Compound { children, .. } => children,
        SkillBody::Primitive(_) => &[],
    };
    children.iter().filter_map(|c| match c {
        Child::Skill { id, .. } => Some(id.0 as usize),
        Child::Builtin(_) => None,
    })
}

/// Whether `p` over `children` can return running, with `runs` each skill's: a
/// retry can (between its tries), every other processor only when a child can.
fn processor_runs(p: &Processor, children: &[Child], runs: &[bool]) -> bool {
    match p {
        Processor::RetryOnFail(_, n) if *n > 1 => true,
        Processor::NoFail(p) | Processor::RetryOnFail(p, _) | Processor::Timeout(p, _) => {
            processor_runs(p, children, runs)
        }
        _ => children.iter().any(|c| match c {
            Child::Builtin(b) => builtin_runs(b),
            Child::Skill { id, .. } => runs.get(id.0 as usize).copied().unwrap_or(true),
        }),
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

#[cfg(test)]
mod tests {
    /// The codes of the checker's verdicts on `skills`, no world given.
    fn codes(skills: &str) -> Vec<&'static str> {
        let checked = crate::check_bytes("t.skill", skills.as_bytes(), &Default::default());
        assert!(checked.is_valid(), "{:?}", checked.diags);
        checked.diags.iter().map(|d| d.code.as_str()).collect()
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

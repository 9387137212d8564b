//! The tree's MotionCtrl: one must run what the tree configures, and only one at a time.

use super::{Builtin, BuiltinKind, Child, Processor, Program, SkillBody, SkillId, child_skills};
use crate::Code;
use crate::diag::{Diagnostic, Span};

/// ConfigMotion contributions do nothing unless a MotionCtrl runs the motion generator.
pub(super) fn motion_without_ctrl(
    p: &Program,
    root: SkillId,
    reached: &[bool],
    diags: &mut Vec<Diagnostic>,
) {
    let mut config = None;
    let mut ctrl = false;
    for (i, s) in p.skills.iter().enumerate() {
        if !reached[i] {
            continue;
        }
        for b in s.builtins() {
            match b.kind {
                BuiltinKind::ConfigMotion(_) => {
                    config.get_or_insert(b.span);
                }
                BuiltinKind::MotionCtrl => ctrl = true,
                BuiltinKind::Wait(_) => {}
            }
        }
    }
    if let (Some(at), false) = (config, ctrl) {
        diags.push(
            Diagnostic::warning(Code::NoMotionCtrl, format!("the tree of `{}` configures motion but never runs it", p.skill(root).name))
                .label(at, "this contribution reaches no MotionCtrl")
                .help("add `MotionCtrl` beside the configuring branches under a `Parallel`, as in the paper's Fig. 6"),
        );
    }
}

/// Warns when a parallel (possibly wrapped) has two children that each are, or hold
/// below them, a MotionCtrl: both may tick in one tick, though one already runs the
/// generator on every branch's contribution. Only skills the root reaches count;
/// called on a program without errors, so without cycles, `finished` in the order
/// the cycle search finished the skills.
pub(super) fn two_motion_ctrls(
    p: &Program,
    finished: &[usize],
    reached: &[bool],
    diags: &mut Vec<Diagnostic>,
) {
    let holds = holds_motion_ctrl(p, finished);
    for (i, s) in p.skills.iter().enumerate() {
        let SkillBody::Compound {
            processor,
            children,
        } = &s.body
        else {
            continue;
        };
        let Some(parallel) = parallel_of(processor).filter(|_| reached[i]) else {
            continue;
        };
        // Each child running a MotionCtrl, and the compound skill it is nested in
        // (none: the child is the MotionCtrl, or a primitive running it).
        let ctrls: Vec<(Span, Option<&str>)> = children
            .iter()
            .filter_map(|c| match c {
                Child::Builtin(b) => is_ctrl(b).then_some((b.span, None)),
                Child::Skill { id, span, .. } => holds[id.0 as usize].then(|| {
                    let used = p.skill(*id);
                    let nested = matches!(used.body, SkillBody::Compound { .. });
                    (*span, nested.then_some(used.name.as_str()))
                }),
            })
            .collect();
        let [(first, first_in), (second, second_in), ..] = ctrls.as_slice() else {
            continue;
        };
        let parallel = parallel.name();
        let first_label = match first_in {
            None => "the first".to_string(),
            Some(name) => format!("the first, inside `{name}`"),
        };
        let second_label = match second_in {
            None => format!("a second MotionCtrl in the same {parallel}"),
            Some(name) => format!("a second, inside `{name}`, in the same {parallel}"),
        };
        let help = if first_in.is_none() && second_in.is_none() {
            "one MotionCtrl runs the generator with every branch's contribution; remove the others"
        } else {
            "one MotionCtrl runs the generator with every branch's contribution; under this parallel, use the configuring part of a skill that runs its own MotionCtrl"
        };
        diags.push(
            Diagnostic::warning(
                Code::TwoMotionCtrl,
                format!("`{}` runs {} MotionCtrl side by side", s.name, ctrls.len()),
            )
            .label(*second, second_label)
            .label(*first, first_label)
            .help(help),
        );
    }
}

fn is_ctrl(b: &Builtin) -> bool {
    matches!(b.kind, BuiltinKind::MotionCtrl)
}

/// The parallel under a processor's wrappers, if it is one: its running children
/// all tick in the same tick.
fn parallel_of(p: &Processor) -> Option<&Processor> {
    match p {
        Processor::Parallel | Processor::ParallelFf | Processor::ParallelFs => Some(p),
        Processor::NoFail(inner)
        | Processor::RetryOnFail(inner, _)
        | Processor::Timeout(inner, _) => parallel_of(inner),
        Processor::Serial { .. } | Processor::Selector { .. } => None,
    }
}

/// For each skill, whether a MotionCtrl runs in it or anywhere below it, computed
/// in `finished` order (the cycle search's: every skill after its children).
fn holds_motion_ctrl(p: &Program, finished: &[usize]) -> Vec<bool> {
    let mut holds = vec![false; p.skills.len()];
    for &v in finished {
        let s = &p.skills[v];
        holds[v] = s.builtins().into_iter().any(is_ctrl)
            || child_skills(s).any(|(c, _)| holds[c.0 as usize]);
    }
    holds
}

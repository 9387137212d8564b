//! The steps commands share: a checked file with a root, its world, its executor.
//! Each returns an [`Error`] with the diagnostics that say what went wrong.

use std::path::Path;

use ebt_lang::{Checked, SkillId};

use crate::error::{Diagnostics, Error};

/// `3 errors`, `1 warning`.
fn plural(n: usize, word: &str) -> String {
    format!("{n} {word}{}", if n == 1 { "" } else { "s" })
}

/// Checks a skill file and finds its root.
pub(crate) fn checked_root(
    file: &Path,
    skill: &Option<String>,
    limit: u64,
) -> Result<(Checked, SkillId), Error> {
    let mut checked = ebt_lang::check_path(
        file,
        &ebt_lang::Options {
            skill: skill.clone(),
            max_file_bytes: limit,
        },
    );
    if !checked.is_valid() {
        let summary = format!(
            "{} is not valid: {}, {}",
            file.display(),
            plural(checked.errors(), "error"),
            plural(checked.warnings(), "warning")
        );
        return Err(Error::diagnosed(&mut checked, Some(summary)));
    }
    match checked.program.root {
        Some(root) => Ok((checked, root)),
        None => Err(Error::refused(format!(
            "{} is a library and has no root; pick a skill with `--skill NAME`",
            file.display()
        ))),
    }
}

/// Loads a world file into the checked file's sources, so that its diagnostics render
/// too; `warn_bare` adds the warnings of bare `--set` numbers ([`RunRequest`]'s).
///
/// [`RunRequest`]: crate::RunRequest
pub(crate) fn load_world(
    path: &Path,
    sets: &[String],
    seed: u64,
    limit: u64,
    warn_bare: bool,
    checked: &mut Checked,
) -> Result<ebt_world::World, Error> {
    let world = ebt_world::load(path, sets, seed, limit, &mut checked.sources).map_err(|d| {
        // A `--set` that names nothing in a valid world is the flag's fault, not the file's.
        let summary = if d.iter().all(ebt_world::refuses_a_set) {
            format!(
                "the `--set` values do not apply to the world {}",
                path.display()
            )
        } else {
            format!("the world {} is not valid", path.display())
        };
        checked.diags = d;
        Error::diagnosed(checked, Some(summary))
    })?;
    if warn_bare {
        let file = ebt_lang::FileId(checked.sources.len() as u32 - 1);
        let text = checked.sources.get(file).text.clone();
        checked
            .diags
            .extend(ebt_world::bare_number_warnings(&text, sets));
    }
    Ok(world)
}

/// Expands and grounds the tree under `root` in `world`; with it, the warnings
/// `ebt check --world` would give (the checker's and the world's), their sources
/// taken from `checked`.
pub(crate) fn build_exec(
    checked: &mut Checked,
    root: SkillId,
    world: &ebt_world::World,
) -> Result<(ebt_exec::Executor, Diagnostics), Error> {
    // The world decides what the checker could only suspect.
    checked
        .diags
        .retain(|d| d.code != ebt_lang::Code::UnknownProperty);
    checked
        .diags
        .extend(ebt_exec::world_lint(&checked.program, world));
    let built = match ebt_exec::build(&checked.program, root, world) {
        Ok(exec) => Some(exec),
        Err(d) => {
            checked.diags.extend(d);
            None
        }
    };
    match built {
        Some(exec) if checked.errors() == 0 => Ok((exec, Diagnostics::take(checked))),
        _ => {
            checked.diags.retain(ebt_lang::Diagnostic::is_error);
            let summary = if checked
                .diags
                .iter()
                .all(|d| d.code == ebt_lang::Code::BadSet)
            {
                "the `--set` values do not apply to the tree"
            } else {
                "the tree does not ground in the world"
            };
            Err(Error::diagnosed(checked, Some(summary.into())))
        }
    }
}

/// Builds the runtime for `world`, as `run` steps it and `check --world` only builds
/// it; a world it cannot model is refused at the line of the object (or of the
/// `robot:` block) at fault, with the world's source from `checked`.
pub(crate) fn runtime(
    kind: ebt_sim::RuntimeKind,
    world: &ebt_world::World,
    checked: &mut Checked,
) -> Result<Box<dyn ebt_sim::Runtime>, Error> {
    kind.build(world).map_err(|why| {
        checked.diags.retain(ebt_lang::Diagnostic::is_error);
        checked.diags.push(scene_diagnostic(world, &why));
        Error::diagnosed(checked, Some("the world cannot be simulated".into()))
    })
}

/// A runtime's refusal of a world, at the place in the file it is about.
pub(crate) fn scene_diagnostic(
    world: &ebt_world::World,
    why: &ebt_sim::SceneError,
) -> ebt_lang::Diagnostic {
    use ebt_lang::{Code, Diagnostic};
    use ebt_sim::SceneError as E;
    let at = |name: &str| world.find(name).and_then(|i| world.objects[i].span);
    let (code, help, place, also) = match why {
        E::NoEndEffector => {
            let d = Diagnostic::error(
                Code::MissingEe,
                "the world names no end effector: `robot.ee` is missing",
            )
            .help("name the object the motion generator drives: `robot: { ee: gripper }`");
            return match world.robot_span {
                Some(s) if s.is_empty() => d.label(s, "no `robot:` block names one"),
                Some(s) => d.label(s, "no `ee` in this block"),
                None => d,
            };
        }
        E::EdgeDoesNotFit { object, .. }
        | E::BoreDoesNotFit { object, .. }
        | E::DegenerateWedge { object } => (
            Code::BadShape,
            "make the body fit its object's size",
            (at(object), "this body"),
            None,
        ),
        E::StartsInside { part, body } => (
            Code::BadBody,
            "a held part may touch another body at the start (0.1 mm), not overlap it",
            (at(part), "starts here"),
            at(body).map(|s| (s, "inside this body")),
        ),
        E::JointNeedsBodies { parent, child } => (
            Code::JointBody,
            "a joint connects two objects with a `body`",
            (at(parent), "this joint's parent"),
            at(child).map(|s| (s, "and its child")),
        ),
    };
    let mut d = Diagnostic::error(code, why.to_string()).help(help);
    for (span, label) in place.0.map(|s| (s, place.1)).into_iter().chain(also) {
        d = d.label(span, label);
    }
    d
}

/// Refuses a time limit the run loop could never reach (NaN, infinity: a trial
/// would run until its tree ends) or has passed before it starts (negative).
pub(crate) fn refuse_max_time(max_time: Option<f64>) -> Result<(), Error> {
    match max_time {
        Some(t) if !t.is_finite() || t < 0.0 => Err(Error::refused(format!(
            "max_time {t}: a time limit is a finite number of seconds, 0 or more"
        ))),
        _ => Ok(()),
    }
}

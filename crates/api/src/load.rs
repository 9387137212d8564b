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

/// Loads a world file into the checked file's sources, so that its diagnostics render too.
pub(crate) fn load_world(
    path: &Path,
    sets: &[String],
    seed: u64,
    limit: u64,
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
    let file = ebt_lang::FileId(checked.sources.len() as u32 - 1);
    let text = checked.sources.get(file).text.clone();
    checked
        .diags
        .extend(ebt_world::bare_number_warnings(&text, sets));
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

//! The steps commands share: a checked file with a root, its world, its executor.
//! Each returns an [`Error`] with the diagnostics that say what went wrong.

use std::path::Path;

use ebt_lang::{Checked, SkillId};

use super::error::Error;
use super::output::plural;

/// Checks a skill file and finds its root.
pub(crate) fn checked_root(
    file: &Path,
    skill: &Option<String>,
    limit: u64,
) -> Result<(Checked, SkillId), Error> {
    let checked = ebt_lang::check_path(
        file,
        &ebt_lang::Options {
            skill: skill.clone(),
            max_file_bytes: limit,
        },
    );
    if !checked.is_valid() {
        return Err(Error::diagnosed(
            &checked,
            Some(format!(
                "{} is not valid: {}, {}",
                file.display(),
                plural(checked.errors(), "error"),
                plural(checked.warnings(), "warning")
            )),
        ));
    }
    match checked.program.root {
        Some(root) => Ok((checked, root)),
        None => Err(Error::invalid(format!(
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
    ebt_world::load(path, sets, seed, limit, &mut checked.sources).map_err(|d| {
        checked.diags = d;
        Error::diagnosed(
            checked,
            Some(format!("the world {} is not valid", path.display())),
        )
    })
}

/// Expands and grounds the tree under `root` in `world`.
pub(crate) fn build_exec(
    checked: &mut Checked,
    root: SkillId,
    world: &ebt_world::World,
) -> Result<ebt_exec::Executor, Error> {
    ebt_exec::build(&checked.program, root, world).map_err(|d| {
        checked.diags = d;
        Error::diagnosed(
            checked,
            Some("the tree does not ground in the world".into()),
        )
    })
}

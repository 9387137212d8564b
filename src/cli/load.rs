//! The steps commands share: a checked file with a root, its world, its executor.
//! Each returns an [`Error`] with the diagnostics that say what went wrong.

use std::path::Path;

use ebt_lang::{Checked, SkillId};

use super::error::Error;
use super::output::{plural, print_diagnostics};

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
        // A `--set` that names nothing in a valid world is the flag's fault, not the file's.
        let summary = if d.iter().all(|d| d.code == ebt_lang::Code::BadSet) {
            format!(
                "the `--set` values do not apply to the world {}",
                path.display()
            )
        } else {
            format!("the world {} is not valid", path.display())
        };
        checked.diags = d;
        Error::diagnosed(checked, Some(summary))
    })
}

/// Expands and grounds the tree under `root` in `world`, and prints the warnings
/// `ebt check --world` would (the checker's and the world's) on stderr.
pub(crate) fn build_exec(
    checked: &mut Checked,
    root: SkillId,
    world: &ebt_world::World,
) -> Result<ebt_exec::Executor, Error> {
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
        Some(exec) if checked.errors() == 0 => {
            print_diagnostics(checked);
            checked.diags.clear();
            Ok(exec)
        }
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

/// Reads a sweep result back with the types `ebt sweep` wrote it with: at least one
/// cell, every bin's edges finite.
pub(crate) fn read_sweep(path: &Path, limit: u64) -> Result<ebt_sim::SweepResult, Error> {
    let bad =
        |why: String| Error::invalid(format!("`{}` is not a sweep result: {why}", path.display()));
    let bytes = ebt_lang::read_file(path, limit).map_err(|e| bad(e.to_string()))?;
    let sweep: ebt_sim::SweepResult = serde_json::from_slice(&bytes)
        .map_err(|e| bad(format!("{e} (write it with `ebt sweep --format json`)")))?;
    if sweep.cells.is_empty() {
        return Err(bad("it has no bins".into()));
    }
    if let Some([from, to]) = sweep
        .cells
        .iter()
        .flat_map(|c| c.bounds.iter())
        .find(|[from, to]| !(from.is_finite() && to.is_finite()))
    {
        return Err(bad(format!("a bin's edges are not finite: {from} .. {to}")));
    }
    Ok(sweep)
}

/// The dimension the world file gives `key`, found by asking it: the first unit an
/// override of the key is not refused for (`--set KEY=1mm`); none for a plain number,
/// an unknown key or a world that cannot be read (then the plots stay in SI).
pub(crate) fn key_dimension(world: &Path, key: &str, limit: u64) -> Option<ebt_lang::units::Dim> {
    use ebt_lang::units::Dim;
    const CANDIDATES: [(&str, Dim); 8] = [
        ("m", Dim::LENGTH),
        ("rad", Dim::ANGLE),
        ("N/m", Dim::STIFFNESS),
        ("N", Dim::FORCE),
        ("s", Dim::TIME),
        ("kg", Dim::MASS),
        ("m/s", Dim::VELOCITY),
        ("Hz", Dim::FREQUENCY),
    ];
    let text = String::from_utf8(ebt_lang::read_file(world, limit).ok()?).ok()?;
    let mut sources = ebt_lang::SourceMap::default();
    let file = sources.add(world.display().to_string(), text.clone().into());
    CANDIDATES.iter().find_map(|(unit, dim)| {
        let sets = [format!("{key}=1{unit}")];
        let refused = |d: &ebt_lang::Diagnostic| {
            matches!(d.code, ebt_lang::Code::Dimension | ebt_lang::Code::BadSet)
        };
        match ebt_world::parse(file, &text, &sets) {
            Ok(_) => Some(*dim),
            Err(diags) if !diags.iter().any(refused) => Some(*dim),
            Err(_) => None,
        }
    })
}

//! `ebt check`: skill files parsed and validated, each with every error in one run.

use std::path::PathBuf;

use ebt_lang::{CheckReport, Checked};

use crate::load::scene_diagnostic;

/// What to check.
#[derive(Debug, Clone, Default)]
pub struct CheckRequest {
    /// The skill files, each checked on its own.
    pub files: Vec<PathBuf>,
    /// The root skill, when a file has several candidates.
    pub skill: Option<String>,
    /// A world to ground every object parameter in.
    pub world: Option<PathBuf>,
    /// The runtime whose scene the world must build (what `run --runtime` would
    /// refuse, refused here at its line).
    pub runtime: ebt_sim::RuntimeKind,
    /// The largest input file read, in bytes.
    pub max_file_bytes: u64,
}

/// One file's check.
#[derive(Debug)]
pub struct CheckedFile {
    /// The file's name as given.
    pub name: String,
    /// Its program and every diagnostic, with the sources they point into.
    pub checked: Checked,
    /// The world, when it is what refused the file (its errors are not the skill file's).
    pub refused_world: Option<PathBuf>,
}

impl CheckedFile {
    /// Why the file is refused, as `ebt check` ends its account (after `error: `):
    /// `x.skill is not valid: 2 errors, 0 warnings`; none for a valid file.
    pub fn refusal(&self) -> Option<String> {
        if self.checked.is_valid() {
            return None;
        }
        let what = match &self.refused_world {
            Some(w) => format!("the world {} (given for {})", w.display(), self.name),
            None => self.name.clone(),
        };
        let count = |n: usize, word: &str| format!("{n} {word}{}", if n == 1 { "" } else { "s" });
        Some(format!(
            "{what} is not valid: {}, {}",
            count(self.checked.errors(), "error"),
            count(self.checked.warnings(), "warning")
        ))
    }
}

/// Checks each file of the request, and grounds each valid one in the world if
/// there is one; a file's errors are in its [`CheckedFile`], not an error.
pub fn check(request: &CheckRequest) -> Vec<CheckedFile> {
    let opts = ebt_lang::Options {
        skill: request.skill.clone(),
        max_file_bytes: request.max_file_bytes,
    };
    request
        .files
        .iter()
        .map(|file| grounded(file, ebt_lang::check_path(file, &opts), request))
        .collect()
}

/// The check of `file`, grounded in the request's world if it is valid.
pub(crate) fn grounded(
    file: &std::path::Path,
    mut checked: Checked,
    request: &CheckRequest,
) -> CheckedFile {
    let refused_world = match &request.world {
        Some(w) if checked.is_valid() => ground(&mut checked, w, request).then(|| w.clone()),
        _ => None,
    };
    CheckedFile {
        name: file.display().to_string(),
        checked,
        refused_world,
    }
}

/// Grounds a valid file's program in the world at `path`, its diagnostics added
/// to the file's; true when the world itself was refused.
fn ground(checked: &mut Checked, path: &std::path::Path, request: &CheckRequest) -> bool {
    let limit = request.max_file_bytes;
    match ebt_world::load(path, &[], 0, limit, &mut checked.sources) {
        Ok(world) => {
            // The world decides what the checker could only suspect.
            checked
                .diags
                .retain(|d| d.code != ebt_lang::Code::UnknownProperty);
            checked
                .diags
                .extend(ebt_exec::ground_check(&checked.program, &world));
            // The runtime's scene, built and never stepped: what `run` refuses only
            // once it builds it (a start inside a body) is refused here too.
            match request.runtime.build(&world) {
                Ok(_) => false,
                Err(why) => {
                    checked.diags.push(scene_diagnostic(&world, &why));
                    true
                }
            }
        }
        Err(d) => {
            checked.diags.extend(d);
            true
        }
    }
}

/// The files' accounts as `ebt check --format json` prints them.
pub fn check_report(files: &[CheckedFile]) -> CheckReport {
    let mut report = CheckReport::default();
    for f in files {
        report.add(f.name.clone(), &f.checked);
    }
    report
}

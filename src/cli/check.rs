//! `ebt check FILE... [--world W]`: parse and validate, every error in one run.

use std::path::PathBuf;

use super::OutputFormat;
use super::error::{Error, Exit, Outcome};
use super::output::{plural, print_diagnostics, print_json};

#[derive(clap::Args, Debug)]
pub(crate) struct CheckArgs {
    /// Skill files to check.
    #[arg(required = true)]
    files: Vec<PathBuf>,
    /// The root skill, when a file has several candidates.
    #[arg(long, value_name = "NAME")]
    skill: Option<String>,
    /// Also ground every object parameter in this world file.
    #[arg(long, value_name = "WORLD")]
    world: Option<PathBuf>,
    /// With --world: the runtime whose scene the world must build, as `run --runtime` would.
    #[arg(long, value_enum, default_value_t = ebt_sim::RuntimeKind::Rapier)]
    runtime: ebt_sim::RuntimeKind,
    /// How results are printed on stdout: for people, or one JSON document.
    #[arg(long, value_enum, default_value_t = OutputFormat::Human)]
    pub(crate) format: OutputFormat,
}

pub(crate) fn run(a: &CheckArgs, limit: u64) -> Outcome {
    let files = ebt_api::check(&ebt_api::CheckRequest {
        files: a.files.clone(),
        skill: a.skill.clone(),
        world: a.world.clone(),
        runtime: a.runtime,
        max_file_bytes: limit,
    });
    let all_valid = files.iter().all(|f| f.checked.is_valid());
    match a.format {
        OutputFormat::Human => files.iter().for_each(print_file),
        OutputFormat::Json => print_json(&ebt_api::check_report(&files), true),
    }
    if all_valid {
        Ok(Exit::Success)
    } else {
        Err(Error::reported())
    }
}

/// One file's diagnostics on stderr, then its `ok` line on stdout or its `error` line on stderr.
fn print_file(f: &ebt_api::CheckedFile) {
    let (checked, name) = (&f.checked, &f.name);
    print_diagnostics(&checked.sources, &checked.diags);
    if checked.is_valid() {
        let what = match checked.program.root {
            Some(r) => format!("root `{}`", checked.program.skill(r).name),
            None if checked.program.library => "library".to_string(),
            None => "no root".to_string(),
        };
        let warn = match checked.warnings() {
            0 => String::new(),
            n => format!(", {}", plural(n, "warning")),
        };
        outln!(
            "{name}: ok ({}, {what}{warn})",
            plural(checked.program.skills.len(), "skill")
        );
    } else if let Some(why) = f.refusal() {
        eprintln!("error: {why}");
    }
}

//! `ebt check FILE... [--world W]`: parse and validate, every error in one run.

use std::path::PathBuf;

use ebt_lang::CheckReport;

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
    /// How results are printed on stdout: for people, or one JSON document.
    #[arg(long, value_enum, default_value_t = OutputFormat::Human)]
    pub(crate) format: OutputFormat,
}

pub(crate) fn run(a: &CheckArgs, limit: u64) -> Outcome {
    let opts = ebt_lang::Options {
        skill: a.skill.clone(),
        max_file_bytes: limit,
    };
    let mut report = CheckReport::default();
    let mut all_valid = true;
    for file in &a.files {
        let mut checked = ebt_lang::check_path(file, &opts);
        // The world refused, the summary names it: its errors are not the skill file's.
        let mut refused_world = None;
        if let (Some(w), true) = (&a.world, checked.is_valid()) {
            match ebt_world::load(w, &[], 0, limit, &mut checked.sources) {
                Ok(world) => {
                    // The world decides what the checker could only suspect.
                    checked
                        .diags
                        .retain(|d| d.code != ebt_lang::Code::UnknownProperty);
                    checked
                        .diags
                        .extend(ebt_exec::ground_check(&checked.program, &world));
                }
                Err(d) => {
                    checked.diags.extend(d);
                    refused_world = Some(w);
                }
            }
        }
        let valid = checked.is_valid();
        all_valid &= valid;
        let name = file.display().to_string();
        match a.format {
            OutputFormat::Human => {
                print_diagnostics(&checked);
                if valid {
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
                } else {
                    let what = match refused_world {
                        Some(w) => format!("the world {} (given for {name})", w.display()),
                        None => name.clone(),
                    };
                    eprintln!(
                        "error: {what} is not valid: {}, {}",
                        plural(checked.errors(), "error"),
                        plural(checked.warnings(), "warning")
                    );
                }
            }
            OutputFormat::Json => report.add(name, &checked),
        }
    }
    if a.format == OutputFormat::Json {
        print_json(&report, true);
    }
    if all_valid {
        Ok(Exit::Success)
    } else {
        Err(Error::reported())
    }
}

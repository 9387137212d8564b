//! The command line: clap arguments → a subcommand → an exit code (see `docs/cli.md`).
//!
//! Diagnostics go to stderr, results to stdout. Exit codes: 0 success, 1 the
//! task ran and did not succeed, 2 invalid input or usage.

use std::ffi::OsString;
use std::io::{IsTerminal, Write};
use std::path::PathBuf;

use clap::{Parser, Subcommand, ValueEnum};

use crate::check::{self, Checked};
use crate::diag::{self, Style};
use crate::report;

pub const EXIT_OK: i32 = 0;
pub const EXIT_FAILED: i32 = 1;
pub const EXIT_INVALID: i32 = 2;

#[derive(Parser, Debug)]
#[command(
    name = "ebt",
    version,
    about = "Extended Behavior Trees driving an impedance motion generator"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Parse and validate skill files; report every error in one run.
    Check {
        /// Skill files to check.
        #[arg(required = true)]
        files: Vec<PathBuf>,
        /// The root skill, when a file has several candidates.
        #[arg(long, value_name = "NAME")]
        skill: Option<String>,
        #[arg(long, value_enum, default_value_t = Format::Human)]
        format: Format,
    },
    /// Draw the tree of a skill file (the paper's Fig. 6 as text or Graphviz).
    Tree {
        file: PathBuf,
        /// The root skill to draw from.
        #[arg(long, value_name = "NAME")]
        skill: Option<String>,
        #[arg(long, value_enum, default_value_t = TreeFormat::Ascii)]
        format: TreeFormat,
        /// Levels below this depth are summarised (text format only).
        #[arg(long, value_name = "N", default_value_t = 64)]
        max_depth: usize,
    },
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum Format {
    Human,
    Json,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum TreeFormat {
    Ascii,
    Dot,
}

/// Runs the command line and returns the process exit code.
pub fn main(args: impl IntoIterator<Item = impl Into<OsString> + Clone>) -> i32 {
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            return e.exit_code();
        }
    };
    match cli.command {
        Command::Check {
            files,
            skill,
            format,
        } => cmd_check(&files, skill, format),
        Command::Tree {
            file,
            skill,
            format,
            max_depth,
        } => cmd_tree(&file, skill, format, max_depth),
    }
}

/// Colour only on a terminal, and never when NO_COLOR is set (to anything non-empty).
fn stderr_style() -> Style {
    let no_color = std::env::var_os("NO_COLOR").is_some_and(|v| !v.is_empty());
    Style {
        color: !no_color && std::io::stderr().is_terminal(),
        ..Style::default()
    }
}

fn print_diagnostics(checked: &Checked) {
    let style = stderr_style();
    let mut err = std::io::stderr().lock();
    for d in &checked.diags {
        let _ = write!(err, "{}", diag::render_human(&checked.sources, d, style));
    }
}

fn plural(n: usize, word: &str) -> String {
    format!("{n} {word}{}", if n == 1 { "" } else { "s" })
}

fn cmd_check(files: &[PathBuf], skill: Option<String>, format: Format) -> i32 {
    let opts = check::Options { skill };
    let mut all_valid = true;
    let mut reports = Vec::new();
    let mut diagnostics = Vec::new();
    for file in files {
        let checked = check::check_path(file, &opts);
        let valid = checked.is_valid();
        all_valid &= valid;
        let name = file.display().to_string();
        let root = checked
            .program
            .root
            .map(|r| checked.program.skill(r).name.clone());
        match format {
            Format::Human => {
                print_diagnostics(&checked);
                if valid {
                    let what = match &root {
                        Some(r) => format!("root `{r}`"),
                        None if checked.program.library => "library".to_string(),
                        None => "no root".to_string(),
                    };
                    let warn = match checked.warnings() {
                        0 => String::new(),
                        n => format!(", {}", plural(n, "warning")),
                    };
                    println!(
                        "{name}: ok ({}, {what}{warn})",
                        plural(checked.program.skills.len(), "skill")
                    );
                } else {
                    eprintln!(
                        "error: {name} is not valid: {}, {}",
                        plural(checked.errors(), "error"),
                        plural(checked.warnings(), "warning")
                    );
                }
            }
            Format::Json => {
                diagnostics.extend(
                    checked
                        .diags
                        .iter()
                        .map(|d| diag::to_json(&checked.sources, d)),
                );
                reports.push(serde_json::json!({
                    "file": name,
                    "valid": valid,
                    "skills": checked.program.skills.len(),
                    "root": root,
                    "library": checked.program.library,
                    "errors": checked.errors(),
                    "warnings": checked.warnings(),
                }));
            }
        }
    }
    if format == Format::Json {
        let errors = diagnostics
            .iter()
            .filter(|d| d["severity"] == "error")
            .count();
        let doc = serde_json::json!({
            "valid": all_valid,
            "errors": errors,
            "warnings": diagnostics.len() - errors,
            "files": reports,
            "diagnostics": diagnostics,
        });
        println!(
            "{}",
            serde_json::to_string_pretty(&doc).expect("JSON values always serialise")
        );
    }
    if all_valid { EXIT_OK } else { EXIT_INVALID }
}

fn cmd_tree(
    file: &std::path::Path,
    skill: Option<String>,
    format: TreeFormat,
    max_depth: usize,
) -> i32 {
    let checked = check::check_path(file, &check::Options { skill });
    if !checked.is_valid() {
        print_diagnostics(&checked);
        eprintln!(
            "error: {} is not valid: {}",
            file.display(),
            plural(checked.errors(), "error")
        );
        return EXIT_INVALID;
    }
    let Some(root) = checked.program.root else {
        eprintln!(
            "error: {} is a library and has no root; pick a skill to draw with `--skill NAME`",
            file.display()
        );
        return EXIT_INVALID;
    };
    let text = match format {
        TreeFormat::Ascii => {
            report::tree::ascii(&checked.program, &checked.sources, root, max_depth)
        }
        TreeFormat::Dot => report::tree::dot(&checked.program, &checked.sources, root),
    };
    print!("{text}");
    EXIT_OK
}

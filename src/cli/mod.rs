//! The command line: clap arguments → a command → an exit code (see `docs/cli.md`).
//!
//! Diagnostics go to stderr, results to stdout. Each command is a file over
//! its own arguments, and returns an [`error::Outcome`] that maps to the exit
//! code: 0 success, 1 the task ran and did not succeed, 2 invalid input or usage.

#[macro_use]
mod output;

mod check;
mod compare;
mod curve;
mod enumerate;
mod error;
mod failures;
mod fmt;
mod indices;
mod lsp;
mod map;
mod merge;
mod robot;
mod robustness;
mod run;
mod sweep;
mod sweep_table;
mod tree;

use std::ffi::OsString;

use clap::{Parser, Subcommand, ValueEnum};

use error::{Error, Outcome, exit_code};

#[derive(Parser, Debug)]
#[command(
    name = "ebt",
    version = ebt_api::VERSION,
    about = "Extended Behavior Trees driving an impedance motion generator",
    after_help = "Exit codes: 0 success (warnings allowed); 1 the task ran and did not succeed \
                  (`run`), or `fmt --check` found files to change; 2 invalid input or usage \
                  (a parse or validation error, an unreadable file, a bad flag). See docs/cli.md."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// The largest input file read (skill files, the files they use, worlds, sweep
    /// results), in bytes or with KiB, MiB, GiB: `512MiB`.
    #[arg(long, global = true, value_name = "SIZE", default_value = "256MiB", value_parser = file_size)]
    max_file_size: u64,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Parse and validate skill files; report every error in one run.
    Check(check::CheckArgs),
    /// Execute the root skill against a world, and report the outcome.
    Run(run::RunArgs),
    /// Every motion combination the tree can produce, with merged configuration, overlaps and safety.
    Enumerate(enumerate::EnumerateArgs),
    /// Monte-Carlo: run the tree many times with world values drawn per trial; success rates per bin (per cell of a grid over several keys).
    Sweep(sweep::SweepArgs),
    /// Rewrite skill files in the canonical layout, comments kept (`--check`: only list those that differ).
    Fmt(fmt::FmtArgs),
    /// Serve the Language Server Protocol on stdin and stdout: diagnostics, hover, definitions, completion, symbols, formatting.
    Lsp(lsp::LspArgs),
    /// Draw the tree of a skill file (the paper's Fig. 6 as text or Graphviz).
    Tree(tree::TreeArgs),
    /// Put the shards of a sweep (`sweep --shard I/N`) back together: the whole sweep's result.
    Merge(merge::MergeArgs),
    /// Compare two sweeps of the same trials (another skill or setting) bin by bin: each rate's Wilson interval, the paired difference's interval, McNemar's and Fisher's exact tests.
    Compare(compare::CompareArgs),
    /// Replay a sweep's failed trials and group them by how they ended: what was in force in the last 2 s, still or moving, contacts, the goal's reading; a replay command per group.
    Failures(failures::FailuresArgs),
    /// Draw the success rates of sweeps (`ebt sweep --format json` outputs) as curves in an SVG.
    Curve(curve::CurveArgs),
    /// Draw a sweep over two keys (`ebt sweep --vary A=.. --vary B=..`) as a heat map of the success rate in an SVG.
    Map(map::MapArgs),
    /// Monte-Carlo with every uncertain parameter drawn at once: the success rate, and the share of the outcome each parameter explains (first-order Sobol indices with bootstrap intervals).
    Robustness(robustness::RobustnessArgs),
    /// Draw robustness studies (`ebt robustness --format json`) side by side: each parameter's Sobol index per study, in an SVG.
    Indices(indices::IndicesArgs),
}

impl Command {
    /// The command prints JSON: a refusal is a JSON document too.
    fn json(&self) -> bool {
        let format = match self {
            Command::Check(a) => a.format,
            Command::Run(a) => a.format,
            Command::Enumerate(a) => a.format,
            Command::Sweep(a) => a.format,
            Command::Compare(a) => a.format,
            Command::Failures(a) => a.format,
            Command::Robustness(a) => a.format,
            Command::Tree(_)
            | Command::Fmt(_)
            | Command::Lsp(_)
            | Command::Curve(_)
            | Command::Map(_)
            | Command::Indices(_)
            | Command::Merge(_) => {
                return false;
            }
        };
        format == OutputFormat::Json
    }
}

/// How results are printed on stdout.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum OutputFormat {
    Human,
    Json,
}

/// Runs the command line and returns the process exit code.
pub(crate) fn main(args: impl IntoIterator<Item = impl Into<OsString> + Clone>) -> i32 {
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            return e.exit_code();
        }
    };
    let json = cli.command.json();
    let limit = cli.max_file_size;
    let outcome = match cli.command {
        Command::Check(a) => check::run(&a, limit),
        Command::Run(a) => on_big_stack(move || run::run(&a, limit)),
        Command::Enumerate(a) => on_big_stack(move || enumerate::run(&a, limit)),
        Command::Sweep(a) => sweep::run(&a, limit),
        Command::Fmt(a) => fmt::run(&a, limit),
        Command::Lsp(a) => lsp::run(&a),
        Command::Tree(a) => tree::run(&a, limit),
        Command::Compare(a) => compare::run(&a, limit),
        Command::Failures(a) => failures::run(&a, limit),
        Command::Curve(a) => curve::run(&a, limit),
        Command::Map(a) => map::run(&a, limit),
        Command::Merge(a) => merge::run(&a, limit),
        Command::Robustness(a) => robustness::run(&a, limit),
        Command::Indices(a) => indices::run(&a, limit),
    };
    exit_code(outcome, json)
}

/// A `--max-file-size`: bytes, or a number with KiB, MiB or GiB.
fn file_size(text: &str) -> Result<u64, String> {
    let t = text.trim();
    let (digits, unit) = t.split_at(t.find(|c: char| !c.is_ascii_digit()).unwrap_or(t.len()));
    let factor: u64 = match unit.trim() {
        "" | "B" => 1,
        "KiB" => 1 << 10,
        "MiB" => 1 << 20,
        "GiB" => 1 << 30,
        other => {
            return Err(format!(
                "unknown size unit `{other}`; write bytes, KiB, MiB or GiB"
            ));
        }
    };
    digits
        .parse::<u64>()
        .ok()
        .and_then(|n| n.checked_mul(factor))
        .filter(|n| *n > 0)
        .ok_or_else(|| format!("`{text}` is not a size: write `256MiB` or a number of bytes"))
}

/// A `--max-time`: a non-negative time, in seconds or with a unit (`5s`, `500ms`).
fn seconds(text: &str) -> Result<f64, String> {
    let (t, dim) = ebt_world::parse_quantity(text).map_err(|e| e.to_string())?;
    if dim.is_some_and(|d| d != ebt_lang::units::Dim::TIME) {
        return Err(format!(
            "`{text}` is not a time; write seconds, `5s` or `500ms`"
        ));
    }
    if !t.is_finite() || t < 0.0 {
        return Err(format!(
            "a time limit is a non-negative number of seconds, not {text}"
        ));
    }
    Ok(t)
}

/// Runs a command on the library's big-stack thread ([`ebt_api::big_stack`]): deep
/// trees are ticked and analysed recursively, and must not overflow the main stack.
fn on_big_stack(f: impl FnOnce() -> Outcome + Send + 'static) -> Outcome {
    match ebt_api::big_stack().spawn(f) {
        Ok(h) => h
            .join()
            .unwrap_or_else(|_| Err(Error::invalid("the command stopped unexpectedly"))),
        Err(e) => Err(Error::invalid(format!("cannot start: {e}"))),
    }
}

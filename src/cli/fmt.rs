//! `ebt fmt FILE... [--check]`: rewrite skill files in the canonical layout.

use std::path::PathBuf;

use ebt_api::FmtOutcome;

use super::error::{Error, Exit, Outcome};
use super::output::print_diagnostics;

#[derive(clap::Args, Debug)]
pub(crate) struct FmtArgs {
    /// Skill files to format in place; `-` reads standard input and writes the result to standard output.
    #[arg(required = true)]
    files: Vec<PathBuf>,
    /// Change nothing: list the files whose layout differs, and exit 1 if there are any.
    #[arg(long)]
    check: bool,
}

pub(crate) fn run(a: &FmtArgs, limit: u64) -> Outcome {
    let files = ebt_api::fmt(&ebt_api::FmtRequest {
        files: a.files.clone(),
        check: a.check,
        max_file_bytes: limit,
    });
    let (mut refused, mut differ) = (0usize, 0usize);
    for f in &files {
        let name = &f.name;
        match &f.outcome {
            FmtOutcome::Unreadable(why) => eprintln!("error: cannot read `{name}`: {why}"),
            FmtOutcome::DoesNotParse(e) => {
                print_diagnostics(&e.sources, &e.diags);
                eprintln!("error: {name} was not formatted: it does not parse");
            }
            FmtOutcome::Done => {}
            FmtOutcome::Differs => outln!("{name}"),
            FmtOutcome::Stdin(formatted) => out!("{formatted}"),
            FmtOutcome::Unwritable(why) => eprintln!("error: cannot write `{name}`: {why}"),
        }
        match &f.outcome {
            FmtOutcome::Unreadable(_) | FmtOutcome::DoesNotParse(_) | FmtOutcome::Unwritable(_) => {
                refused += 1;
            }
            FmtOutcome::Differs => differ += 1,
            FmtOutcome::Done | FmtOutcome::Stdin(_) => {}
        }
    }
    if refused > 0 {
        Err(Error::reported())
    } else if differ > 0 {
        eprintln!(
            "{differ} of {} files would be reformatted by `ebt fmt`",
            a.files.len()
        );
        Ok(Exit::Failed)
    } else {
        Ok(Exit::Success)
    }
}

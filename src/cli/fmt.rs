//! `ebt fmt FILE... [--check]`: rewrite skill files in the canonical layout.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use super::error::{Error, Exit, Outcome};
use super::output::stderr_style;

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
    let (mut refused, mut differ) = (0usize, 0usize);
    for file in &a.files {
        let stdin = file.as_os_str() == "-";
        let name = if stdin {
            "<stdin>".to_string()
        } else {
            file.display().to_string()
        };
        let bytes = match read(file, stdin, limit) {
            Ok(b) => b,
            Err(why) => {
                eprintln!("error: cannot read `{name}`: {why}");
                refused += 1;
                continue;
            }
        };
        let formatted = match ebt_lang::format(&name, &bytes) {
            Ok(text) => text,
            Err(e) => {
                let style = stderr_style();
                for d in &e.diags {
                    eprint!("{}", ebt_lang::render_human(&e.sources, d, style));
                }
                eprintln!("error: {name} was not formatted: it does not parse");
                refused += 1;
                continue;
            }
        };
        let same = formatted.as_bytes() == bytes.as_slice();
        if a.check {
            if !same {
                differ += 1;
                outln!("{name}");
            }
        } else if stdin {
            out!("{formatted}");
        } else if !same && let Err(why) = replace(file, &formatted) {
            eprintln!("error: cannot write `{name}`: {why}");
            refused += 1;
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

fn read(file: &Path, stdin: bool, limit: u64) -> Result<Vec<u8>, String> {
    if !stdin {
        return ebt_lang::read_file(file, limit).map_err(|e| e.to_string());
    }
    let mut bytes = Vec::new();
    std::io::stdin()
        .take(limit.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(|e| e.to_string())?;
    if bytes.len() as u64 > limit {
        return Err(format!(
            "it is larger than {limit} bytes (see --max-file-size)"
        ));
    }
    Ok(bytes)
}

/// Writes beside the file, then renames over it: an interrupted write leaves the old file whole.
fn replace(file: &Path, text: &str) -> std::io::Result<()> {
    let mut tmp = file.as_os_str().to_owned();
    tmp.push(".ebt-fmt");
    let tmp = PathBuf::from(tmp);
    let mut f = std::fs::File::create(&tmp)?;
    f.write_all(text.as_bytes())?;
    f.sync_all()?;
    if let Ok(meta) = std::fs::metadata(file) {
        std::fs::set_permissions(&tmp, meta.permissions())?;
    }
    std::fs::rename(&tmp, file)
}

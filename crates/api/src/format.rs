//! `ebt fmt`: skill files rewritten in the canonical layout.

use std::fmt;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

/// What to format.
#[derive(Debug, Clone, Default)]
pub struct FmtRequest {
    /// The skill files, formatted in place; `-` is standard input (its result is
    /// returned, not written).
    pub files: Vec<PathBuf>,
    /// Change nothing: only say which files' layout differs.
    pub check: bool,
    /// The largest input read, in bytes.
    pub max_file_bytes: u64,
}

/// One file of an `ebt fmt`.
#[derive(Debug)]
pub struct FmtFile {
    /// The name diagnostics and messages give it (`<stdin>` for standard input).
    pub name: String,
    /// What became of it.
    pub outcome: FmtOutcome,
}

/// What became of a file.
#[derive(Debug)]
pub enum FmtOutcome {
    /// It could not be read.
    Unreadable(ReadFailure),
    /// It does not parse, so it was left as it is.
    DoesNotParse(ebt_lang::FormatError),
    /// Its layout is the canonical one (or, without `check`, it was rewritten to it).
    Done,
    /// With `check`: its layout differs.
    Differs,
    /// Standard input, formatted (without `check`).
    Stdin(String),
    /// It could not be written.
    Unwritable(std::io::Error),
}

/// Why an input could not be read.
#[derive(Debug)]
pub enum ReadFailure {
    /// A file.
    File(ebt_lang::ReadError),
    /// Standard input.
    Stdin(std::io::Error),
    /// Standard input is larger than the limit, in bytes.
    StdinTooLarge(u64),
}

impl fmt::Display for ReadFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReadFailure::File(e) => e.fmt(f),
            ReadFailure::Stdin(e) => e.fmt(f),
            ReadFailure::StdinTooLarge(limit) => {
                write!(f, "it is larger than {limit} bytes (see --max-file-size)")
            }
        }
    }
}

/// Formats each file of the request in turn; each one's outcome, in order.
pub fn fmt(request: &FmtRequest) -> Vec<FmtFile> {
    request
        .files
        .iter()
        .map(|file| {
            let stdin = file.as_os_str() == "-";
            let name = if stdin {
                "<stdin>".to_string()
            } else {
                file.display().to_string()
            };
            let outcome = format_one(file, &name, stdin, request);
            FmtFile { name, outcome }
        })
        .collect()
}

/// Reads, formats and (unless checking or reading standard input) rewrites one file.
fn format_one(file: &Path, name: &str, stdin: bool, request: &FmtRequest) -> FmtOutcome {
    let bytes = match read(file, stdin, request.max_file_bytes) {
        Ok(b) => b,
        Err(why) => return FmtOutcome::Unreadable(why),
    };
    let formatted = match ebt_lang::format(name, &bytes) {
        Ok(text) => text,
        Err(e) => return FmtOutcome::DoesNotParse(e),
    };
    let same = formatted.as_bytes() == bytes.as_slice();
    if request.check {
        if same {
            FmtOutcome::Done
        } else {
            FmtOutcome::Differs
        }
    } else if stdin {
        FmtOutcome::Stdin(formatted)
    } else if !same && let Err(why) = replace(file, &formatted) {
        FmtOutcome::Unwritable(why)
    } else {
        FmtOutcome::Done
    }
}

fn read(file: &Path, stdin: bool, limit: u64) -> Result<Vec<u8>, ReadFailure> {
    if !stdin {
        return ebt_lang::read_file(file, limit).map_err(ReadFailure::File);
    }
    let mut bytes = Vec::new();
    std::io::stdin()
        .take(limit.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(ReadFailure::Stdin)?;
    if bytes.len() as u64 > limit {
        return Err(ReadFailure::StdinTooLarge(limit));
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

//! Loading a skill file and every file it `use`s: bytes read, checked to be
//! UTF-8, registered in a [`SourceMap`], and parsed (again only where it changed
//! when a [`Reparse`] saw the last version).

use std::path::{Path, PathBuf};
use std::sync::Arc;

use super::ast;
use super::parser::parse;
use super::reparse::Reparse;
use crate::code::Code;
use crate::diag::{Diagnostic, FileId, SourceMap, Span};
use crate::read::ReadError;

/// A skill file and every file it uses, parsed.
#[derive(Debug, Default)]
pub struct Loaded {
    pub(crate) sources: SourceMap,
    /// In load order; the first is the entry file.
    pub files: Vec<(FileId, ast::File)>,
    /// The syntax diagnostics.
    pub diags: Vec<Diagnostic>,
}

/// Loads `path` and, transitively, every file named by a `use`; each file once.
pub fn load(path: &Path) -> Loaded {
    load_limited(path, crate::read::MAX_FILE_BYTES)
}

/// [`load`], refusing any file larger than `max_bytes`.
pub fn load_limited(path: &Path, max_bytes: u64) -> Loaded {
    load_from(path, None, max_bytes, None)
}

/// [`load`] of a file whose text is being edited: `text` stands for `path`'s
/// contents, and the files it `use`s are read from disk (an editor's buffer).
pub fn load_edited(path: &Path, text: &[u8], max_bytes: u64) -> Loaded {
    load_from(path, Some(text), max_bytes, None)
}

/// [`load_edited`] (or [`load_str`] of `name`, without a path) of the next version
/// of a text `last` saw: it is parsed again only from the first item an edit
/// touched to the first one after it that starts where it did. The files it
/// `use`s are read and parsed in full.
pub fn reload(path: Option<&Path>, name: &str, text: &[u8], last: &mut Reparse) -> Loaded {
    match path {
        Some(path) => load_from(path, Some(text), crate::read::MAX_FILE_BYTES, Some(last)),
        None => load_text(name, text, Some(last)),
    }
}

fn load_from(
    path: &Path,
    mut entry: Option<&[u8]>,
    max_bytes: u64,
    mut last: Option<&mut Reparse>,
) -> Loaded {
    let mut loaded = Loaded::default();
    let mut seen: Vec<PathBuf> = Vec::new();
    let mut queue: Vec<(PathBuf, String, Option<Span>)> =
        vec![(path.to_path_buf(), path.display().to_string(), None)];
    while let Some((path, name, used_at)) = queue.pop() {
        let key = std::fs::canonicalize(&path).unwrap_or_else(|_| path.clone());
        if seen.contains(&key) {
            continue;
        }
        seen.push(key);
        let read = match entry.take() {
            Some(text) => Ok(text.to_vec()),
            None => crate::read::read_file(&path, max_bytes),
        };
        let text = match read {
            Ok(bytes) => bytes,
            Err(why) => {
                let mut d =
                    Diagnostic::error(Code::Unreadable, format!("cannot read `{name}`: {why}"));
                if let Some(at) = used_at {
                    d = d.label(at, "used here");
                    if matches!(&why, ReadError::Io(e) if e.kind() == std::io::ErrorKind::NotFound)
                    {
                        d = d.help("the path is relative to the file that uses it");
                    }
                }
                loaded.diags.push(d);
                continue;
            }
        };
        let (id, text) = add_source(&mut loaded, name, text);
        // The entry file is the first one loaded.
        let last = last.take();
        let Some(text) = text else {
            if let Some(last) = last {
                last.forget();
            }
            continue;
        };
        let (file, diags) = match last {
            Some(last) => last.parse(id, &text),
            None => parse(id, &text),
        };
        loaded.diags.extend(diags);
        let dir = path.parent().unwrap_or(Path::new(""));
        // Pushed in reverse so that uses load in the order they are written.
        for u in file.uses.iter().rev() {
            let target = dir.join(&u.path);
            queue.push((target.clone(), target.display().to_string(), Some(u.span)));
        }
        loaded.files.push((id, file));
    }
    loaded
}

/// Parses text that did not come from a file (tests, fuzzing, stdin); `use` is not followed.
pub fn load_str(name: &str, bytes: &[u8]) -> Loaded {
    load_text(name, bytes, None)
}

/// One text without a file, parsed again where it changed if `last` saw its last version.
fn load_text(name: &str, bytes: &[u8], last: Option<&mut Reparse>) -> Loaded {
    let mut loaded = Loaded::default();
    let (id, text) = add_source(&mut loaded, name.to_string(), bytes.to_vec());
    let (file, diags) = match (text, last) {
        (Some(text), Some(last)) => last.parse(id, &text),
        (Some(text), None) => parse(id, &text),
        (None, last) => {
            if let Some(last) = last {
                last.forget();
            }
            return loaded;
        }
    };
    loaded.diags.extend(diags);
    loaded.files.push((id, file));
    loaded
}

/// Registers a file's text; text that is not UTF-8 is registered lossily and reported.
fn add_source(loaded: &mut Loaded, name: String, bytes: Vec<u8>) -> (FileId, Option<Arc<str>>) {
    match String::from_utf8(bytes) {
        Ok(text) => {
            let text: Arc<str> = text.into();
            (loaded.sources.add(name, text.clone()), Some(text))
        }
        Err(e) => {
            let at = e.utf8_error().valid_up_to();
            let lossy: Arc<str> = String::from_utf8_lossy(e.as_bytes()).into();
            let id = loaded.sources.add(name, lossy);
            loaded.diags.push(
                Diagnostic::error(Code::NotUtf8, "the file is not UTF-8 text")
                    .label(
                        Span::new(id, at, at + '\u{FFFD}'.len_utf8()),
                        "this byte is not valid UTF-8",
                    )
                    .help("skill files are UTF-8 text; is this the right file?"),
            );
            (id, None)
        }
    }
}

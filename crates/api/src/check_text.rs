//! `ebt check` of text held in memory (a notebook cell, an editor's buffer).

use std::path::Path;

use crate::check::{CheckRequest, CheckedFile, grounded};

/// Checks `text` as if it were the file `name` (the files it `use`s are read
/// relative to `name`'s folder), and grounds it in the request's world as
/// [`check`](crate::check()) does; the request's `files` are not read.
pub fn check_text(name: &Path, text: &[u8], request: &CheckRequest) -> CheckedFile {
    let opts = ebt_lang::Options {
        skill: request.skill.clone(),
        max_file_bytes: request.max_file_bytes,
    };
    grounded(name, ebt_lang::check_edited(name, text, &opts), request)
}

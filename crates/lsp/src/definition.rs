//! Go to definition: a child or `exec:` target to its skill (in this file or a
//! `use`d one), a parameter's use to its declaration, a `use` to its file.

use std::path::{Path, PathBuf};

use crate::analysis::Analysis;
use crate::find::Hit;

/// Where a definition is: the file (its name in the source map, or a path) and byte range.
pub(crate) enum Target {
    /// A range of a file the analysis read.
    InSource {
        file: String,
        start: usize,
        end: usize,
    },
    /// The start of a file on disk.
    File(PathBuf),
}

pub(crate) fn of(hit: &Hit, a: &Analysis, doc_dir: Option<&Path>) -> Option<Target> {
    let sources = &a.checked.sources;
    let in_source = |span: ebt_lang::Span| Target::InSource {
        file: sources.get(span.file()).name().to_string(),
        start: span.range().start,
        end: span.range().end,
    };
    match hit {
        Hit::Skill(name) => {
            let s = a.checked.program.skills.iter().find(|s| s.name == *name)?;
            // The declaration's name, found in its text.
            let file = sources.get(s.span.file());
            let decl = &file.text[s.span.range()];
            let at = s.span.range().start + find_word(decl, name).unwrap_or(0);
            Some(Target::InSource {
                file: file.name().to_string(),
                start: at,
                end: at + name.len(),
            })
        }
        Hit::Param { decl, name } => {
            let p = decl.params.iter().find(|p| p.name.text == *name)?;
            Some(in_source(p.name.span()))
        }
        Hit::Binding { callee, name } => {
            let s = a
                .checked
                .program
                .skills
                .iter()
                .find(|s| s.name == *callee)?;
            Some(in_source(s.params.iter().find(|p| p.name == *name)?.span))
        }
        Hit::Use(path) => Some(Target::File(doc_dir.unwrap_or(Path::new("")).join(path))),
        _ => None,
    }
}

/// The offset of `word` as a whole word in `text`.
fn find_word(text: &str, word: &str) -> Option<usize> {
    let is_ident = |c: char| c.is_alphanumeric() || c == '_';
    text.match_indices(word).map(|(i, _)| i).find(|&i| {
        let before = text[..i].chars().next_back().is_none_or(|c| !is_ident(c));
        let after = text[i + word.len()..]
            .chars()
            .next()
            .is_none_or(|c| !is_ident(c));
        before && after
    })
}

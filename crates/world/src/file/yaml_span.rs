//! Positions in the YAML text: serde-saphyr's locations and errors as our spans and diagnostics.

use super::*;

pub(super) fn yaml_error(file: FileId, text: &str, e: &serde_saphyr::Error) -> Diagnostic {
    use serde_saphyr::MessageFormatter;
    let message = serde_saphyr::UserMessageFormatter
        .format_message(e)
        .into_owned();
    let mut d = Diagnostic::error(Code::WorldFile, message.clone());
    if let Some(loc) = e.location() {
        let at = span_of(file, text, &loc);
        d = d.label(at, "here");
    }
    if let Some(rest) = message.strip_prefix("unknown field `") {
        // serde's message: unknown field `positon`, expected one of `id`, `type`, ...
        let (word, rest) = rest.split_once('`').unwrap_or((rest, ""));
        let keys: Vec<&str> = rest.split('`').skip(1).step_by(2).collect();
        d = d.help(
            ebt_lang::did_you_mean(word, keys)
                .unwrap_or_else(|| "see docs/world.md for the keys a world file may have".into()),
        );
    }
    d
}

/// Our span of a YAML location: its byte range, or the line and column when no range is known.
pub(super) fn span_of(file: FileId, text: &str, loc: &Location) -> Span {
    let sp = loc.span();
    if let (Some(start), Some(len)) = (sp.byte_offset(), sp.byte_len()) {
        let start = (start as usize).min(text.len());
        return Span::new(file, start, (start + len.max(1) as usize).min(text.len()));
    }
    let (line, col) = (loc.line() as usize, loc.column() as usize);
    let start: usize = text
        .split_inclusive('\n')
        .take(line.saturating_sub(1))
        .map(str::len)
        .sum();
    let start = (start + col.saturating_sub(1)).min(text.len());
    Span::new(file, start, (start + 1).min(text.len()))
}

//! One document checked as `ebt check` would: the checker's diagnostics (same
//! codes and spans), and with a world, the world's verdicts. The world is the
//! one a `# world: PATH` comment at the top of the file names (relative to the
//! file), else the server's `world` setting.

use std::path::{Path, PathBuf};

use ebt_lang::{
    Checked, Code, Diagnostic, DiagnosticReport, FileId, Reparse, Severity, Span, ast, check,
    reload,
};
use lsp_types as lsp;

use crate::lines::Lines;

/// What the server knows of a document after its last change.
pub(crate) struct Analysis {
    pub(crate) checked: Checked,
    /// This document's syntax tree (the declarations that parsed).
    pub(crate) ast: ast::File,
    /// The world the document is checked against, if one is named and valid.
    pub(crate) world: Option<ebt_world::World>,
    /// Diagnostics by the name of the file they point into (this document's first).
    pub(crate) diagnostics: Vec<(String, Vec<lsp::Diagnostic>)>,
}

/// The world a document names on one of its first comment lines: `# world: ../worlds/block.yaml`.
pub(crate) fn named_world(text: &str) -> Option<(&str, usize)> {
    let mut at = 0;
    for line in text.split_inclusive('\n') {
        let t = line.trim();
        if !t.starts_with('#') && !t.is_empty() {
            return None;
        }
        if let Some(rest) = t.strip_prefix('#').map(str::trim_start)
            && let Some(path) = rest.strip_prefix("world:")
        {
            return Some((path.trim(), at + line.find("world:").unwrap_or(0)));
        }
        at += line.len();
    }
    None
}

/// Checks `text`, the contents of the document `name` (its file `path`, if it has
/// one), parsing again only what changed since the version `last` saw.
pub(crate) fn analyse(
    name: &str,
    path: Option<&Path>,
    text: &str,
    setting: Option<&Path>,
    last: &mut Reparse,
) -> Analysis {
    let loaded = reload(path, name, text.as_bytes(), last);
    let ast = loaded
        .files
        .iter()
        .find(|(id, _)| *id == FileId(0))
        .map(|(_, f)| f.clone())
        .unwrap_or_default();
    let mut checked = check(loaded, &ebt_lang::Options::default());
    let named = named_world(text);
    let world_path: Option<PathBuf> = match (named, path) {
        (Some((w, _)), Some(p)) => Some(p.parent().unwrap_or(Path::new("")).join(w)),
        (Some((w, _)), None) => Some(PathBuf::from(w)),
        (None, _) => setting.map(Path::to_path_buf),
    };
    let mut world = None;
    if let Some(w) = world_path
        && checked.is_valid()
    {
        match ebt_world::load(&w, &[], 0, ebt_lang::MAX_FILE_BYTES, &mut checked.sources) {
            Ok(loaded) => {
                // The world decides what the checker could only suspect.
                checked.diags.retain(|d| d.code != Code::UnknownProperty);
                checked
                    .diags
                    .extend(ebt_exec::ground_check(&checked.program, &loaded));
                world = Some(loaded);
            }
            Err(diags) => {
                let blame = Diagnostic::error(
                    Code::WorldFile,
                    format!("the world {} is not valid", w.display()),
                );
                let blame = match named {
                    Some((_, at)) => blame.label(
                        Span::new(
                            FileId(0),
                            at,
                            text[at..].find('\n').map_or(text.len(), |e| at + e),
                        ),
                        "named here",
                    ),
                    None => blame,
                };
                checked
                    .diags
                    .push(blame.help("its own diagnostics are shown in the world file"));
                checked.diags.extend(diags);
            }
        }
    }
    let diagnostics = convert(&checked);
    Analysis {
        checked,
        ast,
        world,
        diagnostics,
    }
}

/// The checker's diagnostics as LSP's, grouped by file.
fn convert(checked: &Checked) -> Vec<(String, Vec<lsp::Diagnostic>)> {
    let files: Vec<(&str, &str, Lines)> = (0..checked.sources.len())
        .map(|i| {
            let f = checked.sources.get(FileId(i as u32));
            (f.name(), &*f.text, Lines::new(&f.text))
        })
        .collect();
    let mut out: Vec<(String, Vec<lsp::Diagnostic>)> = files
        .iter()
        .take(1)
        .map(|(name, ..)| (name.to_string(), Vec::new()))
        .collect();
    for d in &checked.diags {
        let report = DiagnosticReport::new(&checked.sources, d);
        // A diagnostic without a place (a world file that cannot be read) is shown at the top.
        let (file, range) = match &report.place {
            Some(p) => match files.iter().find(|f| f.0 == p.file) {
                Some((_, text, lines)) => {
                    let start = p.offset as usize;
                    (p.file.clone(), lines.range(text, start, start + p.length))
                }
                None => (p.file.clone(), lsp::Range::default()),
            },
            None => (
                files.first().map_or(String::new(), |f| f.0.to_string()),
                lsp::Range::default(),
            ),
        };
        let mut message = report.message.clone();
        if let Some(help) = &report.help {
            message.push_str("\nhelp: ");
            message.push_str(help);
        }
        for l in report.labels.iter().skip(1) {
            message.push_str(&format!(
                "\n{}:{}: {}",
                l.place.line, l.place.column, l.message
            ));
        }
        let diag = lsp::Diagnostic {
            range,
            severity: Some(match report.severity {
                Severity::Error => lsp::DiagnosticSeverity::ERROR,
                Severity::Warning => lsp::DiagnosticSeverity::WARNING,
            }),
            code: Some(lsp::NumberOrString::String(report.code.clone())),
            source: Some("ebt".into()),
            message,
            ..Default::default()
        };
        match out.iter_mut().find(|(f, _)| *f == file) {
            Some((_, list)) => list.push(diag),
            None => out.push((file, vec![diag])),
        }
    }
    out
}

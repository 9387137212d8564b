//! The document's outline: each skill and primitive, with its parameters.

use ebt_lang::ast;
use lsp_types::{DocumentSymbol, SymbolKind};

use crate::lines::Lines;

/// One symbol per declaration of `file`, its parameters as children.
#[allow(deprecated)] // `DocumentSymbol::deprecated` must still be written.
pub(crate) fn outline(file: &ast::File, text: &str, lines: &Lines) -> Vec<DocumentSymbol> {
    let range = |s: ebt_lang::Span| lines.range(text, s.range().start, s.range().end);
    file.decls
        .iter()
        .map(|d| {
            let params = d
                .params
                .iter()
                .map(|p| DocumentSymbol {
                    name: p.name.text.to_string(),
                    detail: Some(match &p.kind {
                        ast::ParamKind::Object { ty, .. } => ty.text.to_string(),
                        ast::ParamKind::Value(_) => "value".into(),
                    }),
                    kind: SymbolKind::FIELD,
                    tags: None,
                    deprecated: None,
                    range: range(p.name.span()),
                    selection_range: range(p.name.span()),
                    children: None,
                })
                .collect();
            DocumentSymbol {
                name: d.name.text.to_string(),
                detail: d.ty.as_ref().map(|t| t.text.to_string()),
                kind: match d.kind {
                    ast::DeclKind::Skill => SymbolKind::CLASS,
                    ast::DeclKind::Primitive => SymbolKind::FUNCTION,
                },
                tags: None,
                deprecated: None,
                range: range(d.span()),
                selection_range: range(d.name.span()),
                children: Some(params),
            }
        })
        .collect()
}

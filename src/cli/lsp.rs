//! `ebt lsp`: the language server on standard input and output (docs/editors.md).

use super::error::{Error, Exit, Outcome};

#[derive(clap::Args, Debug)]
pub(crate) struct LspArgs {}

pub(crate) fn run(_: &LspArgs) -> Outcome {
    ebt_lsp::stdio()
        .map(|()| Exit::Success)
        .map_err(|e| Error::invalid(format!("the language server stopped: {e}")))
}

//! `ebt lsp`: the language server on standard input and output (docs/editors.md).

use super::error::{Error, Exit, Outcome};

#[derive(clap::Args, Debug)]
pub(crate) struct LspArgs {}

/// Exit 0 after `shutdown` and `exit`, 1 on `exit` without `shutdown` (as the
/// protocol asks), 2 when standard input or output fails.
pub(crate) fn run(_: &LspArgs) -> Outcome {
    match ebt_lsp::stdio() {
        Ok(ebt_lsp::Stopped::AfterShutdown) => Ok(Exit::Success),
        Ok(ebt_lsp::Stopped::WithoutShutdown) => Ok(Exit::Failed),
        Err(e) => Err(Error::invalid(format!("the language server stopped: {e}"))),
    }
}

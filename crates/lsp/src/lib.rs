//! `ebt lsp`: a language server for skill files over stdio, synchronous (no
//! async runtime): the checker's own diagnostics on open and change, hover, go
//! to definition, completion, document symbols and formatting (`ebt fmt`).
//!
//! A document is checked against a world when one of its first comment lines
//! names it (`# world: ../worlds/block.yaml`, relative to the file) or the
//! client's `initializationOptions` give `{"world": "PATH"}`.
//!
//! ```no_run
//! let (conn, threads) = lsp_server::Connection::stdio();
//! ebt_lsp::serve(&conn).unwrap();
//! drop(conn);
//! threads.join().unwrap();
//! ```

mod analysis;
mod completion;
mod definition;
mod find;
mod hover;
mod lines;
mod server;
mod symbols;

use lsp_types as lsp;

/// Why the server stopped other than by the client's `shutdown` and `exit`.
#[derive(Debug)]
pub enum ServerError {
    /// The client broke the protocol (no `initialize` first, a closed channel).
    Protocol(lsp_server::ProtocolError),
    /// A message could not be sent: the client went away.
    Send(String),
    /// A notification's parameters are not what the method takes.
    Params(serde_json::Error),
    /// Reading or writing standard input or output failed.
    Io(std::io::Error),
}

impl std::fmt::Display for ServerError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ServerError::Protocol(e) => write!(f, "protocol error: {e}"),
            ServerError::Send(e) => write!(f, "cannot send to the client: {e}"),
            ServerError::Params(e) => write!(f, "invalid parameters: {e}"),
            ServerError::Io(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for ServerError {}

impl From<lsp_server::ProtocolError> for ServerError {
    fn from(e: lsp_server::ProtocolError) -> Self {
        ServerError::Protocol(e)
    }
}

impl From<serde_json::Error> for ServerError {
    fn from(e: serde_json::Error) -> Self {
        ServerError::Params(e)
    }
}

impl<T> From<crossbeam_channel::SendError<T>> for ServerError {
    fn from(e: crossbeam_channel::SendError<T>) -> Self {
        ServerError::Send(e.to_string())
    }
}

/// What the server can do, as `initialize` answers.
fn capabilities() -> lsp::ServerCapabilities {
    lsp::ServerCapabilities {
        text_document_sync: Some(lsp::TextDocumentSyncCapability::Options(
            lsp::TextDocumentSyncOptions {
                open_close: Some(true),
                change: Some(lsp::TextDocumentSyncKind::FULL),
                save: Some(lsp::TextDocumentSyncSaveOptions::Supported(true)),
                ..Default::default()
            },
        )),
        hover_provider: Some(lsp::HoverProviderCapability::Simple(true)),
        definition_provider: Some(lsp::OneOf::Left(true)),
        completion_provider: Some(lsp::CompletionOptions {
            trigger_characters: Some(["(", "[", ":", " ", "\""].map(String::from).to_vec()),
            ..Default::default()
        }),
        document_symbol_provider: Some(lsp::OneOf::Left(true)),
        document_formatting_provider: Some(lsp::OneOf::Left(true)),
        ..Default::default()
    }
}

/// Serves one client on `conn` until it asks to shut down.
pub fn serve(conn: &lsp_server::Connection) -> Result<(), ServerError> {
    let caps = serde_json::to_value(capabilities())?;
    let init = conn.initialize(caps)?;
    let init: lsp::InitializeParams = serde_json::from_value(init)?;
    server::Server::new(conn, &init).run()
}

/// Serves a client on standard input and output (`ebt lsp`).
pub fn stdio() -> Result<(), ServerError> {
    let (conn, threads) = lsp_server::Connection::stdio();
    serve(&conn)?;
    drop(conn);
    threads.join().map_err(ServerError::Io)
}

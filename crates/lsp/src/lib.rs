//! `ebt lsp`: a language server for skill files over stdio, synchronous (no
//! async runtime): the checker's own diagnostics on open and change, hover, go
//! to definition, completion, document symbols and formatting (`ebt fmt`).
//!
//! A document is checked against a world when one of its first comment lines
//! names it (`# world: ../worlds/block.yaml`, relative to the file) or the
//! client's `initializationOptions` give `{"world": "PATH"}`.
//!
//! ```
//! let input = b"Content-Length: 17\r\n\r\n{\"method\":\"exit\"}";
//! let mut output = Vec::new();
//! let stopped = ebt_lsp::serve_io(&input[..], &mut output).unwrap();
//! assert_eq!(stopped.exit_code(), 1, "exit without shutdown");
//! ```

mod analysis;
mod completion;
mod definition;
mod find;
mod hover;
mod jsonrpc;
mod lines;
mod server;
mod session;
mod symbols;
mod transport;

use std::io::{BufRead, BufWriter, Write};

use lsp_types as lsp;

/// How the server stopped: what `ebt lsp` exits with.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stopped {
    /// `exit` (or the end of the input) after `shutdown`: exit code 0.
    AfterShutdown,
    /// `exit` (or the end of the input) without `shutdown`: exit code 1.
    WithoutShutdown,
}

impl Stopped {
    /// The exit code the protocol asks for.
    pub fn exit_code(self) -> u8 {
        match self {
            Stopped::AfterShutdown => 0,
            Stopped::WithoutShutdown => 1,
        }
    }
}

/// Why the server stopped other than by the client's `exit` or the end of its input.
#[derive(Debug)]
pub enum ServerError {
    /// A message could not be sent: the client went away.
    Send(String),
    /// Reading or writing the stream failed.
    Io(std::io::Error),
}

impl std::fmt::Display for ServerError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ServerError::Send(e) => write!(f, "cannot send to the client: {e}"),
            ServerError::Io(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for ServerError {}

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

/// Serves one client on `conn` (a client in the same process) until it sends
/// `exit` or closes its channel.
pub fn serve(conn: &lsp_server::Connection) -> Result<Stopped, ServerError> {
    session::serve(&mut transport::Channels(conn))
}

/// Serves one client on a byte stream framed by `Content-Length` headers, as
/// standard input and output carry it, until it sends `exit` or `input` ends.
/// A malformed message is answered with a JSON-RPC error and the server reads on.
pub fn serve_io(input: impl BufRead, output: impl Write) -> Result<Stopped, ServerError> {
    session::serve(&mut transport::Stream::new(input, output))
}

/// Serves a client on standard input and output (`ebt lsp`).
pub fn stdio() -> Result<Stopped, ServerError> {
    let stdout = std::io::stdout();
    serve_io(std::io::stdin().lock(), BufWriter::new(stdout.lock()))
}

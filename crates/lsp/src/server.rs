//! The server loop: documents opened and changed (full text), requests
//! answered from the last analysis, diagnostics published after every change.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use lsp_server::{Notification, Request, Response};
use lsp_types as lsp;
use lsp_types::notification::Notification as _;

use ebt_lang::Reparse;

use crate::analysis::{Analysis, analyse};
use crate::lines::Lines;
use crate::{completion, definition, find, hover, symbols};

struct Document {
    uri: lsp::Uri,
    /// Its name in the analysis' source map: its path, or its URI.
    name: String,
    text: String,
    lines: Lines,
    /// The file it is, when its URI is a `file:` one.
    path: Option<PathBuf>,
    analysis: Analysis,
    /// Its last parse, so that the next version is parsed again only where it changed.
    reparse: Reparse,
}

pub(crate) struct Server {
    docs: HashMap<String, Document>,
    /// The world of documents that name none (`initializationOptions.world`).
    world: Option<PathBuf>,
    /// Files other than a document that its last analysis published diagnostics for.
    published: HashMap<String, Vec<String>>,
    /// The notifications to send once the message at hand is handled.
    outbox: Vec<Notification>,
}

fn path_of(uri: &lsp::Uri) -> Option<PathBuf> {
    url::Url::parse(uri.as_str()).ok()?.to_file_path().ok()
}

fn uri_of(path: &Path) -> Option<lsp::Uri> {
    let abs = std::path::absolute(path).ok()?;
    url::Url::from_file_path(abs).ok()?.as_str().parse().ok()
}

impl Server {
    pub(crate) fn new(init: &lsp::InitializeParams) -> Server {
        let world = init
            .initialization_options
            .as_ref()
            .and_then(|o| o.get("world"))
            .and_then(|w| w.as_str())
            .map(PathBuf::from);
        Server {
            docs: HashMap::new(),
            world,
            published: HashMap::new(),
            outbox: Vec::new(),
        }
    }

    pub(crate) fn take_outbox(&mut self) -> Vec<Notification> {
        std::mem::take(&mut self.outbox)
    }

    /// Handles a notification; one whose parameters do not fit its method is
    /// told to the client's log (a notification is never answered).
    pub(crate) fn notification(&mut self, n: Notification) {
        let method = n.method.clone();
        if let Err(e) = self.document_notification(n) {
            self.outbox.push(log_error(format!(
                "`{method}` ignored: invalid parameters: {e}"
            )));
        }
    }

    fn document_notification(&mut self, n: Notification) -> Result<(), serde_json::Error> {
        use lsp::notification::*;
        match n.method.as_str() {
            DidOpenTextDocument::METHOD => {
                let p: lsp::DidOpenTextDocumentParams = serde_json::from_value(n.params)?;
                self.update(p.text_document.uri, p.text_document.text);
            }
            DidChangeTextDocument::METHOD => {
                let p: lsp::DidChangeTextDocumentParams = serde_json::from_value(n.params)?;
                // Full synchronisation: the last change holds the whole text.
                if let Some(change) = p.content_changes.into_iter().last() {
                    self.update(p.text_document.uri, change.text);
                }
            }
            DidSaveTextDocument::METHOD => {
                let p: lsp::DidSaveTextDocumentParams = serde_json::from_value(n.params)?;
                let key = p.text_document.uri.as_str().to_string();
                if let Some(text) = self.docs.get(&key).map(|d| d.text.clone()) {
                    self.update(p.text_document.uri, text);
                }
            }
            DidCloseTextDocument::METHOD => {
                let p: lsp::DidCloseTextDocumentParams = serde_json::from_value(n.params)?;
                self.docs.remove(p.text_document.uri.as_str());
                self.publish(p.text_document.uri, Vec::new());
            }
            _ => {}
        }
        Ok(())
    }

    /// Analyses the document's new text and publishes its diagnostics.
    fn update(&mut self, uri: lsp::Uri, text: String) {
        let key = uri.as_str().to_string();
        let path = path_of(&uri);
        let name = path
            .as_ref()
            .map_or_else(|| key.clone(), |p| p.display().to_string());
        // Taken, not removed: the document stays until its new version replaces it.
        let mut reparse = self
            .docs
            .get_mut(&key)
            .map(|d| std::mem::take(&mut d.reparse))
            .unwrap_or_default();
        let analysis = analyse(
            &name,
            path.as_deref(),
            &text,
            self.world.as_deref(),
            &mut reparse,
        );
        let uri_key = uri.clone();
        let mut others = Vec::new();
        for (file, diags) in &analysis.diagnostics {
            if *file == name {
                self.publish(uri_key.clone(), diags.clone());
            } else if let Some(u) = uri_of(Path::new(file)) {
                others.push(u.as_str().to_string());
                self.publish(u, diags.clone());
            }
        }
        // A file that had diagnostics from this document's last analysis and has none now.
        for old in self.published.remove(&key).unwrap_or_default() {
            if !others.contains(&old)
                && let Ok(u) = old.parse()
            {
                self.publish(u, Vec::new());
            }
        }
        self.published.insert(key.clone(), others);
        let lines = Lines::new(&text);
        self.docs.insert(
            key,
            Document {
                uri,
                name,
                text,
                lines,
                path,
                analysis,
                reparse,
            },
        );
    }

    fn publish(&mut self, uri: lsp::Uri, diagnostics: Vec<lsp::Diagnostic>) {
        let params = lsp::PublishDiagnosticsParams {
            uri,
            diagnostics,
            version: None,
        };
        let n = Notification::new(
            lsp::notification::PublishDiagnostics::METHOD.to_string(),
            params,
        );
        self.outbox.push(n);
    }

    pub(crate) fn request(&self, req: Request) -> Response {
        use lsp::request::*;
        let id = req.id.clone();
        let result = match req.method.as_str() {
            HoverRequest::METHOD => self.with_position(req, |doc, offset| {
                let (hit, span) = find::at(&doc.analysis.ast, offset)?;
                let text = hover::text(
                    &hit,
                    &doc.analysis.checked.program,
                    doc.analysis.world.as_ref(),
                )?;
                Some(lsp::Hover {
                    contents: lsp::HoverContents::Markup(lsp::MarkupContent {
                        kind: lsp::MarkupKind::Markdown,
                        value: text,
                    }),
                    range: Some(
                        doc.lines
                            .range(&doc.text, span.range().start, span.range().end),
                    ),
                })
            }),
            GotoDefinition::METHOD => self.with_position(req, |doc, offset| {
                let (hit, _) = find::at(&doc.analysis.ast, offset)?;
                let dir = doc.path.as_deref().and_then(Path::parent);
                let location = match definition::of(&hit, &doc.analysis, dir)? {
                    definition::Target::File(p) => {
                        lsp::Location::new(uri_of(&p)?, lsp::Range::default())
                    }
                    definition::Target::InSource { file, start, end } => {
                        let sources = &doc.analysis.checked.sources;
                        let f = (0..sources.len())
                            .map(|i| sources.get(ebt_lang::FileId(i as u32)))
                            .find(|f| f.name() == file)?;
                        let range = Lines::new(&f.text).range(&f.text, start, end);
                        let uri = if file == doc.name {
                            doc.uri.clone()
                        } else {
                            uri_of(Path::new(&file))?
                        };
                        lsp::Location::new(uri, range)
                    }
                };
                Some(lsp::GotoDefinitionResponse::Scalar(location))
            }),
            Completion::METHOD => self.with_position(req, |doc, offset| {
                Some(lsp::CompletionResponse::Array(completion::items(
                    &doc.text,
                    offset,
                    &doc.analysis,
                )))
            }),
            DocumentSymbolRequest::METHOD => self.with_document(req, |doc| {
                Some(lsp::DocumentSymbolResponse::Nested(symbols::outline(
                    &doc.analysis.ast,
                    &doc.text,
                    &doc.lines,
                )))
            }),
            Formatting::METHOD => self.with_document(req, |doc| {
                let formatted = ebt_lang::format(&doc.name, doc.text.as_bytes()).ok()?;
                let end = doc.lines.position(&doc.text, doc.text.len());
                Some(vec![lsp::TextEdit::new(
                    lsp::Range::new(lsp::Position::new(0, 0), end),
                    formatted,
                )])
            }),
            _ => Err(Response::new_err(
                id.clone(),
                lsp_server::ErrorCode::MethodNotFound as i32,
                format!("`{}` is not supported", req.method),
            )),
        };
        match result {
            Ok(value) => Response::new_ok(id, value),
            Err(e) => e,
        }
    }

    /// Answers a request about a position of an open document (`null` when there is nothing).
    fn with_position<T: serde::Serialize>(
        &self,
        req: Request,
        f: impl FnOnce(&Document, usize) -> Option<T>,
    ) -> Result<serde_json::Value, Response> {
        let p: lsp::TextDocumentPositionParams = match serde_json::from_value(req.params.clone()) {
            Ok(p) => p,
            Err(e) => return Err(invalid(&req, &e)),
        };
        let Some(doc) = self.docs.get(p.text_document.uri.as_str()) else {
            return Ok(serde_json::Value::Null);
        };
        let offset = doc.lines.offset(&doc.text, p.position);
        Ok(serde_json::to_value(f(doc, offset)).unwrap_or_default())
    }

    /// Answers a request about a whole open document.
    fn with_document<T: serde::Serialize>(
        &self,
        req: Request,
        f: impl FnOnce(&Document) -> Option<T>,
    ) -> Result<serde_json::Value, Response> {
        #[derive(serde::Deserialize)]
        #[serde(rename_all = "camelCase")]
        struct Params {
            text_document: lsp::TextDocumentIdentifier,
        }
        let p: Params = match serde_json::from_value(req.params.clone()) {
            Ok(p) => p,
            Err(e) => return Err(invalid(&req, &e)),
        };
        let Some(doc) = self.docs.get(p.text_document.uri.as_str()) else {
            return Ok(serde_json::Value::Null);
        };
        Ok(serde_json::to_value(f(doc)).unwrap_or_default())
    }
}

/// A message for the client's log.
fn log_error(message: String) -> Notification {
    Notification::new(
        lsp::notification::LogMessage::METHOD.to_string(),
        lsp::LogMessageParams {
            typ: lsp::MessageType::ERROR,
            message,
        },
    )
}

fn invalid(req: &Request, e: &serde_json::Error) -> Response {
    Response::new_err(
        req.id.clone(),
        lsp_server::ErrorCode::InvalidParams as i32,
        format!("invalid `{}` parameters: {e}", req.method),
    )
}

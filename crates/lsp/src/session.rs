//! The protocol's lifecycle around the server: requests before `initialize`
//! are refused (-32002), `shutdown` then `exit` ends it with 0, `exit` without
//! `shutdown` with 1; after `shutdown` every request is refused (-32600). A
//! notification is never answered, whatever its parameters.

use lsp_server::{ErrorCode, Message, Request, Response};
use lsp_types as lsp;

use crate::jsonrpc::{Incoming, Outgoing};
use crate::server::Server;
use crate::transport::Transport;
use crate::{ServerError, Stopped};

enum Phase {
    /// Before `initialize`.
    Waiting,
    Running(Box<Server>),
    /// After `shutdown`.
    ShutDown,
}

/// Serves one client over `transport` until it sends `exit` or its input ends.
pub(crate) fn serve(transport: &mut dyn Transport) -> Result<Stopped, ServerError> {
    let mut phase = Phase::Waiting;
    while let Some(message) = transport.receive()? {
        match message {
            Incoming::Request(r) => {
                let (next, response) = request(phase, r);
                phase = next;
                send_outbox(&mut phase, transport)?;
                transport.send(Outgoing::Message(Message::Response(response)))?;
            }
            Incoming::Notification(n) if n.method == "exit" => return Ok(stopped(&phase)),
            Incoming::Notification(n) => {
                if let Phase::Running(server) = &mut phase {
                    server.notification(n);
                }
                send_outbox(&mut phase, transport)?;
            }
            Incoming::Response => {}
            Incoming::Unidentified(e) => transport.send(Outgoing::Unidentified(e))?,
        }
    }
    // The client went away: as an `exit`.
    Ok(stopped(&phase))
}

fn stopped(phase: &Phase) -> Stopped {
    match phase {
        Phase::ShutDown => Stopped::AfterShutdown,
        _ => Stopped::WithoutShutdown,
    }
}

/// Sends what the server has to say (diagnostics, log messages).
fn send_outbox(phase: &mut Phase, transport: &mut dyn Transport) -> Result<(), ServerError> {
    if let Phase::Running(server) = phase {
        for n in server.take_outbox() {
            transport.send(Outgoing::Message(Message::Notification(n)))?;
        }
    }
    Ok(())
}

/// The phase after a request, and the request's one response.
fn request(phase: Phase, r: Request) -> (Phase, Response) {
    let refuse = |phase, code: ErrorCode, why: &str| {
        let message = format!("`{}`: {why}", r.method);
        let response = Response::new_err(r.id.clone(), code as i32, message);
        (phase, response)
    };
    match (phase, r.method.as_str()) {
        (Phase::Waiting, "initialize") => initialize(r),
        (Phase::Waiting, _) => refuse(
            Phase::Waiting,
            ErrorCode::ServerNotInitialized,
            "the server is not initialized",
        ),
        (p @ Phase::Running(_), "initialize") => {
            refuse(p, ErrorCode::InvalidRequest, "the server is initialized")
        }
        (Phase::Running(_), "shutdown") => (
            Phase::ShutDown,
            Response::new_ok(r.id, serde_json::Value::Null),
        ),
        (Phase::Running(server), _) => {
            let response = server.request(r);
            (Phase::Running(server), response)
        }
        (Phase::ShutDown, _) => refuse(
            Phase::ShutDown,
            ErrorCode::InvalidRequest,
            "the server is shut down",
        ),
    }
}

fn initialize(r: Request) -> (Phase, Response) {
    match serde_json::from_value::<lsp::InitializeParams>(r.params) {
        Ok(init) => {
            let result = lsp::InitializeResult {
                capabilities: crate::capabilities(),
                server_info: Some(lsp::ServerInfo {
                    name: "ebt".into(),
                    version: Some(env!("CARGO_PKG_VERSION").into()),
                }),
            };
            let server = Server::new(&init);
            (
                Phase::Running(Box::new(server)),
                Response::new_ok(r.id, result),
            )
        }
        Err(e) => (
            Phase::Waiting,
            Response::new_err(
                r.id,
                ErrorCode::InvalidParams as i32,
                format!("invalid `initialize` parameters: {e}"),
            ),
        ),
    }
}

//! A message body read as JSON-RPC: a request, a notification, a response (the
//! server sends no requests, so it drops them), or an error to answer with a
//! null id: JSON that does not parse (-32700), or JSON that is no message (-32600).

use lsp_server::{ErrorCode, Message, Notification, Request, ResponseError};
use serde::Serialize;
use serde_json::Value;

/// What a message body is.
pub(crate) enum Incoming {
    Request(Request),
    Notification(Notification),
    /// A response to a request the server never sent.
    Response,
    /// The body cannot be answered by id: the error to answer with id null.
    Unidentified(ResponseError),
}

/// What the server writes.
pub(crate) enum Outgoing {
    Message(Message),
    /// An error about a body whose id could not be read.
    Unidentified(ResponseError),
}

/// An error response with id null, as JSON-RPC 2.0 answers a body it cannot read.
#[derive(Serialize)]
pub(crate) struct UnidentifiedReply<'a> {
    jsonrpc: &'static str,
    id: (),
    error: &'a ResponseError,
}

impl<'a> UnidentifiedReply<'a> {
    pub(crate) fn new(error: &'a ResponseError) -> UnidentifiedReply<'a> {
        UnidentifiedReply {
            jsonrpc: "2.0",
            id: (),
            error,
        }
    }
}

pub(crate) fn error(code: ErrorCode, message: String) -> ResponseError {
    ResponseError {
        code: code as i32,
        message,
        data: None,
    }
}

/// Reads one message body.
pub(crate) fn incoming(body: &[u8]) -> Incoming {
    let value: Value = match serde_json::from_slice(body) {
        Ok(v) => v,
        Err(e) => {
            return Incoming::Unidentified(error(
                ErrorCode::ParseError,
                format!("the message is not JSON: {e}"),
            ));
        }
    };
    classify(value)
}

/// A JSON value as a message: by its `method` and `id` members.
fn classify(value: Value) -> Incoming {
    let invalid = |why: &str| {
        Incoming::Unidentified(error(
            ErrorCode::InvalidRequest,
            format!("not a JSON-RPC message: {why}"),
        ))
    };
    let Some(fields) = value.as_object() else {
        return invalid("not an object (batches are not part of the protocol)");
    };
    match (fields.get("method"), fields.contains_key("id")) {
        (Some(Value::String(_)), true) => match serde_json::from_value(value) {
            Ok(r) => Incoming::Request(r),
            Err(_) => invalid("its `id` is neither an integer nor a string"),
        },
        (Some(Value::String(_)), false) => match serde_json::from_value(value) {
            Ok(n) => Incoming::Notification(n),
            Err(e) => invalid(&e.to_string()),
        },
        (Some(_), _) => invalid("its `method` is not a string"),
        (None, true) if fields.contains_key("result") || fields.contains_key("error") => {
            Incoming::Response
        }
        (None, _) => invalid("it has no `method`"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn code(body: &str) -> Option<i32> {
        match incoming(body.as_bytes()) {
            Incoming::Unidentified(e) => Some(e.code),
            _ => None,
        }
    }

    #[test]
    fn bodies_are_classified_by_method_and_id() {
        assert!(matches!(
            incoming(br#"{"jsonrpc":"2.0","id":"a","method":"x"}"#),
            Incoming::Request(_)
        ));
        assert!(matches!(
            incoming(br#"{"jsonrpc":"2.0","method":"x"}"#),
            Incoming::Notification(_)
        ));
        assert!(matches!(
            incoming(br#"{"jsonrpc":"2.0","id":3,"result":null}"#),
            Incoming::Response
        ));
        assert_eq!(code("{"), Some(-32700));
        assert_eq!(code("\u{fffd}"), Some(-32700));
        for body in [
            "null",
            "[1]",
            r#"{"id":null,"method":"x"}"#,
            r#"{"method":3}"#,
            r#"{"id":{}}"#,
        ] {
            assert_eq!(code(body), Some(-32600), "{body}");
        }
    }

    #[test]
    fn an_unidentified_reply_has_id_null() {
        let e = error(ErrorCode::ParseError, "no".into());
        let v = serde_json::to_value(UnidentifiedReply::new(&e)).unwrap_or_default();
        assert_eq!(v["id"], Value::Null);
        assert!(v.as_object().is_some_and(|o| o.contains_key("id")));
        assert_eq!(v["error"]["code"], -32700);
    }
}

//! `ebt lsp` as a process, driven over its standard input and output: the
//! protocol's lifecycle (exit codes), and the JSON-RPC errors a broken message
//! gets (docs/editors.md). The features are tested in process by crates/lsp/tests.

use std::io::{Read, Write};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use serde_json::{Value, json};

use crate::binary::root;

/// One message's body framed as the protocol sends it.
fn framed(body: &str) -> Vec<u8> {
    format!("Content-Length: {}\r\n\r\n{body}", body.len()).into_bytes()
}

fn message(v: &Value) -> Vec<u8> {
    framed(&v.to_string())
}

fn request(id: i64, method: &str, params: Value) -> Vec<u8> {
    message(&json!({"jsonrpc": "2.0", "id": id, "method": method, "params": params}))
}

fn notification(method: &str, params: Value) -> Vec<u8> {
    message(&json!({"jsonrpc": "2.0", "method": method, "params": params}))
}

/// `initialize` (id 1) and `initialized`.
fn start() -> Vec<u8> {
    let mut input = request(1, "initialize", json!({"capabilities": {}}));
    input.extend(notification("initialized", json!({})));
    input
}

/// `shutdown` (id 99) and `exit`.
fn stop() -> Vec<u8> {
    let mut input = message(&json!({"jsonrpc": "2.0", "id": 99, "method": "shutdown"}));
    input.extend(message(&json!({"jsonrpc": "2.0", "method": "exit"})));
    input
}

/// The messages of a framed stream.
fn messages(mut out: &[u8]) -> Vec<Value> {
    let mut all = Vec::new();
    while !out.is_empty() {
        let text = String::from_utf8_lossy(out);
        let head = text
            .find("\r\n\r\n")
            .expect("a header ends with an empty line");
        let len: usize = text[..head]
            .strip_prefix("Content-Length: ")
            .and_then(|l| l.parse().ok())
            .unwrap_or_else(|| panic!("a Content-Length header: {:?}", &text[..head]));
        let body = &out[head + 4..head + 4 + len];
        all.push(serde_json::from_slice(body).expect("the server writes JSON"));
        out = &out[head + 4 + len..];
    }
    all
}

/// Runs `ebt lsp` on `input` (stdin closed after it), killed after 20 s: its exit
/// code and the messages it wrote.
fn lsp(input: Vec<u8>) -> (i32, Vec<Value>) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_ebt"))
        .arg("lsp")
        .current_dir(root())
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    // A server that stops reading must not block the test on a full pipe.
    let writer = std::thread::spawn(move || {
        let _ = stdin.write_all(&input);
    });
    let mut stdout = child.stdout.take().unwrap();
    let reader = std::thread::spawn(move || {
        let mut out = Vec::new();
        let _ = stdout.read_to_end(&mut out);
        out
    });
    let started = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if started.elapsed() > Duration::from_secs(20) {
            child.kill().unwrap();
            panic!("ebt lsp hangs");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    writer.join().unwrap();
    let out = reader.join().unwrap();
    (status.code().expect("exits with a code"), messages(&out))
}

/// The responses among `messages` (those with an `id` and no `method`).
fn responses(messages: &[Value]) -> Vec<&Value> {
    messages
        .iter()
        .filter(|m| m.get("method").is_none())
        .collect()
}

fn response(messages: &[Value], id: &Value) -> Value {
    let all: Vec<_> = responses(messages)
        .into_iter()
        .filter(|m| m["id"] == *id)
        .collect();
    assert_eq!(all.len(), 1, "one response to {id}: {messages:?}");
    all[0].clone()
}

#[test]
fn exit_after_shutdown_is_0_and_without_it_1() {
    let mut input = start();
    input.extend(stop());
    let (code, out) = lsp(input);
    assert_eq!(code, 0, "{out:?}");
    assert_eq!(response(&out, &json!(99))["result"], Value::Null);

    let mut input = start();
    input.extend(notification("exit", Value::Null));
    let (code, out) = lsp(input);
    assert_eq!(code, 1, "exit without shutdown: {out:?}");

    // The client went away (end of input) without shutting the server down.
    let (code, _) = lsp(start());
    assert_eq!(code, 1);
}

#[test]
fn malformed_json_gets_a_parse_error_and_the_server_goes_on() {
    let mut input = start();
    input.extend(framed(r#"{"jsonrpc": "2.0", "id": 5, "method": "#));
    input.extend(request(
        2,
        "textDocument/documentSymbol",
        json!({"textDocument": {"uri": "untitled:a.skill"}}),
    ));
    input.extend(stop());
    let (code, out) = lsp(input);
    assert_eq!(code, 0, "{out:?}");
    let parse = response(&out, &Value::Null);
    assert_eq!(parse["error"]["code"], -32700, "{parse}");
    assert_eq!(response(&out, &json!(2))["result"], Value::Null);
    assert_eq!(response(&out, &json!(99))["result"], Value::Null);
}

#[test]
fn json_that_is_no_message_is_an_invalid_request() {
    for body in [
        "42",
        "[]",
        r#"{"jsonrpc": "2.0", "id": 7}"#,
        r#"{"id": 1.5, "method": "shutdown"}"#,
    ] {
        let mut input = start();
        input.extend(framed(body));
        input.extend(stop());
        let (code, out) = lsp(input);
        assert_eq!(code, 0, "{body}: {out:?}");
        let invalid = response(&out, &Value::Null);
        assert_eq!(invalid["error"]["code"], -32600, "{body}: {invalid}");
    }
}

#[test]
fn an_unknown_method_is_32601_and_wrong_params_32602() {
    let mut input = start();
    input.extend(request(2, "textDocument/unheardOf", json!({})));
    input.extend(request(3, "textDocument/hover", json!({"x": 1})));
    input.extend(request(4, "textDocument/documentSymbol", json!(5)));
    input.extend(request(5, "textDocument/formatting", Value::Null));
    input.extend(stop());
    let (code, out) = lsp(input);
    assert_eq!(code, 0, "{out:?}");
    assert_eq!(response(&out, &json!(2))["error"]["code"], -32601);
    for id in 3..=5 {
        assert_eq!(response(&out, &json!(id))["error"]["code"], -32602, "{id}");
    }
}

#[test]
fn notifications_never_get_a_response_even_with_wrong_params() {
    let mut input = start();
    input.extend(notification(
        "textDocument/didOpen",
        json!({"textDocument": 3}),
    ));
    input.extend(notification("textDocument/didChange", json!(null)));
    input.extend(notification("$/cancelRequest", json!({"id": 2})));
    input.extend(notification("workspace/unheardOf", json!({})));
    input.extend(notification(
        "textDocument/didOpen",
        json!({"textDocument": {"uri": "untitled:a.skill", "languageId": "ebt", "version": 1, "text": "skill a {"}}),
    ));
    input.extend(stop());
    let (code, out) = lsp(input);
    assert_eq!(
        code, 0,
        "the server goes on after a notification it cannot read: {out:?}"
    );
    let ids: Vec<_> = responses(&out).iter().map(|r| r["id"].clone()).collect();
    assert_eq!(ids, [json!(1), json!(99)], "{out:?}");
    assert!(
        out.iter()
            .any(|m| m["method"] == "textDocument/publishDiagnostics"
                && m["params"]["uri"] == "untitled:a.skill"),
        "the document after the broken ones is checked: {out:?}"
    );
}

#[test]
fn before_initialize_a_request_is_refused_and_after_shutdown_too() {
    let mut input = request(1, "textDocument/hover", json!({}));
    input.extend(request(2, "initialize", json!({"capabilities": {}})));
    input.extend(notification("initialized", json!({})));
    input.extend(request(3, "shutdown", Value::Null));
    input.extend(request(
        4,
        "textDocument/documentSymbol",
        json!({"textDocument": {"uri": "untitled:a.skill"}}),
    ));
    input.extend(notification("exit", Value::Null));
    let (code, out) = lsp(input);
    assert_eq!(code, 0, "{out:?}");
    assert_eq!(response(&out, &json!(1))["error"]["code"], -32002);
    assert!(response(&out, &json!(2))["result"]["capabilities"].is_object());
    assert_eq!(response(&out, &json!(3))["result"], Value::Null);
    assert_eq!(response(&out, &json!(4))["error"]["code"], -32600);
}

#![no_main]
//! The language server's message loop fed a random sequence of JSON-RPC
//! messages (Content-Length framed), in memory: valid and invalid JSON, broken
//! frames, the methods it supports with fitting or random parameters, and
//! document texts from the shipped skills, mutated or random. No input may
//! panic or hang it; what it writes is well framed JSON-RPC; every request
//! before `exit` is answered exactly once, and every unreadable body or frame
//! with an error of id null.

use libfuzzer_sys::arbitrary::{Result, Unstructured};
use libfuzzer_sys::fuzz_target;
use serde_json::{Value, json};

const SKILLS: [&str; 5] = [
    include_str!("../../skills/insert.skill"),
    include_str!("../../skills/insert_a.skill"),
    include_str!("../../skills/guarded_search.skill"),
    include_str!("../../skills/screwing.skill"),
    include_str!("../../tests/integration/corpus/unknown_child.skill"),
];

const URIS: [&str; 4] = [
    "untitled:a.skill",
    "untitled:b.skill",
    "file:///nonexistent/ebt-fuzz/c.skill",
    "not a uri",
];

const REQUESTS: [&str; 8] = [
    "initialize",
    "shutdown",
    "textDocument/hover",
    "textDocument/definition",
    "textDocument/completion",
    "textDocument/documentSymbol",
    "textDocument/formatting",
    "workspace/unheardOf",
];

const NOTIFICATIONS: [&str; 7] = [
    "initialized",
    "textDocument/didOpen",
    "textDocument/didChange",
    "textDocument/didSave",
    "textDocument/didClose",
    "$/cancelRequest",
    "workspace/unheardOf",
];

/// The input the server reads, and what it must answer.
#[derive(Default)]
struct Script {
    input: Vec<u8>,
    /// The ids of the requests before `exit`.
    requests: Vec<Value>,
    /// Bodies and frames that must get an error with id null.
    unreadable: usize,
}

impl Script {
    fn frame(&mut self, body: &[u8]) {
        self.input
            .extend(format!("Content-Length: {}\r\n\r\n", body.len()).as_bytes());
        self.input.extend(body);
    }
}

fn text(u: &mut Unstructured) -> Result<String> {
    let mut t = u.choose(&SKILLS)?.to_string();
    match u.int_in_range(0..=3)? {
        0 => {}
        1 => t.truncate(t.floor_char_boundary(u.int_in_range(0..=t.len())?)),
        2 => {
            let at = t.floor_char_boundary(u.int_in_range(0..=t.len())?);
            let junk: String = u.arbitrary()?;
            t.insert_str(at, &junk);
        }
        _ => t = u.arbitrary()?,
    }
    Ok(t)
}

fn position(u: &mut Unstructured) -> Result<Value> {
    let small = u.arbitrary::<bool>()?;
    let (line, character): (u32, u32) = if small {
        (u.int_in_range(0..=60)?, u.int_in_range(0..=80)?)
    } else {
        (u.arbitrary()?, u.arbitrary()?)
    };
    Ok(json!({"line": line, "character": character}))
}

/// Parameters that fit `method`, or a random JSON value.
fn params(u: &mut Unstructured, method: &str) -> Result<Value> {
    if u.ratio(1, 8)? {
        return random_value(u, 3);
    }
    let uri = *u.choose(&URIS)?;
    let doc = json!({"uri": uri});
    Ok(match method {
        "initialize" => {
            let world = concat!(env!("CARGO_MANIFEST_DIR"), "/../worlds/block.yaml");
            let options = if u.arbitrary()? {
                json!({"world": world})
            } else {
                Value::Null
            };
            json!({"capabilities": {}, "initializationOptions": options})
        }
        "textDocument/hover" | "textDocument/definition" | "textDocument/completion" => {
            json!({"textDocument": doc, "position": position(u)?})
        }
        "textDocument/didOpen" => json!({"textDocument":
            {"uri": uri, "languageId": "ebt", "version": 1, "text": text(u)?}}),
        "textDocument/didChange" => json!({"textDocument": {"uri": uri, "version": 2},
            "contentChanges": [{"text": text(u)?}]}),
        "$/cancelRequest" => json!({"id": u.int_in_range(0..=20)?}),
        "shutdown" => Value::Null,
        _ => json!({"textDocument": doc, "options": {"tabSize": 4, "insertSpaces": true}}),
    })
}

fn random_value(u: &mut Unstructured, depth: u32) -> Result<Value> {
    Ok(match u.int_in_range(0..=6)? {
        0 => Value::Null,
        1 => json!(u.arbitrary::<bool>()?),
        2 => json!(u.arbitrary::<i64>()?),
        3 => json!(u.arbitrary::<f64>()?),
        4 => json!(u.arbitrary::<String>()?),
        5 if depth > 0 => Value::Array(
            (0..u.int_in_range(0..=3)?)
                .map(|_| random_value(u, depth - 1))
                .collect::<Result<_>>()?,
        ),
        _ if depth > 0 => {
            let mut o = serde_json::Map::new();
            for _ in 0..u.int_in_range(0..=3)? {
                let key = if u.arbitrary()? {
                    "textDocument".into()
                } else {
                    u.arbitrary()?
                };
                o.insert(key, random_value(u, depth - 1)?);
            }
            Value::Object(o)
        }
        _ => Value::Null,
    })
}

fn request(u: &mut Unstructured, s: &mut Script) -> Result<()> {
    let method = *u.choose(&REQUESTS)?;
    // Unique ids, integers or strings, none the mutated bodies can copy.
    let n = s.requests.len() as i64 + 1;
    let id = if u.arbitrary()? {
        json!(n)
    } else {
        json!(format!("r{n}"))
    };
    let m = json!({"jsonrpc": "2.0", "id": id, "method": method, "params": params(u, method)?});
    s.frame(m.to_string().as_bytes());
    s.requests.push(id);
    Ok(())
}

fn notification(u: &mut Unstructured, s: &mut Script) -> Result<()> {
    let method = *u.choose(&NOTIFICATIONS)?;
    let m = json!({"jsonrpc": "2.0", "method": method, "params": params(u, method)?});
    s.frame(m.to_string().as_bytes());
    Ok(())
}

/// A body that is not JSON, a message cut or changed (with ids of its own), a
/// frame without a readable length.
fn broken(u: &mut Unstructured, s: &mut Script) -> Result<()> {
    match u.int_in_range(0..=3)? {
        0 => {
            // A NUL never starts JSON.
            let mut body = vec![0u8];
            body.extend(u.arbitrary::<Vec<u8>>()?);
            s.frame(&body);
            s.unreadable += 1;
        }
        1 => {
            let method = *u.choose(&REQUESTS)?;
            let id = -(u.int_in_range(1..=1000)? as i64);
            let m =
                json!({"jsonrpc": "2.0", "id": id, "method": method, "params": params(u, method)?});
            let mut body = m.to_string().into_bytes();
            body.truncate(u.int_in_range(0..=body.len())?);
            s.frame(&body);
        }
        2 => {
            let header = *u.choose(&[
                "Content-Length: x",
                "Content-Length: -1",
                "Content-Type: a",
                "junk",
            ])?;
            s.input.extend(format!("{header}\r\n\r\n").as_bytes());
            s.unreadable += 1;
        }
        _ => {
            let mut v = random_value(u, 3)?;
            // No method: an `exit` or `shutdown` found by chance would end the script early.
            if let Some(o) = v.as_object_mut() {
                o.remove("method");
            }
            s.frame(v.to_string().as_bytes());
        }
    }
    Ok(())
}

fn script(u: &mut Unstructured) -> Result<Script> {
    let mut s = Script::default();
    if !u.ratio(1, 16)? {
        let m = json!({"jsonrpc": "2.0", "id": 0, "method": "initialize", "params": params(u, "initialize")?});
        s.frame(m.to_string().as_bytes());
        s.requests.push(json!(0));
    }
    for _ in 0..u.int_in_range(0..=24)? {
        match u.int_in_range(0..=9)? {
            0..=3 => request(u, &mut s)?,
            4..=6 => notification(u, &mut s)?,
            7 | 8 => broken(u, &mut s)?,
            _ if u.ratio(1, 4)? => {
                // Nothing after it is read.
                s.frame(br#"{"jsonrpc":"2.0","method":"exit"}"#);
                break;
            }
            _ => {}
        }
    }
    Ok(s)
}

/// The messages of the server's output: each well framed, JSON-RPC 2.0.
fn messages(mut out: &[u8]) -> Vec<Value> {
    let mut all = Vec::new();
    while !out.is_empty() {
        let head = out
            .windows(4)
            .position(|w| w == b"\r\n\r\n")
            .expect("a header ends");
        let header = std::str::from_utf8(&out[..head]).expect("an ASCII header");
        let len: usize = header
            .strip_prefix("Content-Length: ")
            .and_then(|l| l.parse().ok())
            .expect("a Content-Length");
        let body = &out[head + 4..head + 4 + len];
        let m: Value = serde_json::from_slice(body).expect("JSON");
        assert_eq!(m["jsonrpc"], "2.0", "{m}");
        all.push(m);
        out = &out[head + 4 + len..];
    }
    all
}

fn check(s: &Script, out: &[Value]) {
    let answers: Vec<&Value> = out
        .iter()
        .filter(|m| m.get("method").is_none())
        .map(|m| &m["id"])
        .collect();
    for id in &s.requests {
        let n = answers.iter().filter(|a| **a == id).count();
        assert_eq!(n, 1, "request {id} answered {n} times");
    }
    let null = answers.iter().filter(|a| a.is_null()).count();
    assert!(
        null >= s.unreadable,
        "{null} errors for {} unreadable",
        s.unreadable
    );
}

fuzz_target!(|data: &[u8]| {
    let mut u = Unstructured::new(data);
    let Ok(s) = script(&mut u) else { return };
    let mut output = Vec::new();
    let stopped = ebt_lsp::serve_io(&s.input[..], &mut output).expect("memory never fails");
    let shut_down = stopped == ebt_lsp::Stopped::AfterShutdown;
    // `exit_code` is the protocol's: 0 only after `shutdown`.
    assert_eq!(stopped.exit_code() == 0, shut_down);
    check(&s, &messages(&output));
});

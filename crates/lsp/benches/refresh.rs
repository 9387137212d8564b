//! `ebt lsp`: the time from a `didChange` to its `publishDiagnostics`, in
//! process, for skills/insert.skill and a generated 1 MB file (each edit adds or
//! removes a blank in the middle of the text: the declaration there is parsed
//! again, the rest reused, and the whole program checked). Figures in docs/performance.md.

use std::time::Duration;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use lsp_server::{Connection, Message, Notification, Request, RequestId};
use serde_json::json;

mod generated {
    include!("../../../benches/gen.rs");
}

fn refresh(c: &mut Criterion) {
    let (server, client) = Connection::memory();
    let handle = std::thread::spawn(move || {
        ebt_lsp::serve(&server).unwrap();
    });
    let init = Request::new(
        RequestId::from(1),
        "initialize".into(),
        json!({"capabilities": {}}),
    );
    client.sender.send(init.into()).unwrap();
    let _ = client.receiver.recv().unwrap();
    let send = |method: &str, params: serde_json::Value| {
        let n = Notification::new(method.into(), params);
        client.sender.send(Message::Notification(n)).unwrap();
    };
    send("initialized", json!({}));
    let published = || loop {
        match client
            .receiver
            .recv_timeout(Duration::from_secs(60))
            .unwrap()
        {
            Message::Notification(n) if n.method == "textDocument/publishDiagnostics" => {
                return n.params["diagnostics"].as_array().map_or(0, Vec::len);
            }
            _ => {}
        }
    };
    let insert = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../skills/insert.skill"
    ))
    .unwrap();
    let big = generated::generate(1_000_000);
    let mut group = c.benchmark_group("lsp_refresh");
    group.sample_size(20);
    for (name, text) in [("insert.skill", insert), ("1MB", big)] {
        let uri = format!("untitled:{name}");
        send(
            "textDocument/didOpen",
            json!({"textDocument": {"uri": uri, "languageId": "ebt", "version": 1, "text": text}}),
        );
        assert_eq!(published(), 0, "{name} is valid");
        let mut version = 1;
        group.bench_function(BenchmarkId::from_parameter(name), |b| {
            b.iter(|| {
                version += 1;
                // A blank in the middle of the file, on and off: the server parses
                // again what an edit touched, and the halves either side move or stay.
                let mid = text.len() / 2;
                let mid = mid + text[mid..].find('\n').unwrap_or(0);
                let blank = " ".repeat(version % 2);
                let edited = format!("{}{blank}{}", &text[..mid], &text[mid..]);
                send("textDocument/didChange", json!({"textDocument": {"uri": uri, "version": version}, "contentChanges": [{"text": edited}]}));
                published()
            });
        });
    }
    group.finish();
    let shutdown = Request::new(
        RequestId::from(2),
        "shutdown".into(),
        serde_json::Value::Null,
    );
    client.sender.send(shutdown.into()).unwrap();
    let _ = client.receiver.recv();
    send("exit", serde_json::Value::Null);
    handle.join().unwrap();
}

criterion_group!(benches, refresh);
criterion_main!(benches);

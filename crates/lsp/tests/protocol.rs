//! The server in process, over `Connection::memory()`, as a client drives it.

use std::path::{Path, PathBuf};
use std::time::Duration;

use lsp_server::{Connection, Message, Notification, Request, RequestId};
use serde_json::{Value, json};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn uri(path: &Path) -> String {
    url::Url::from_file_path(std::path::absolute(path).unwrap())
        .unwrap()
        .to_string()
}

/// A client of a server running on its own thread.
struct Client {
    conn: Connection,
    server: Option<std::thread::JoinHandle<()>>,
    next: i32,
}

impl Client {
    fn start(options: Value) -> Client {
        let (server, conn) = Connection::memory();
        let handle = std::thread::spawn(move || {
            let stopped = ebt_lsp::serve(&server).unwrap();
            assert_eq!(stopped, ebt_lsp::Stopped::AfterShutdown);
        });
        let mut c = Client {
            conn,
            server: Some(handle),
            next: 0,
        };
        let caps = c.request(
            "initialize",
            json!({"capabilities": {}, "initializationOptions": options}),
        );
        assert!(caps["capabilities"]["hoverProvider"].as_bool().unwrap());
        c.notify("initialized", json!({}));
        c
    }

    fn notify(&self, method: &str, params: Value) {
        let n = Notification::new(method.into(), params);
        self.conn.sender.send(Message::Notification(n)).unwrap();
    }

    fn request(&mut self, method: &str, params: Value) -> Value {
        self.next += 1;
        let id = RequestId::from(self.next);
        let r = Request::new(id.clone(), method.into(), params);
        self.conn.sender.send(Message::Request(r)).unwrap();
        loop {
            match self.recv() {
                Message::Response(resp) if resp.id == id => {
                    return resp
                        .response_result
                        .unwrap_or_else(|e| panic!("{method}: {e:?}"));
                }
                _ => continue,
            }
        }
    }

    fn recv(&self) -> Message {
        self.conn
            .receiver
            .recv_timeout(Duration::from_secs(20))
            .expect("the server answers")
    }

    /// The next diagnostics published for `uri`.
    fn diagnostics(&self, uri: &str) -> Vec<Value> {
        loop {
            if let Message::Notification(n) = self.recv()
                && n.method == "textDocument/publishDiagnostics"
                && n.params["uri"] == uri
            {
                return n.params["diagnostics"].as_array().unwrap().clone();
            }
        }
    }

    fn open(&self, uri: &str, text: &str) {
        self.notify(
            "textDocument/didOpen",
            json!({"textDocument": {"uri": uri, "languageId": "ebt", "version": 1, "text": text}}),
        );
    }

    fn at(&mut self, method: &str, uri: &str, line: u32, character: u32) -> Value {
        self.request(
            method,
            json!({"textDocument": {"uri": uri}, "position": {"line": line, "character": character}}),
        )
    }
}

impl Drop for Client {
    fn drop(&mut self) {
        if std::thread::panicking() {
            return;
        }
        self.request("shutdown", Value::Null);
        self.notify("exit", Value::Null);
        self.server.take().unwrap().join().unwrap();
    }
}

/// The (line, character) of the first `needle` in `text`, plus `by` characters.
fn pos(text: &str, needle: &str, by: usize) -> (u32, u32) {
    let at = text
        .find(needle)
        .unwrap_or_else(|| panic!("`{needle}` not in the text"))
        + by;
    let line = text[..at].matches('\n').count();
    let col = at - text[..at].rfind('\n').map_or(0, |n| n + 1);
    (line as u32, col as u32)
}

#[test]
fn a_broken_document_gets_the_checkers_diagnostic_and_its_fix_clears_it() {
    let mut c = Client::start(Value::Null);
    let path = root().join("tests/integration/corpus/unknown_child.skill");
    let text = std::fs::read_to_string(&path).unwrap();
    let u = uri(&path);
    c.open(&u, &text);
    let d = c.diagnostics(&u);
    assert_eq!(d.len(), 1, "{d:?}");
    assert_eq!(d[0]["code"], "ebt::unknown-child");
    assert_eq!(d[0]["severity"], 1);
    // `ebt check` says 3:16 (1-based); LSP counts from 0.
    assert_eq!(d[0]["range"]["start"], json!({"line": 2, "character": 15}));
    assert!(
        d[0]["message"]
            .as_str()
            .unwrap()
            .contains("did you mean `align`?")
    );
    let fixed = text.replace("algn", "align");
    c.notify(
        "textDocument/didChange",
        json!({"textDocument": {"uri": u, "version": 2}, "contentChanges": [{"text": fixed}]}),
    );
    assert_eq!(c.diagnostics(&u), Vec::<Value>::new());
    let _ = c.request(
        "textDocument/hover",
        json!({"textDocument": {"uri": u}, "position": {"line": 0, "character": 0}}),
    );
}

#[test]
fn hover_definition_completion_symbols_and_formatting_on_the_piston_skill() {
    let world = root().join("worlds/block.yaml");
    let mut c = Client::start(json!({"world": world.display().to_string()}));
    let path = root().join("skills/insert.skill");
    let text = std::fs::read_to_string(&path).unwrap();
    let u = uri(&path);
    c.open(&u, &text);
    assert_eq!(
        c.diagnostics(&u),
        Vec::<Value>::new(),
        "insert.skill is valid in the block world"
    );
    hovers_on_the_piston_skill(&mut c, &u, &text);
    definitions_on_the_piston_skill(&mut c, &u, &text);
    completions_on_the_piston_skill(&mut c, &u, &text);
    symbols_of_the_piston_skill(&mut c, &u);
    formatting_restores_the_piston_skill(&mut c, &u, &text);
}

/// Hover on a child, a ConfigMotion setting, an Allen relation and a processor.
fn hovers_on_the_piston_skill(c: &mut Client, u: &str, text: &str) {
    let (l, ch) = pos(text, "base, shake", 0);
    let h = c.at("textDocument/hover", u, l, ch);
    let h = h["contents"]["value"].as_str().unwrap();
    assert!(
        h.contains("skill base") && h.contains("Selector") && h.contains("done, push, align"),
        "{h}"
    );

    let (l, ch) = pos(text, "c_F.z: -80", 1);
    let h = c.at("textDocument/hover", u, l, ch);
    let h = h["contents"]["value"].as_str().unwrap();
    assert!(h.contains("constant force") && h.contains("`N`"), "{h}");

    let (l, ch) = pos(text, "dx, gripper", 0);
    let h = c.at("textDocument/hover", u, l, ch);
    let h = h["contents"]["value"].as_str().unwrap();
    assert!(h.contains("during") && h.contains('├'), "{h}");

    let (l, ch) = pos(text, "processor: Serial*", 13);
    let h = c.at("textDocument/hover", u, l, ch);
    assert!(h["contents"]["value"].as_str().unwrap().contains("memory"));
}

/// Go to definition from a child to its skill, and from a condition's argument to
/// its parameter.
fn definitions_on_the_piston_skill(c: &mut Client, u: &str, text: &str) {
    let (l, ch) = pos(text, "base, shake", 1);
    let d = c.at("textDocument/definition", u, l, ch);
    assert_eq!(d["uri"], u);
    let (dl, dc) = pos(text, "skill base", 6);
    assert_eq!(d["range"]["start"], json!({"line": dl, "character": dc}));

    let (l, ch) = pos(text, "relation(far_zone", 9);
    let d = c.at("textDocument/definition", u, l, ch);
    let (dl, dc) = pos(text, "gripper: Gripper, far_zone", 18);
    assert_eq!(
        d["range"]["start"],
        json!({"line": dl, "character": dc}),
        "`far_zone` in relation() goes to its parameter"
    );
}

/// The labels of a completion answer.
fn labels(v: Value) -> Vec<String> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|i| i["label"].as_str().unwrap().to_string())
        .collect()
}

/// Completion of a processor, a property, a ConfigMotion parameter, a child and a
/// parameter's type (from the world).
fn completions_on_the_piston_skill(c: &mut Client, u: &str, text: &str) {
    let (l, ch) = pos(text, "processor: Serial*", 11);
    assert!(labels(c.at("textDocument/completion", u, l, ch)).contains(&"Selector*".into()));
    let (l, ch) = pos(text, "ForceNorm] 10 N)  relation(approach", 0);
    assert!(labels(c.at("textDocument/completion", u, l, ch)).contains(&"ForceNorm".into()));
    let (l, ch) = pos(text, "k.z: 0 N/m) }", 0);
    let items = c.at("textDocument/completion", u, l, ch);
    let kappa = items
        .as_array()
        .unwrap()
        .iter()
        .find(|i| i["label"] == "kappa")
        .unwrap();
    assert!(
        kappa["detail"].as_str().unwrap().contains("N*m/rad"),
        "{kappa}"
    );
    let (l, ch) = pos(text, "children { base, shake", 11);
    let names = labels(c.at("textDocument/completion", u, l, ch));
    assert!(names.contains(&"check_collision".into()) && names.contains(&"MotionCtrl".into()));
    let (l, ch) = pos(text, "params { target: Cylinder }", 17);
    let names = labels(c.at("textDocument/completion", u, l, ch));
    assert!(
        names.contains(&"Cylinder".into()) && names.contains(&"Region".into()),
        "the world's types: {names:?}"
    );
}

/// The document's symbols: its skills in order.
fn symbols_of_the_piston_skill(c: &mut Client, u: &str) {
    let s = c.request(
        "textDocument/documentSymbol",
        json!({"textDocument": {"uri": u}}),
    );
    let names: Vec<&str> = s
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["name"].as_str().unwrap())
        .collect();
    assert_eq!(
        names,
        [
            "insert_piston",
            "behaviours",
            "base",
            "done",
            "push",
            "align",
            "shake",
            "check_collision"
        ]
    );
}

/// Formatting a messed-up version of the file gives the canonical file back.
fn formatting_restores_the_piston_skill(c: &mut Client, u: &str, text: &str) {
    let messy = text.replace(
        "    processor: Parallel\n    children { base",
        "processor:Parallel children{base",
    );
    c.notify(
        "textDocument/didChange",
        json!({"textDocument": {"uri": u, "version": 2}, "contentChanges": [{"text": messy}]}),
    );
    let edits = c.request(
        "textDocument/formatting",
        json!({"textDocument": {"uri": u}, "options": {"tabSize": 4, "insertSpaces": true}}),
    );
    assert_eq!(
        edits[0]["newText"], text,
        "formatting restores the canonical file"
    );
}

#[test]
fn a_world_named_in_the_file_decides_an_unknown_property() {
    let mut c = Client::start(Value::Null);
    let path = root().join("tests/integration/lint_corpus/property_typo_world.skill");
    let text = std::fs::read_to_string(&path).unwrap();
    let u = uri(&path);
    c.open(&u, &text);
    let d = c.diagnostics(&u);
    assert_eq!(d.len(), 1, "{d:?}");
    assert_eq!(
        (d[0]["code"].as_str(), d[0]["severity"].as_i64()),
        (Some("ebt::unknown-property"), Some(1))
    );
    // Without the world line it is only a warning.
    let text = text.replacen("# world:", "# (no) world", 1);
    c.notify(
        "textDocument/didChange",
        json!({"textDocument": {"uri": u, "version": 2}, "contentChanges": [{"text": text}]}),
    );
    let d = c.diagnostics(&u);
    assert_eq!(d[0]["severity"], 2, "{d:?}");
    let (l, ch) = pos(&text, "[Forcenorm", 1);
    let h = c.at("textDocument/hover", &u, l, ch);
    assert!(
        h["contents"]["value"]
            .as_str()
            .unwrap()
            .contains("no runtime senses it")
    );
}

#[test]
fn a_binding_goes_to_the_parameter_it_binds() {
    let mut c = Client::start(Value::Null);
    let text = "skill outer {\n    params { hole: Cylinder }\n    processor: Parallel\n    children { reach(target: hole), MotionCtrl }\n}\n\nskill reach {\n    params { target: Cylinder }\n    children { ConfigMotion(x_g: target) }\n}\n";
    let u = "untitled:binding.skill";
    c.open(u, text);
    assert_eq!(c.diagnostics(u), Vec::<Value>::new());
    let (l, ch) = pos(text, "target: hole", 1);
    let h = c.at("textDocument/hover", u, l, ch);
    let h = h["contents"]["value"].as_str().unwrap();
    assert!(
        h.contains("parameter of `reach`") && h.contains("Cylinder"),
        "{h}"
    );
    let d = c.at("textDocument/definition", u, l, ch);
    let (dl, dc) = pos(text, "target: Cylinder", 0);
    assert_eq!(d["uri"], u);
    assert_eq!(d["range"]["start"], json!({"line": dl, "character": dc}));
    // The bound value goes to the caller's own parameter.
    let (l, ch) = pos(text, "target: hole", 9);
    let d = c.at("textDocument/definition", u, l, ch);
    assert_eq!(d["range"]["start"], json!({"line": 1, "character": 13}));
}

//! CSV and JSON-lines traces keep every bit of a double (the shortest decimal
//! that reads back as it), unless `--precision N` asks for N decimals
//! (docs/traces.md, docs/cli.md).

use std::path::Path;

use crate::binary::{ebt, root};
use crate::cli::tempdir;

/// The numbers of a row, in the trace's column order (without `active`).
fn numbers(r: &ebt_sim::Row) -> Vec<f64> {
    let q = r.ee.q.quaternion();
    let (x, v, f, t) = (r.ee.x, r.ee.v, r.force, r.torque);
    vec![
        r.t,
        x.x,
        x.y,
        x.z,
        v.x,
        v.y,
        v.z,
        f.x,
        f.y,
        f.z,
        f.norm(),
        q.w,
        q.i,
        q.j,
        q.k,
        t.x,
        t.y,
        t.z,
    ]
}

/// Every row's numbers as the run computed them.
struct Rows(Vec<Vec<f64>>);

impl ebt_api::RunObserver for Rows {
    fn row(&mut self, row: &ebt_sim::Row<'_>) {
        self.0.push(numbers(row));
    }
}

/// Runs the piston world's insertion (contact, small motions) for 1.5 s,
/// tracing to `trace`: the numbers of each row.
fn traced(trace: &Path) -> Vec<Vec<f64>> {
    let request = ebt_api::RunRequest {
        file: root().join("skills/insert_a.skill"),
        world: root().join("worlds/piston.yaml"),
        skill: None,
        sets: vec!["misalignment=0.5mm".into()],
        warn_bare_numbers: true,
        seed: 1,
        runtime: ebt_sim::RuntimeKind::Rapier,
        robot: None,
        max_time: Some(1.5),
        trace: Some(trace.to_path_buf()),
        plot: None,
        max_file_bytes: 1 << 28,
        precision: None,
    };
    let mut rows = Rows(Vec::new());
    ebt_api::run_observed(&request, &mut rows).unwrap();
    rows.0
}

/// A CSV trace's numbers, each read back with Rust's (correctly rounding) parser.
fn csv_numbers(text: &str) -> Vec<Vec<f64>> {
    text.lines()
        .skip(1)
        .map(|l| {
            l.split(',')
                .enumerate()
                .filter(|(i, _)| *i != 11)
                .map(|(_, x)| x.parse().unwrap())
                .collect()
        })
        .collect()
}

/// A JSON-lines trace's numbers (the fields before `nodes`), read back from their text.
fn jsonl_numbers(text: &str) -> Vec<Vec<f64>> {
    text.lines()
        .map(|l| {
            let fields = l.split(",\"nodes\":").next().unwrap();
            fields
                .trim_start_matches('{')
                .split(',')
                .filter(|kv| !kv.starts_with("\"active\""))
                .map(|kv| kv.split_once(':').unwrap().1.parse().unwrap())
                .collect()
        })
        .collect()
}

fn bits(rows: &[Vec<f64>]) -> Vec<Vec<u64>> {
    rows.iter()
        .map(|r| r.iter().map(|x| x.to_bits()).collect())
        .collect()
}

#[test]
fn csv_and_jsonl_read_back_bit_for_bit() {
    let dir = tempdir();
    for name in ["t.csv", "t.jsonl"] {
        let path = dir.join(name);
        let computed = traced(&path);
        let text = std::fs::read_to_string(&path).unwrap();
        let read = if name.ends_with(".csv") {
            csv_numbers(&text)
        } else {
            jsonl_numbers(&text)
        };
        assert_eq!(read.len(), computed.len(), "{name}");
        // Sub-micrometre motion is there to lose: some position differs from its 6 decimals.
        assert!(
            computed
                .iter()
                .flatten()
                .any(|x| ((x * 1e6).round() / 1e6) != *x)
        );
        assert_eq!(bits(&read), bits(&computed), "{name}");
    }
}

/// The docs/traces.md example with `--precision`: the command, and the CSV lines it shows.
fn precision_example() -> (Vec<String>, Vec<String>) {
    let blocks = crate::docs::blocks();
    let at = blocks
        .iter()
        .position(|b| b.doc == "traces.md" && b.info == "console" && b.body.contains("--precision"))
        .expect("docs/traces.md shows --precision");
    let line = blocks[at].body.lines().next().unwrap();
    // `# exit 1` is the docs test's.
    let cmd = line.split(" # ").next().unwrap();
    let args = cmd["$ ebt ".len()..]
        .split_whitespace()
        .map(String::from)
        .collect();
    let shown = &blocks[at + 1];
    assert_eq!(shown.info, "text", "the trace's lines follow the command");
    (args, shown.body.lines().map(String::from).collect())
}

#[test]
fn precision_n_writes_n_decimals_as_docs_traces_shows() {
    let (mut args, shown) = precision_example();
    let dir = tempdir();
    let at = args.iter().position(|a| a == "--trace").unwrap() + 1;
    let csv = dir.join("precise.csv");
    args[at] = csv.display().to_string();
    let argv: Vec<&str> = args.iter().map(String::as_str).collect();
    let run = ebt(&argv);
    assert_ne!(run.code, 2, "{}", run.stderr);
    let text = std::fs::read_to_string(&csv).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(
        &lines[..shown.len()],
        shown,
        "docs/traces.md shows the trace's head"
    );
    let n: usize = args[args.iter().position(|a| a == "--precision").unwrap() + 1]
        .parse()
        .unwrap();
    for row in &lines[1..] {
        for (i, x) in row.split(',').enumerate().filter(|(i, _)| *i != 11) {
            let decimals = x.split_once('.').map_or(0, |(_, d)| d.len());
            assert_eq!(decimals, n, "column {i} of {row}");
        }
    }
    // JSON lines: the same numbers, rounded to as many decimals.
    let jsonl = dir.join("precise.jsonl");
    args[at] = jsonl.display().to_string();
    let argv: Vec<&str> = args.iter().map(String::as_str).collect();
    assert_ne!(ebt(&argv).code, 2);
    let from_json = jsonl_numbers(&std::fs::read_to_string(&jsonl).unwrap());
    assert_eq!(bits(&from_json), bits(&csv_numbers(&text)));
}

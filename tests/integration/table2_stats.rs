//! Table II's statistics as docs/data publishes them: the paired comparisons of the
//! rows (`ebt compare`) and the failures by how they ended (`ebt failures`) are what
//! the commands give on the published sweeps.

use crate::binary::{ebt, root};

/// The `ebt CMD` lines of docs/regenerate.sh whose output is `docs/data/OUT`.
fn line(cmd: &str, out: &str) -> Vec<String> {
    let script = std::fs::read_to_string(root().join("docs/regenerate.sh")).unwrap();
    let want = format!(" > docs/data/{out}");
    let l = script
        .lines()
        .find(|l| l.starts_with(&format!("ebt {cmd} ")) && l.ends_with(&want))
        .unwrap_or_else(|| panic!("docs/regenerate.sh writes no docs/data/{out} with `ebt {cmd}`"));
    l.trim_end_matches(&want)
        .split_whitespace()
        .skip(1)
        .map(String::from)
        .collect()
}

fn same_as_published(cmd: &str, out: &str) {
    let args = line(cmd, out);
    let r = ebt(&args.iter().map(String::as_str).collect::<Vec<_>>());
    assert_eq!(r.code, 0, "{}", r.stderr);
    let published = std::fs::read_to_string(root().join("docs/data").join(out)).unwrap();
    let again: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    let published: serde_json::Value = serde_json::from_str(&published).unwrap();
    assert!(
        again == published,
        "docs/data/{out} is not what `ebt {}` gives: run docs/regenerate.sh",
        args.join(" ")
    );
}

#[test]
fn the_rows_comparisons_are_the_published_sweeps() {
    same_as_published("compare", "table2_ab.json");
    same_as_published("compare", "table2_bc.json");
}

#[test]
fn every_failure_of_table_two_is_classified() {
    // Each bin's failures, over the three seeds, are the sum of its classes.
    for row in ["a", "b", "c"] {
        let text =
            std::fs::read_to_string(root().join(format!("docs/data/failures_{row}.json"))).unwrap();
        let doc: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert_eq!(doc["seeds"], serde_json::json!([1, 2, 3]), "{row}");
        for bin in doc["bins"].as_array().unwrap() {
            let classes: u64 = bin["classes"]
                .as_array()
                .unwrap()
                .iter()
                .map(|c| c["count"].as_u64().unwrap())
                .sum();
            assert_eq!(classes, bin["failures"].as_u64().unwrap(), "{row}: {bin}");
            assert_eq!(
                bin["trials"], 300,
                "{row}: 100 trials a bin from each of three seeds"
            );
        }
    }
}

#[test]
#[ignore = "long (B's failures of Table II replayed, a few minutes): .ci/run runs it with --ignored"]
fn row_bs_failures_replay_into_their_classes() {
    same_as_published("failures", "failures_b.json");
}

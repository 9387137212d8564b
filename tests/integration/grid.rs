//! Sweeps over several keys: a grid of cells, each trial's values inside its cell,
//! replayable failures, shards that merge back, and `ebt map`'s heat map.

use crate::binary::{ebt, ebt_json};
use crate::cli::tempdir;

const X: &str = "block.error.position.x";
const V: &str = "robot.v_max";

fn grid(extra: &[&str]) -> (i32, serde_json::Value, String) {
    let mut args = vec![
        "sweep",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--runtime",
        "free",
        "--vary",
        "block.error.position.x=0..6mm",
        "--bins",
        "block.error.position.x=0,2mm,4mm,6mm",
        "--vary",
        "robot.v_max=0.01..0.2",
        "--bins",
        "robot.v_max=0.01,0.03,0.2",
        "--trials",
        "3",
        "--seed",
        "3",
        "--max-time",
        "10",
    ];
    args.extend_from_slice(extra);
    let r = ebt(&args);
    let doc = serde_json::from_str(&r.stdout).unwrap_or(serde_json::Value::Null);
    (r.code, doc, r.stdout)
}

#[test]
fn a_grid_has_a_cell_per_pair_of_bins_and_every_value_in_its_cell() {
    let (code, doc, _) = grid(&["--format", "json", "--jobs", "2"]);
    assert_eq!(code, 0);
    assert_eq!(doc["keys"], serde_json::json!([X, V]));
    assert!(doc.get("key").is_none() && doc.get("bins").is_none());
    let cells = doc["cells"].as_array().unwrap();
    assert_eq!(cells.len(), 3 * 2);
    // The first key's bins vary slowest.
    let lower = |c: &serde_json::Value, k: &str| c["bins"][k][0].as_f64().unwrap();
    assert_eq!(lower(&cells[0], X), 0.0);
    assert_eq!(lower(&cells[1], X), 0.0);
    assert_eq!(lower(&cells[1], V), 0.03);
    assert_eq!(lower(&cells[2], X), 0.002);
    let mut failures = 0;
    for c in cells {
        assert_eq!(c["trials"], 3);
        for f in c["failures"].as_array().unwrap() {
            failures += 1;
            for k in [X, V] {
                let v = f["values"][k].as_f64().unwrap();
                let [lo, hi] = [0, 1].map(|i| c["bins"][k][i].as_f64().unwrap());
                assert!(lo <= v && v < hi, "{k} = {v} outside {lo}..{hi}");
            }
        }
    }
    // v_max below 3 cm/s cannot finish the 10 s: the slow row fails throughout.
    assert!(failures >= 9, "{failures} failures");
    let (_, again, _) = grid(&["--format", "json", "--jobs", "1"]);
    assert_eq!(doc, again, "a grid does not depend on --jobs");
}

#[test]
fn a_grid_failure_replays_with_its_values_and_seed() {
    let (_, doc, _) = grid(&["--format", "json"]);
    let cell = &doc["cells"][0];
    let f = &cell["failures"][0];
    let seed = f["seed"].as_str().unwrap().to_string();
    let sets: Vec<String> = [X, V]
        .iter()
        .map(|k| format!("{k}={}", f["values"][k].as_f64().unwrap()))
        .collect();
    let (_, run) = ebt_json(&[
        "run",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--runtime",
        "free",
        "--max-time",
        "10",
        "--seed",
        &seed,
        "--set",
        &sets[0],
        "--set",
        &sets[1],
        "--format",
        "json",
    ]);
    assert_eq!(run["outcome"], f["outcome"]);
    // The sweep keeps the headline; the replay adds the cause.
    let (replayed, kept) = (
        run["reason"].as_str().unwrap(),
        f["reason"].as_str().unwrap(),
    );
    assert!(replayed.starts_with(kept), "{replayed} / {kept}");
}

#[test]
fn a_grid_merged_from_shards_is_the_whole_byte_for_byte() {
    let (_, _, whole) = grid(&["--format", "json", "--jobs", "2"]);
    let dir = tempdir();
    let mut parts = Vec::new();
    for i in 0..3 {
        let shard = format!("{i}/3");
        let (code, _, text) = grid(&["--format", "json", "--jobs", "1", "--shard", &shard]);
        assert_eq!(code, 0);
        let path = dir.join(format!("part{i}.json"));
        std::fs::write(&path, text).unwrap();
        parts.push(path.display().to_string());
    }
    let mut args = vec!["merge"];
    args.extend(parts.iter().map(String::as_str));
    let r = ebt(&args);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert_eq!(r.stdout, whole);
    // One cell alone, with the seeds it has in the whole grid.
    let (code, one, _) = grid(&["--format", "json", "--only-bin", "4"]);
    assert_eq!(code, 0);
    let whole: serde_json::Value = serde_json::from_str(&whole).unwrap();
    assert_eq!(one["cells"][4], whole["cells"][4]);
    assert_eq!(one["cells"][0]["trials"], 0);
}

#[test]
fn the_map_draws_every_cell_with_its_rate_and_interval() {
    let dir = tempdir();
    let (_, doc, text) = grid(&["--format", "json"]);
    let json = dir.join("grid.json");
    std::fs::write(&json, text).unwrap();
    let svg = dir.join("map.svg");
    let r = ebt(&["map", json.to_str().unwrap(), "-o", svg.to_str().unwrap()]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let drawn = std::fs::read_to_string(&svg).unwrap();
    for c in doc["cells"].as_array().unwrap() {
        let (k, n) = (
            c["successes"].as_u64().unwrap(),
            c["trials"].as_u64().unwrap(),
        );
        let rate = format!("{k}/{n} = {:.0}%", 100.0 * k as f64 / n as f64);
        assert!(drawn.contains(&rate), "no `{rate}` in the map");
    }
    assert!(drawn.contains("95%: 0-56%"), "the Wilson interval of 0/3");
    // In the units a person reads: mm and mm/s.
    for label in ["0..2", "4..6", "10..30", "30..200"] {
        assert!(drawn.contains(label), "no bin label `{label}`");
    }
    // A curve draws one key; a map two.
    let r = ebt(&["curve", json.to_str().unwrap(), "-o", svg.to_str().unwrap()]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("ebt map"), "{}", r.stderr);
    let one = dir.join("one.json");
    let s = ebt(&[
        "sweep",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--runtime",
        "free",
        "--vary",
        "block.error.position.x=0..6mm",
        "--bins",
        "0,6mm",
        "--trials",
        "1",
        "--max-time",
        "1",
        "--format",
        "json",
    ]);
    std::fs::write(&one, s.stdout).unwrap();
    let r = ebt(&["map", one.to_str().unwrap(), "-o", svg.to_str().unwrap()]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("ebt curve"), "{}", r.stderr);
    let r = ebt(&[
        "curve",
        one.to_str().unwrap(),
        "docs/data/table2_a.json",
        "-o",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(r.code, 2, "two keys on one axis");
    assert!(r.stderr.contains("one axis draws one key"), "{}", r.stderr);
}

#[test]
fn grid_flags_that_do_not_fit_are_usage_errors() {
    let base = [
        "sweep",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--vary",
        "block.error.position.x=0..6mm",
        "--vary",
        "robot.v_max=0.01..0.2",
    ];
    for (bins, says) in [
        (vec!["0,1mm"], "give each key's bins as KEY=EDGES"),
        (
            vec!["block.error.position.x=0,1mm"],
            "--vary robot.v_max: no --bins robot.v_max=EDGES",
        ),
        (
            vec![
                "block.error.position.x=0,1mm",
                "robot.v_max=0.01,0.1",
                "k=1,2",
            ],
            "`k` is not varied",
        ),
        (
            vec![
                "block.error.position.x=0,1mm",
                "block.error.position.x=0,2mm",
            ],
            "is given twice",
        ),
        (
            vec!["block.error.position.x=0,1mm", "robot.v_max=0,0.1"],
            "lie outside the range",
        ),
    ] {
        let mut args = base.to_vec();
        for b in &bins {
            args.extend(["--bins", b]);
        }
        let r = ebt(&args);
        assert_eq!(r.code, 2, "{bins:?}");
        assert!(r.stderr.contains(says), "{bins:?}: {}", r.stderr);
    }
    let r = ebt(&[
        "sweep",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--vary",
        "block.error.position.x=0..6mm",
        "--vary",
        "block.error.position.x=0..5mm",
        "--bins",
        "block.error.position.x=0,1mm",
    ]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("is given twice"), "{}", r.stderr);
}

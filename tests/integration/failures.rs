//! `ebt failures`: a sweep's failed trials replayed and grouped by how they ended.

use crate::binary::ebt;
use crate::cli::tempdir;

/// Experiment A on the piston world, 3 to 4 mm off: beyond the chamfer's catch, with no
/// Shake to search, every trial stands on the deck under Push, 2 mm above the target.
fn sweep_a(dir: &std::path::Path) -> String {
    let r = ebt(&[
        "sweep",
        "skills/insert_a.skill",
        "--world",
        "worlds/piston.yaml",
        "--vary",
        "misalignment=3..4mm",
        "--bins",
        "3,4mm",
        "--trials",
        "3",
        "--seed",
        "7",
        "--max-time",
        "12",
        "--format",
        "json",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let path = dir.join("a.json");
    std::fs::write(&path, r.stdout).unwrap();
    path.to_string_lossy().into_owned()
}

#[test]
fn a_piston_beyond_the_catch_stands_on_the_deck_under_push() {
    let dir = tempdir();
    let a = sweep_a(&dir);
    let r = ebt(&["failures", &a, "--max-time", "12", "--format", "json"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let doc: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    let bin = &doc["bins"][0];
    assert_eq!(bin["failures"], 3, "{doc}");
    let classes = bin["classes"].as_array().unwrap();
    assert_eq!(classes.len(), 1, "{classes:?}");
    assert_eq!(classes[0]["class"], "still under push");
    assert_eq!(classes[0]["count"], 3);
    // On the deck: the underside on the rim, 2 mm above the target (the chamfer lets it
    // sink no more than its 0.55 mm), and at least 3 mm off the true axis less the
    // alignment's 2.5 mm window.
    let depth = classes[0]["depth"].as_f64().unwrap() * 1e3;
    assert!(
        (1.4..=2.1).contains(&depth),
        "{depth} mm above the seat depth"
    );
    assert!(classes[0]["radial"].as_f64().unwrap() > 0.0005);
    // The replay command is one `ebt run` can take.
    let replay = classes[0]["replay"].as_str().unwrap();
    assert!(replay.ends_with("--max-time 12"), "{replay}");
    let args: Vec<&str> = replay.split_whitespace().skip(1).collect();
    assert_eq!(ebt(&args).code, 1, "{replay}");
}

#[test]
fn a_replay_that_does_not_fail_as_recorded_is_refused() {
    // A --set the sweep did not have (a bore 10 mm wider) changes how the replays end.
    let dir = tempdir();
    let a = sweep_a(&dir);
    let r = ebt(&[
        "failures",
        &a,
        "--max-time",
        "12",
        "--set",
        "block.body.radius=50mm",
    ]);
    assert_eq!(r.code, 2, "{}", r.stdout);
    assert!(
        r.stderr
            .contains("on replay, where the sweep recorded timeout"),
        "{}",
        r.stderr
    );
}

#[test]
fn the_same_sweep_twice_is_refused() {
    let dir = tempdir();
    let a = sweep_a(&dir);
    let r = ebt(&["failures", &a, &a, "--max-time", "12"]);
    assert_eq!(r.code, 2, "{}", r.stdout);
    assert!(r.stderr.contains("repeats seed 7"), "{}", r.stderr);
}

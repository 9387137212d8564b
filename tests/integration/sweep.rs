//! `ebt sweep`: per-bin success counts that depend on the seed, never on `--jobs`.

use crate::binary::ebt;

fn sweep(jobs: &str, seed: &str) -> serde_json::Value {
    let r = ebt(&[
        "sweep",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--vary",
        "block.error.position.x=0..8mm",
        "--bins",
        "0,1mm,8mm",
        "--trials",
        "3",
        "--seed",
        seed,
        "--jobs",
        jobs,
        "--max-time",
        "12",
        "--format",
        "json",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    serde_json::from_str(&r.stdout).unwrap()
}

#[test]
fn results_depend_on_the_seed_not_on_the_jobs() {
    let one = sweep("1", "5");
    let two = sweep("2", "5");
    assert_eq!(one, two);
    assert_eq!(one["key"], "block.error.position.x");
    let bins = one["bins"].as_array().unwrap();
    assert_eq!(bins.len(), 2);
    assert_eq!(
        (bins[0]["from"].as_f64(), bins[1]["to"].as_f64()),
        (Some(0.0), Some(0.008))
    );
    for b in bins {
        assert_eq!(b["trials"], 3);
        assert!(b["successes"].as_u64().unwrap() + b["timeouts"].as_u64().unwrap() <= 3);
    }
}

#[test]
fn bad_sweeps_are_usage_errors() {
    for args in [
        vec!["--vary", "x", "--bins", "0,1"],
        vec!["--vary", "block.error.position.x=0..1mm", "--bins", "0"],
        vec!["--vary", "block.error.position.x=0..1mm", "--bins", "0,2mm"],
        vec!["--vary", "block.error.position.x=1mm..0", "--bins", "0,1mm"],
    ] {
        let mut all = vec![
            "sweep",
            "skills/insert.skill",
            "--world",
            "worlds/block.yaml",
        ];
        all.extend(args);
        let r = ebt(&all);
        assert_eq!(r.code, 2, "{all:?}: {}", r.stderr);
    }
    let r = ebt(&[
        "sweep",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--vary",
        "nothing.here=0..1",
        "--bins",
        "0,1",
        "--trials",
        "1",
    ]);
    assert_eq!(r.code, 2, "an unknown key: {}", r.stderr);
}

/// A trial that has come to rest ends there as the time-out it would become: the
/// same sample of the piston's row A (stuck trials among them) both ways, with the
/// gripper starting over the axis so that the rods come to rest within the limit.
#[test]
fn ending_trials_at_rest_changes_no_outcome() {
    let args = [
        "sweep",
        "skills/insert_a.skill",
        "--world",
        "worlds/piston.yaml",
        "--vary",
        "misalignment=0..5mm",
        "--bins",
        "0,1mm,2mm,5mm",
        "--trials",
        "2",
        "--seed",
        "3",
        "--max-time",
        "15",
        "--set",
        "start_offset=0",
        "--format",
        "json",
    ];
    let early = ebt(&args);
    assert_eq!(early.code, 0, "{}", early.stderr);
    let mut early: serde_json::Value = serde_json::from_str(&early.stdout).unwrap();
    let full = ebt(&[&args[..], &["--no-early-end"]].concat());
    assert_eq!(full.code, 0, "{}", full.stderr);
    let full: serde_json::Value = serde_json::from_str(&full.stdout).unwrap();
    let mut rested = 0;
    for bin in early["bins"].as_array_mut().unwrap() {
        let n = bin["at_rest"].as_u64().unwrap_or(0);
        assert!(n <= bin["timeouts"].as_u64().unwrap(), "{bin}");
        rested += n;
        bin.as_object_mut().unwrap().remove("at_rest");
    }
    assert!(
        rested >= 2,
        "too few trials came to rest to compare: {early}"
    );
    assert!(
        full["bins"]
            .as_array()
            .unwrap()
            .iter()
            .all(|b| b.get("at_rest").is_none()),
        "{full}"
    );
    assert_eq!(early, full, "ending at rest changed an outcome");
}

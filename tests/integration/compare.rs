//! `ebt compare`: two sweeps of the same trials paired trial by trial.

use crate::binary::ebt;
use crate::cli::tempdir;

/// The block world's peg sweep at time limit `t`, seed `seed`, written to `dir`.
fn sweep(dir: &std::path::Path, t: &str, seed: &str) -> String {
    let out = dir.join(format!("t{t}_s{seed}.json"));
    let r = ebt(&[
        "sweep",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--vary",
        "misalignment=0..2mm",
        "--bins",
        "0,2mm",
        "--trials",
        "10",
        "--max-time",
        t,
        "--seed",
        seed,
        "--format",
        "json",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    std::fs::write(&out, r.stdout).unwrap();
    out.to_string_lossy().into_owned()
}

fn compare(files: &[&str]) -> serde_json::Value {
    let mut args = vec!["compare"];
    args.extend_from_slice(files);
    args.extend_from_slice(&["--format", "json"]);
    let r = ebt(&args);
    assert_eq!(r.code, 0, "{}", r.stderr);
    serde_json::from_str(&r.stdout).unwrap()
}

#[test]
fn a_longer_time_limit_loses_no_trial_and_the_pairs_show_it() {
    // The same trials with 6 s and 7 s to succeed: a run is deterministic, so every trial
    // done within 6 s is done within 7 s; only the longer limit can win a discordant trial.
    let dir = tempdir();
    let (short, long) = (sweep(&dir, "6", "4"), sweep(&dir, "7", "4"));
    let c = compare(&[&short, &long]);
    let cell = &c["bins"][0]["pooled"];
    let (k_short, k_long) = (
        cell["base"]["successes"].as_u64().unwrap(),
        cell["other"]["successes"].as_u64().unwrap(),
    );
    assert!(
        k_short < k_long,
        "the longer limit wins trials: {k_short} against {k_long}"
    );
    assert_eq!(cell["base_only"], 0, "{cell}");
    assert_eq!(cell["other_only"].as_u64().unwrap(), k_long - k_short);
    assert_eq!(cell["both"].as_u64().unwrap(), k_short);
    let d = &cell["difference"];
    let (lo, est, hi) = (
        d["low"].as_f64().unwrap(),
        d["estimate"].as_f64().unwrap(),
        d["high"].as_f64().unwrap(),
    );
    assert!(lo <= est && est <= hi && (est - (k_long - k_short) as f64 / 10.0).abs() < 1e-12);
    // McNemar's p over the discordant trials, all one way: 2 / 2^n.
    let n = (k_long - k_short) as i32;
    assert!((cell["mcnemar_p"].as_f64().unwrap() - (2.0 / 2f64.powi(n)).min(1.0)).abs() < 1e-12);
}

#[test]
fn several_seeds_are_reported_each_and_pooled() {
    let dir = tempdir();
    let files = [
        sweep(&dir, "6", "4"),
        sweep(&dir, "7", "4"),
        sweep(&dir, "6", "5"),
        sweep(&dir, "7", "5"),
    ];
    let c = compare(&files.iter().map(String::as_str).collect::<Vec<_>>());
    let bin = &c["bins"][0];
    let seeds = bin["seeds"].as_array().unwrap();
    assert_eq!(seeds.len(), 2);
    for key in ["trials", "both", "base_only", "other_only", "neither"] {
        let sum: u64 = seeds.iter().map(|s| s[key].as_u64().unwrap()).sum();
        assert_eq!(bin["pooled"][key].as_u64().unwrap(), sum, "{key}");
    }
    assert_eq!(c["pairs"][1]["seed"], 5);
    // The human table has a row per seed and the pooled one.
    let r = ebt(&["compare", &files[0], &files[1], &files[2], &files[3]]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(
        r.stdout.contains("pooled") && r.stdout.contains("seeds 4, 5"),
        "{}",
        r.stdout
    );
}

#[test]
fn sweeps_of_other_trials_are_refused() {
    let dir = tempdir();
    let (a, b) = (sweep(&dir, "6", "4"), sweep(&dir, "7", "5"));
    for (files, says) in [
        (vec![a.as_str()], "in pairs"),
        (
            vec![a.as_str(), b.as_str()],
            "did not run the same trials: seed 4 against 5",
        ),
        (
            vec![a.as_str(), a.as_str(), a.as_str(), a.as_str()],
            "repeat seed 4",
        ),
    ] {
        let mut args = vec!["compare"];
        args.extend(files);
        let r = ebt(&args);
        assert_eq!(r.code, 2, "{args:?}: {}", r.stdout);
        assert!(r.stderr.contains(says), "{args:?}: {}", r.stderr);
    }
    // A file whose failures were edited so that they cannot be the same trials.
    let mut doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&a).unwrap()).unwrap();
    doc["bins"][0]["successes"] = serde_json::json!(0);
    let edited = dir.join("edited.json");
    std::fs::write(&edited, doc.to_string()).unwrap();
    let r = ebt(&["compare", &a, edited.to_str().unwrap()]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("not the same trials"), "{}", r.stderr);
}

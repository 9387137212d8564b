//! `ebt robustness`, `ebt indices` and `ebt compare` on studies (docs/cli.md):
//! the same seed draws the same worlds, a study stands only for its own inputs,
//! and a noisy sensor keeps a trial from ending early.

use crate::binary::ebt;
use crate::cli::tempdir;

const DRAWS: [&str; 4] = [
    "--draw",
    "block.error.position.x=0..3mm",
    "--draw",
    "robot.v_max=0.01..0.2",
];

/// A study of the block world in free space, 40 trials with a time limit, the
/// draws and `extra` flags, written to `out`.
fn study_with(
    max_time: &str,
    draws: &[&str],
    extra: &[&str],
    out: &std::path::Path,
) -> crate::binary::Run {
    let mut args = vec![
        "robustness",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--runtime",
        "free",
        "--max-time",
        max_time,
        "--trials",
        "40",
        "-o",
        out.to_str().unwrap(),
    ];
    args.extend(draws);
    args.extend(extra);
    ebt(&args)
}

/// The usual study: 10 s, the two draws.
fn study(extra: &[&str], out: &std::path::Path) -> crate::binary::Run {
    study_with("10", &DRAWS, extra, out)
}

#[test]
fn a_study_stands_only_for_its_own_inputs() {
    let dir = tempdir();
    let (one, other) = (dir.join("one.json"), dir.join("other.json"));
    assert_eq!(study(&["--seed", "1"], &one).code, 0);
    // The same trials estimated again: the same file.
    let again = dir.join("again.json");
    let reuse = ["--seed", "1", "--reuse", one.to_str().unwrap()];
    assert_eq!(study(&reuse, &again).code, 0);
    assert_eq!(std::fs::read(&one).unwrap(), std::fs::read(&again).unwrap());
    // Another seed, another time limit: refused.
    let r = study(&["--seed", "2", "--reuse", one.to_str().unwrap()], &other);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(
        r.stderr.contains("cannot stand for this study"),
        "{}",
        r.stderr
    );
    let mut args = vec!["--seed", "1", "--reuse", one.to_str().unwrap()];
    args.extend(["--set", "robot.mass=3"]);
    assert_eq!(study(&args, &other).code, 2);
    // An edited world: the same path, other contents.
    let root = crate::binary::root();
    std::fs::copy(root.join("skills/insert.skill"), dir.join("insert.skill")).unwrap();
    std::fs::copy(root.join("worlds/block.yaml"), dir.join("block.yaml")).unwrap();
    let here = |extra: &[&str]| {
        let mut args = vec![
            "robustness",
            "insert.skill",
            "--world",
            "block.yaml",
            "--runtime",
            "free",
            "--max-time",
            "10",
            "--trials",
            "40",
            "--seed",
            "1",
            "-o",
            "here.json",
        ];
        args.extend(DRAWS);
        args.extend(extra);
        crate::binary::ebt_in(&dir, &args)
    };
    assert_eq!(here(&[]).code, 0);
    std::fs::copy(dir.join("here.json"), dir.join("before.json")).unwrap();
    assert_eq!(here(&["--reuse", "before.json"]).code, 0);
    let text = std::fs::read_to_string(dir.join("block.yaml")).unwrap();
    std::fs::write(dir.join("block.yaml"), format!("{text}\n# edited\n")).unwrap();
    let edited = here(&["--reuse", "before.json"]);
    assert_eq!(edited.code, 2, "{}", edited.stderr);
    assert!(
        edited.stderr.contains("differ from this one's"),
        "{}",
        edited.stderr
    );
}

/// A study that must run, with seed `seed`.
fn study_of(max_time: &str, draws: &[&str], seed: &str, out: &std::path::Path) {
    let r = study_with(max_time, draws, &["--seed", seed], out);
    assert_eq!(r.code, 0, "{}", r.stderr);
}

#[test]
fn studies_of_the_same_worlds_compare_and_draw_side_by_side() {
    let dir = tempdir();
    let path = |name: &str| dir.join(name).display().to_string();
    let (short, long, narrow) = (path("short.json"), path("long.json"), path("narrow.json"));
    study_of("10", &DRAWS, "3", short.as_ref());
    study_of("20", &DRAWS, "3", long.as_ref());
    let c = ebt(&["compare", &short, &long, "--format", "json"]);
    assert_eq!(c.code, 0, "{}", c.stderr);
    let doc: serde_json::Value = serde_json::from_str(&c.stdout).unwrap();
    let pooled = &doc["bins"][0]["pooled"];
    // A longer limit loses no trial the shorter one won.
    assert_eq!(pooled["base_only"], 0, "{pooled}");
    assert_eq!(pooled["trials"], 40);
    assert!(
        doc["key"].as_str().unwrap().starts_with("joint draw ("),
        "{doc}"
    );
    let svg = path("ix.svg");
    let i = ebt(&["indices", &short, &long, "-o", &svg]);
    assert_eq!(i.code, 0, "{}", i.stderr);
    assert!(
        std::fs::read_to_string(&svg)
            .unwrap()
            .contains("robot.v_max")
    );
    // Another draw's study neither pairs nor shares a chart.
    let other = [
        "--draw",
        "block.error.position.x=0..2mm",
        "--draw",
        DRAWS[3],
    ];
    study_of("10", &other, "3", narrow.as_ref());
    assert_eq!(ebt(&["compare", &short, &narrow]).code, 2);
    assert_eq!(ebt(&["indices", &short, &narrow, "-o", &svg]).code, 2);
}

#[test]
fn a_noisy_sensor_keeps_a_resting_trial_from_ending_early() {
    // Row A 3 mm off: the piston stands on the deck under Push, a fixed point that
    // ends early; with the sensor's noise the map of a tick is not the same twice.
    let sweep = |noise: &str| {
        let r = ebt(&[
            "sweep",
            "skills/insert_a.skill",
            "--world",
            "worlds/piston.yaml",
            "--set",
            "start_offset=0",
            "--set",
            &format!("robot.force_noise={noise}"),
            "--vary",
            "misalignment=3mm..3.1mm",
            "--bins",
            "3mm,3.1mm",
            "--trials",
            "1",
            "--max-time",
            "30",
            "--format",
            "json",
        ]);
        assert_eq!(r.code, 0, "{}", r.stderr);
        let doc: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
        doc["bins"][0].clone()
    };
    let (exact, noisy) = (sweep("0N"), sweep("0.5N"));
    assert_eq!(
        (exact["timeouts"].as_u64(), exact["at_rest"].as_u64()),
        (Some(1), Some(1)),
        "{exact}"
    );
    assert_eq!(noisy["timeouts"].as_u64(), Some(1), "{noisy}");
    assert_eq!(
        noisy
            .get("at_rest")
            .and_then(serde_json::Value::as_u64)
            .unwrap_or(0),
        0,
        "{noisy}"
    );
    let negative = ebt(&[
        "run",
        "skills/insert_a.skill",
        "--world",
        "worlds/piston.yaml",
        "--set",
        "robot.force_noise=-1N",
    ]);
    assert_eq!(negative.code, 2, "{}", negative.stderr);
    assert!(
        negative.stderr.contains("must not be negative"),
        "{}",
        negative.stderr
    );
}

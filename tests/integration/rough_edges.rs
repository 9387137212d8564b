//! Defects a new user hit (issue 13), each pinned through the real binary.

use crate::binary::{ebt, ebt_json};

#[test]
fn limit_zero_lists_nothing() {
    let r = ebt(&["enumerate", "skills/insert.skill", "--limit", "0"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(!r.stdout.contains("[1]"), "{}", r.stdout);
    assert!(r.stdout.contains("... 12 more"), "{}", r.stdout);
}

#[test]
fn jobs_must_be_at_least_one() {
    let r = ebt(&[
        "sweep",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--vary",
        "misalignment=0..1mm",
        "--bins",
        "0,1mm",
        "--trials",
        "1",
        "--jobs",
        "0",
    ]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(r.stderr.contains("--jobs"), "{}", r.stderr);
}

#[test]
fn max_time_takes_units_and_refuses_negative_times() {
    let r = ebt(&[
        "run",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--runtime",
        "free",
        "--max-time",
        "500ms",
    ]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert!(
        r.stdout
            .starts_with("timeout: the time limit of 0.5 s passed"),
        "{}",
        r.stdout
    );
    let r = ebt(&[
        "run",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--max-time",
        "-1",
    ]);
    assert_eq!(r.code, 2);
    assert!(
        r.stderr.contains("non-negative") && !r.stderr.contains("'-- -1'"),
        "{}",
        r.stderr
    );
    let r = ebt(&[
        "run",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--max-time",
        "3mm",
    ]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("is not a time"), "{}", r.stderr);
}

#[test]
fn vary_and_bins_say_what_is_wrong_with_them() {
    let sweep = |vary: &str, bins: &str| {
        ebt(&[
            "sweep",
            "skills/insert.skill",
            "--world",
            "worlds/block.yaml",
            "--vary",
            vary,
            "--bins",
            bins,
            "--trials",
            "1",
        ])
    };
    let r = sweep("misalign=0..1mm", "0,1mm");
    assert_eq!(r.code, 2);
    assert!(
        r.stderr
            .contains("--vary misalign: the world has no value `misalign`")
            && r.stderr.contains("`misalignment`")
            && !r.stderr.contains("--set misalign"),
        "{}",
        r.stderr
    );
    let r = sweep("misalignment=0..5mm", "0,3s");
    assert_eq!(r.code, 2);
    assert!(
        r.stderr.contains("`3s` is a duration") && r.stderr.contains("a length"),
        "{}",
        r.stderr
    );
}

#[test]
fn an_override_that_moves_nothing_is_refused() {
    let r = ebt(&[
        "run",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--set",
        // Not the hole: the goal's referee reads the hole's true pose.
        "approach_zone.error.position.x=1.5mm",
    ]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(
        r.stderr.contains("ebt::error-moves-nothing") && r.stderr.contains("`block`"),
        "{}",
        r.stderr
    );
    let (code, doc) = ebt_json(&[
        "run",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--set",
        "block.error.position.x=1.5mm",
        "--runtime",
        "free",
        "--format",
        "json",
    ]);
    // Accepted, and it moves the truth: in free space the robot seats the peg where it
    // believes the hole is, which the referee finds 1.5 mm off the true axis.
    assert_eq!(code, 1, "{doc}");
    let radial = doc["goal"]["radial"].as_f64().unwrap();
    assert!((radial - 0.0015).abs() < 2e-4, "{doc}");
}

#[test]
fn every_json_command_prints_one_document_when_it_refuses() {
    for args in [
        vec![
            "run",
            "skills/insert.skill",
            "--world",
            "worlds/block.yaml",
            "--set",
            "nope=1",
            "--format",
            "json",
        ],
        vec![
            "run",
            "tests/integration/corpus/cycle.skill",
            "--world",
            "worlds/block.yaml",
            "--format",
            "json",
        ],
        vec![
            "enumerate",
            "tests/integration/corpus/cycle.skill",
            "--format",
            "json",
        ],
        vec![
            "sweep",
            "skills/insert.skill",
            "--world",
            "worlds/block.yaml",
            "--vary",
            "nope=0..1",
            "--bins",
            "0,1",
            "--format",
            "json",
        ],
    ] {
        let r = ebt(&args);
        assert_eq!(r.code, 2, "{args:?}: {}", r.stderr);
        let doc: serde_json::Value = serde_json::from_str(&r.stdout)
            .unwrap_or_else(|e| panic!("{args:?}: {e}: {}", r.stdout));
        assert_eq!(doc["valid"], false, "{doc}");
        assert!(
            doc["error"].is_string() || !doc["diagnostics"].as_array().unwrap().is_empty(),
            "{doc}"
        );
    }
}

#[test]
fn every_command_words_its_errors_alike() {
    for cmd in ["check", "tree", "enumerate"] {
        let r = ebt(&[cmd, "tests/integration/corpus/cycle.skill"]);
        assert_eq!(r.code, 2);
        assert!(
            r.stderr.contains("is not valid: 1 error, 0 warnings"),
            "{cmd}: {}",
            r.stderr
        );
    }
}

#[test]
fn enumerate_reports_every_oscillation_and_the_goal() {
    let (_, doc) = ebt_json(&[
        "enumerate",
        "skills/circular_search.skill",
        "--format",
        "json",
    ]);
    for c in doc["combinations"].as_array().unwrap() {
        assert!(c["config"]["torque_oscillations"].is_array(), "{c}");
        assert!(c["config"]["force_oscillations"].is_array(), "{c}");
    }
    let r = ebt(&["enumerate", "skills/circular_search.skill"]);
    assert!(
        r.stdout.contains("x_g [") && r.stdout.contains("force + 0 torque"),
        "{}",
        r.stdout
    );
}

#[test]
fn times_in_json_are_whole_ticks() {
    let (_, doc) = ebt_json(&[
        "run",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--runtime",
        "free",
        "--max-time",
        "6.6",
        "--format",
        "json",
    ]);
    let t = doc["sim_time"].as_f64().unwrap();
    let text = doc["sim_time"].to_string();
    assert!(text.len() <= 6, "{text}: rounded to the tick");
    assert!((t * 20.0 - (t * 20.0).round()).abs() < 1e-9, "{t}");
}

#[test]
fn failure_seeds_are_strings_that_replay() {
    let (_, doc) = ebt_json(&[
        "sweep",
        "skills/insert_c.skill",
        "--world",
        "worlds/piston.yaml",
        "--vary",
        "swing=0..0.1",
        "--bins",
        "0,0.1",
        "--trials",
        "1",
        "--max-time",
        "0.3",
        "--format",
        "json",
    ]);
    let seed = doc["bins"][0]["failures"][0]["seed"]
        .as_str()
        .expect("a string");
    assert!(seed.parse::<u64>().is_ok(), "{seed}");
}

#[test]
fn help_describes_every_argument() {
    for cmd in ["check", "tree", "run", "enumerate", "sweep", "curve"] {
        let r = ebt(&[cmd, "-h"]);
        assert_eq!(r.code, 0);
        // clap prints an argument without a description as its name alone on a line.
        for line in r.stdout.lines() {
            let t = line.trim();
            if t.starts_with('<') || t.starts_with("--") {
                assert!(
                    t.split_whitespace().count() > 1
                        || t.starts_with("--format")
                        || t.starts_with("--help"),
                    "`ebt {cmd} --help`: `{t}` has no description"
                );
            }
        }
        assert!(!r.stdout.contains("`free`: the MG"), "{}", r.stdout);
    }
}

#[test]
fn a_held_part_may_not_start_inside_a_body() {
    // The peg would start 60 mm deep in the table: the solver would throw it out.
    let r = ebt(&[
        "run",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--set",
        "gripper.position=[0.3, 0, 0]",
    ]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(
        r.stderr.contains("`peg` starts inside `table`"),
        "{}",
        r.stderr
    );
    // Beside the table's edge the same height is free space, and allowed.
    let r = ebt(&[
        "run",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--set",
        "gripper.position=[0.52, 0, 0]",
        "--max-time",
        "0.2",
    ]);
    assert_eq!(r.code, 1, "{}", r.stderr);
}

#[test]
fn a_timeout_fails_its_skill_and_enumerate_counts_the_empty_tick() {
    let dir = crate::cli::tempdir();
    let f = dir.join("timed.skill");
    std::fs::write(
        &f,
        "skill push_for_a_while {\n    processor: Timeout(Parallel, 0.5 s)\n    children { ConfigMotion(k.z: 0 N/m, c_F.z: -20 N), MotionCtrl }\n}\n",
    )
    .unwrap();
    let f = f.to_str().unwrap();
    let r = ebt(&["check", f]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let (code, doc) = ebt_json(&[
        "run",
        f,
        "--world",
        "worlds/block.yaml",
        "--runtime",
        "free",
        "--format",
        "json",
    ]);
    assert_eq!(code, 1, "{doc}");
    assert_eq!(doc["outcome"], "failure");
    assert_eq!(doc["sim_time"], 0.5, "{doc}");
    let (_, doc) = ebt_json(&["enumerate", f, "--format", "json"]);
    let sets: Vec<usize> = doc["combinations"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["active"].as_array().unwrap().len())
        .collect();
    assert!(sets.contains(&0) && sets.contains(&1), "{sets:?}");
}

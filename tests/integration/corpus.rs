//! The corpus of invalid skill files: each must be refused with exit 2, and its
//! rendered diagnostics (plain theme) must match the reviewed snapshot.

use crate::binary::{ebt_in, root};

#[test]
fn every_invalid_file_is_refused_with_its_snapshot() {
    let dir = root().join("tests/integration");
    let mut count = 0;
    insta::glob!("corpus/*.skill", |path| {
        count += 1;
        let rel = format!("corpus/{}", path.file_name().unwrap().to_string_lossy());
        let run = ebt_in(&dir, &["check", &rel]);
        assert_eq!(run.code, 2, "{rel} must be invalid:\n{}", run.stderr);
        assert!(
            run.stdout.is_empty(),
            "{rel}: results go to stdout, diagnostics to stderr"
        );
        assert!(
            !run.stderr.contains('\u{1b}'),
            "{rel}: no colour without a terminal"
        );
        insta::assert_snapshot!(run.stderr);
    });
    assert!(
        count >= 30,
        "the corpus holds {count} files; it must hold at least 30"
    );
}

#[test]
fn json_reports_every_diagnostic_with_its_position() {
    let dir = root().join("tests/integration");
    let run = ebt_in(
        &dir,
        &[
            "check",
            "corpus/syntax_two_broken_skills.skill",
            "--format",
            "json",
        ],
    );
    assert_eq!(run.code, 2);
    let doc: serde_json::Value = serde_json::from_str(&run.stdout).expect("one JSON document");
    assert_eq!(doc["valid"], false);
    let diags = doc["diagnostics"].as_array().unwrap();
    assert_eq!(diags.len(), 2, "both broken skills are reported: {doc:#}");
    assert_eq!(diags[0]["file"], "corpus/syntax_two_broken_skills.skill");
    assert_eq!(
        (diags[0]["line"].as_u64(), diags[0]["column"].as_u64()),
        (Some(3), Some(15))
    );
    assert_eq!(diags[1]["line"].as_u64(), Some(9));
    for d in diags {
        assert_eq!(d["severity"], "error");
        assert_eq!(d["code"], "ebt::syntax");
    }
}

#[test]
fn one_run_reports_every_validation_error() {
    let dir = root().join("tests/integration");
    let run = ebt_in(
        &dir,
        &[
            "check",
            "corpus/cycle.skill",
            "corpus/unknown_child.skill",
            "--format",
            "json",
        ],
    );
    let doc: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
    let codes: Vec<&str> = doc["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| d["code"].as_str().unwrap())
        .collect();
    assert_eq!(codes, ["ebt::cycle", "ebt::unknown-child"]);
    assert_eq!(doc["files"].as_array().unwrap().len(), 2);
}

#[test]
fn every_broken_world_is_refused_at_its_line_and_column() {
    let dir = root();
    let mut count = 0;
    insta::glob!("world_corpus/*.yaml", |path| {
        count += 1;
        let rel = format!(
            "tests/integration/world_corpus/{}",
            path.file_name().unwrap().to_string_lossy()
        );
        let run = ebt_in(&dir, &["check", "skills/insert.skill", "--world", &rel]);
        assert_eq!(run.code, 2, "{rel} must be refused:\n{}", run.stderr);
        let located = run.stderr.lines().any(|l| l.contains(&format!("[{rel}:")));
        assert!(
            located,
            "{rel}: the diagnostic names the file, line and column:\n{}",
            run.stderr
        );
        insta::assert_snapshot!(run.stderr);
        let run = ebt_in(&dir, &["run", "skills/insert.skill", "--world", &rel]);
        assert_eq!(run.code, 2, "run refuses {rel} too");
    });
    assert!(count >= 10);
}

#[test]
fn check_with_a_world_grounds_every_parameter() {
    let ok = crate::binary::ebt(&[
        "check",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
    ]);
    assert_eq!(ok.code, 0, "{}", ok.stderr);
    let bad = crate::binary::ebt(&[
        "check",
        "skills/insert.skill",
        "--world",
        "tests/integration/worlds/no_cylinder.yaml",
        "--format",
        "json",
    ]);
    assert_eq!(bad.code, 2);
    let doc: serde_json::Value = serde_json::from_str(&bad.stdout).unwrap();
    let d = &doc["diagnostics"][0];
    assert_eq!(d["code"], "ebt::grounding");
    assert_eq!(
        d["file"], "skills/insert.skill",
        "the label points at the parameter's declaration"
    );
    let lib = crate::binary::ebt(&[
        "check",
        "skills/motions.skill",
        "--world",
        "worlds/block.yaml",
    ]);
    assert_eq!(lib.code, 0, "{}", lib.stderr);
}

/// The world a lint corpus file names on its first line: `# world: PATH`, relative to it.
fn named_world(text: &str) -> Option<&str> {
    text.lines().next()?.strip_prefix("# world:").map(str::trim)
}

#[test]
fn the_stricter_checks_warn_or_refuse_with_their_snapshot() {
    let dir = root().join("tests/integration/lint_corpus");
    let mut count = 0;
    insta::glob!("lint_corpus/*.skill", |path| {
        count += 1;
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let text = std::fs::read_to_string(path).unwrap();
        let mut args = vec!["check", name.as_str()];
        let world = named_world(&text);
        if let Some(w) = world {
            args.extend(["--world", w]);
        }
        let run = ebt_in(&dir, &args);
        assert!(
            run.stdout.is_empty() || run.code == 0,
            "{name}: {}",
            run.stdout
        );
        insta::assert_snapshot!(format!("exit {}\n{}", run.code, run.stderr));
        // `run` prints the warnings `check` prints, before its own report.
        if let (Some(w), 0) = (world, run.code) {
            let ran = ebt_in(&dir, &["run", &name, "--world", w, "--max-time", "0.2s"]);
            assert!(ran.code == 0 || ran.code == 1, "{name}: {}", ran.stderr);
            for line in run
                .stderr
                .lines()
                .filter(|l| l.contains("ebt::") || l.contains('×'))
            {
                assert!(
                    ran.stderr.contains(line),
                    "{name}: run does not print `{line}`:\n{}",
                    ran.stderr
                );
            }
        }
    });
    assert!(count >= 6);
}

#[test]
fn a_misspelt_set_key_gets_a_suggestion() {
    let run = ebt_in(
        &root(),
        &[
            "check",
            "skills/insert.skill",
            "--world",
            "worlds/block.yaml",
        ],
    );
    assert_eq!(run.code, 0, "{}", run.stderr);
    // The summary blames the flag, not the world file or the tree.
    let world = "error: the `--set` values do not apply to the world worlds/block.yaml";
    let tree = "error: the `--set` values do not apply to the tree";
    for (set, near, summary) in [
        ("robot.masss=2kg", "did you mean `mass`?", world),
        ("grippr.position.z=1cm", "did you mean `gripper`?", world),
        ("gripper.positon.z=1cm", "did you mean `position`?", world),
        ("skill.psuh.c_F.z=-50N", "did you mean `push`?", tree),
    ] {
        let run = ebt_in(
            &root(),
            &[
                "run",
                "skills/insert.skill",
                "--world",
                "worlds/block.yaml",
                "--set",
                set,
            ],
        );
        assert_eq!(run.code, 2, "{set}");
        assert!(run.stderr.contains(near), "--set {set}: {}", run.stderr);
        assert!(run.stderr.contains(summary), "--set {set}: {}", run.stderr);
    }
}

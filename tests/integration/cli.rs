//! The command line contract (`docs/cli.md`): every shipped skill file, exit codes, formats.

use crate::binary::{ebt, root};

fn shipped_skills() -> Vec<String> {
    let mut files: Vec<String> = std::fs::read_dir(root().join("skills"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "skill"))
        .map(|p| format!("skills/{}", p.file_name().unwrap().to_string_lossy()))
        .collect();
    files.sort();
    assert!(
        files.len() >= 8,
        "skills/ holds the paper's tree and its motions"
    );
    files
}

#[test]
fn every_shipped_skill_file_is_valid_without_warnings() {
    for f in shipped_skills() {
        let run = ebt(&["check", &f]);
        assert_eq!(run.code, 0, "{f}:\n{}", run.stderr);
        assert!(run.stderr.is_empty(), "{f} has warnings:\n{}", run.stderr);
        assert!(
            run.stdout.starts_with(&format!("{f}: ok (")),
            "{}",
            run.stdout
        );
    }
}

#[test]
fn every_shipped_tree_draws_as_text_and_dot() {
    for f in shipped_skills() {
        let library = std::fs::read_to_string(root().join(&f))
            .unwrap()
            .lines()
            .any(|l| l.trim() == "library");
        let text = ebt(&["tree", &f]);
        let dot = ebt(&["tree", &f, "--format", "dot"]);
        if library {
            assert_eq!(text.code, 2, "a library has no root to draw");
            assert!(text.stderr.contains("--skill"), "{}", text.stderr);
            continue;
        }
        assert_eq!(text.code, 0, "{f}: {}", text.stderr);
        assert_eq!(dot.code, 0, "{f}: {}", dot.stderr);
        assert!(
            text.stdout.contains("MotionCtrl"),
            "{f}: every shipped tree runs the MG"
        );
        assert!(dot.stdout.starts_with("digraph ") && dot.stdout.trim_end().ends_with('}'));
        assert_eq!(
            dot.stdout.matches('{').count(),
            dot.stdout.matches('}').count()
        );
    }
}

#[test]
fn the_fig6_tree_has_its_three_branches_in_tick_order() {
    let run = ebt(&["tree", "skills/insert.skill"]);
    assert_eq!(run.code, 0);
    let lines: Vec<&str> = run.stdout.lines().collect();
    assert!(lines[0].starts_with("insert_piston : Insert  [Parallel]"));
    let order: Vec<&str> = [
        "behaviours",
        "base",
        "done",
        "push",
        "align",
        "shake",
        "check_collision",
        "Wait(5 s)",
        "MotionCtrl",
    ]
    .into_iter()
    .collect();
    let mut at = 0;
    for name in order {
        let found = lines[at..]
            .iter()
            .position(|l| l.contains(name))
            .unwrap_or_else(|| panic!("{name} missing after line {at}:\n{}", run.stdout));
        at += found;
    }
    assert!(run.stdout.contains(
        "check_collision : CheckCollision  [Serial*]  pre { property(> gripper[ForceNorm] 10 N)"
    ));
    assert!(run.stdout.contains(
        "ConfigMotion(A_F.x: 10 N, A_F.y: 10 N, f_F.x: 2 Hz, f_F.y: 2 Hz, phi_F.y: 90 deg)"
    ));
}

#[test]
fn a_file_with_several_roots_takes_skill() {
    let dir = root().join("tests/integration");
    let f = "corpus/several_roots.skill";
    let bad = crate::binary::ebt_in(&dir, &["check", f]);
    assert_eq!(bad.code, 2);
    assert!(bad.stderr.contains("--skill insert_a"), "{}", bad.stderr);
    let good = crate::binary::ebt_in(&dir, &["check", f, "--skill", "insert_b"]);
    assert_eq!(good.code, 0, "{}", good.stderr);
    assert!(good.stdout.contains("root `insert_b`"));
    let typo = crate::binary::ebt_in(&dir, &["tree", f, "--skill", "insert_c"]);
    assert_eq!(typo.code, 2);
    assert!(
        typo.stderr.contains("did you mean `insert_"),
        "{}",
        typo.stderr
    );
}

#[test]
fn warnings_do_not_fail_the_check() {
    let dir = tempdir();
    let f = dir.join("warn.skill");
    std::fs::write(&f, "skill root { children { ConfigMotion(k.z: 0 N/m) } }\nskill spare { children { MotionCtrl } }\n").unwrap();
    let run = ebt(&["check", f.to_str().unwrap(), "--skill", "root"]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert!(run.stderr.contains("ebt::no-motion-ctrl"), "{}", run.stderr);
    std::fs::write(&f, "skill root { children { MotionCtrl } }\nskill spare { children { root } }\nskill lone { children { Wait(1 s) } }\n").unwrap();
    let run = ebt(&["check", f.to_str().unwrap(), "--format", "json"]);
    assert_eq!(run.code, 2, "two roots: spare and lone");
    let run = ebt(&[
        "check",
        f.to_str().unwrap(),
        "--skill",
        "spare",
        "--format",
        "json",
    ]);
    assert_eq!(run.code, 0);
    let doc: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
    assert_eq!(doc["valid"], true);
    assert_eq!(doc["files"][0]["root"], "spare");
}

#[test]
fn usage_errors_exit_2_and_help_exits_0() {
    assert_eq!(ebt(&[]).code, 2);
    assert_eq!(ebt(&["frobnicate"]).code, 2);
    assert_eq!(ebt(&["check"]).code, 2, "check needs a file");
    assert_eq!(
        ebt(&["check", "skills/insert.skill", "--format", "yaml"]).code,
        2
    );
    let help = ebt(&["check", "--help"]);
    assert_eq!(help.code, 0);
    assert!(help.stdout.contains("--format"));
    assert_eq!(ebt(&["tree", "--help"]).code, 0);
    let version = ebt(&["--version"]);
    assert_eq!(version.code, 0);
    assert!(version.stdout.starts_with("ebt "));
}

#[test]
fn a_missing_file_is_a_diagnostic() {
    let run = ebt(&["check", "skills/nope.skill"]);
    assert_eq!(run.code, 2);
    assert!(
        run.stderr.contains("cannot read `skills/nope.skill`"),
        "{}",
        run.stderr
    );
    let run = ebt(&["check", "skills"]);
    assert_eq!(run.code, 2);
    assert!(run.stderr.contains("directory"), "{}", run.stderr);
}

#[test]
fn use_shares_skills_between_files() {
    let run = ebt(&["tree", "skills/guarded_search.skill"]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    // `seated`, `guarded_down` and `circle` are declared in motions.skill.
    for name in [
        "seated : Seated",
        "guarded_down : GuardedMotion",
        "circle : CircularSearch",
    ] {
        assert!(run.stdout.contains(name), "{name}:\n{}", run.stdout);
    }
}

/// A fresh directory under the target directory, for files a test writes.
pub(crate) fn tempdir() -> std::path::PathBuf {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static N: AtomicUsize = AtomicUsize::new(0);
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!(
        // No hyphen: the diagnostics' wrapping may break a path at one.
        "t{}_{}",
        std::process::id(),
        N.fetch_add(1, Ordering::Relaxed)
    ));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn every_shipped_skill_runs_on_the_block_world() {
    let dir = tempdir();
    // Free space has no contact: guarded motion is given one from t = 2 s, an 8 N reaction
    // (over the 5 N that detects it, and equal to the press, as a rigid surface would give).
    let touched = dir.join("touched.yaml");
    let block = std::fs::read_to_string(root().join("worlds/block.yaml")).unwrap();
    std::fs::write(
        &touched,
        format!("{block}\nscript:\n  - {{ at: 2 s, force: [0, 0, 8] }}\n"),
    )
    .unwrap();
    for f in shipped_skills() {
        if std::fs::read_to_string(root().join(&f))
            .unwrap()
            .lines()
            .any(|l| l.trim() == "library")
        {
            continue;
        }
        for runtime in ["rapier", "free"] {
            let world = if runtime == "free" && f.ends_with("guarded_motion.skill") {
                touched.to_str().unwrap().to_string()
            } else {
                "worlds/block.yaml".to_string()
            };
            let run = ebt(&[
                "run",
                &f,
                "--world",
                &world,
                "--runtime",
                runtime,
                "--format",
                "json",
            ]);
            let doc: serde_json::Value = serde_json::from_str(&run.stdout)
                .unwrap_or_else(|e| panic!("{f} ({runtime}): {e}: {}", run.stderr));
            assert_eq!(doc["runtime"], runtime);
            // The block world's referee judges an insertion: the skills that only align,
            // search or withdraw succeed as trees and end well above the seat.
            // So does the guarded motion in free space, stopped where the scripted contact
            // comes at 2 s.
            let partial = ["aligning", "circular_search", "withdrawal"]
                .iter()
                .any(|p| f.ends_with(&format!("{p}.skill")))
                || (runtime == "free" && f.ends_with("guarded_motion.skill"));
            if partial {
                assert_eq!(run.code, 1, "{f} ({runtime}): {}", run.stdout);
                assert_eq!(doc["cause"]["condition"], "goal", "{f} ({runtime})");
                assert!(doc["goal"]["depth"].as_f64().unwrap() > 0.05, "{f}: {doc}");
                assert!(
                    doc["reason"]
                        .as_str()
                        .unwrap()
                        .starts_with("the root skill succeeded")
                );
            } else {
                assert_eq!(run.code, 0, "{f} ({runtime}): {}{}", run.stdout, run.stderr);
                assert_eq!(doc["outcome"], "success", "{f}");
                assert_eq!(doc["goal"]["met"], true, "{f}");
            }
        }
    }
}

#[test]
fn every_shipped_skill_runs_on_every_shipped_world() {
    // Every file of skills/ with a root grounds and runs in every world of worlds/
    // but the free-space one, which has no task objects to bind: there a skill with
    // params is refused by a grounding diagnostic. The libraries (no root) are
    // refused as such.
    let mut worlds: Vec<String> = std::fs::read_dir(root().join("worlds"))
        .unwrap()
        .map(|e| format!("worlds/{}", e.unwrap().file_name().to_string_lossy()))
        .collect();
    worlds.sort();
    assert!(worlds.len() >= 2);
    for w in &worlds {
        for f in shipped_skills() {
            let r = ebt(&["run", &f, "--world", w, "--max-time", "0.1"]);
            if r.stderr.contains("is a library and has no root") {
                assert!(
                    ["skills/insertion.skill", "skills/motions.skill"].contains(&f.as_str()),
                    "{f}"
                );
                continue;
            }
            if w == "worlds/free_space.yaml" && r.code == 2 {
                assert!(
                    r.stderr.contains("ebt::grounding"),
                    "{f} on {w}:\n{}",
                    r.stderr
                );
                continue;
            }
            assert_ne!(r.code, 2, "{f} on {w}:\n{}", r.stderr);
        }
    }
}

//! The build that computed a result: `ebt --version` and a shard's identity name the
//! git commit of the checkout it was built from, so shards of different builds of
//! one version number do not merge.

use std::process::Command;

use serde_json::Value;

use crate::binary::{ebt, ebt_in, root};
use crate::cli::tempdir;

/// `git rev-parse --short=12 HEAD` of the checkout, if it is one.
fn head() -> Option<String> {
    let out = Command::new("git")
        .args(["rev-parse", "--short=12", "HEAD"])
        .current_dir(root())
        .output()
        .ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

#[test]
fn the_version_names_the_commit_of_the_checkout() {
    let r = ebt(&["--version"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let version = env!("CARGO_PKG_VERSION");
    match head() {
        Some(commit) => assert!(
            r.stdout.starts_with(&format!("ebt {version} ({commit}")),
            "want the commit {commit} in `{}`",
            r.stdout
        ),
        None => assert_eq!(r.stdout.trim(), format!("ebt {version}")),
    }
}

#[test]
fn shards_of_different_builds_are_refused_naming_both() {
    let dir = tempdir();
    let at = |p: &str| root().join(p).to_str().unwrap().to_string();
    let (skill, world) = (at("skills/insert.skill"), at("worlds/block.yaml"));
    for (i, name) in ["a.json", "b.json"].iter().enumerate() {
        let shard = format!("{i}/2");
        let r = ebt_in(
            &dir,
            &[
                "sweep",
                &skill,
                "--world",
                &world,
                "--runtime",
                "free",
                "--vary",
                "block.error.position.x=0..2mm",
                "--bins",
                "0,1mm,2mm",
                "--trials",
                "2",
                "--max-time",
                "2",
                "--shard",
                &shard,
                "-o",
                name,
            ],
        );
        assert_eq!(r.code, 0, "{}", r.stderr);
    }
    let read = |n: &str| -> Value {
        serde_json::from_str(&std::fs::read_to_string(dir.join(n)).unwrap()).unwrap()
    };
    let a = read("a.json");
    let ours = a["shard"]["identity"]["ebt"].as_str().unwrap().to_string();
    let printed = ebt(&["--version"]).stdout;
    assert_eq!(
        printed.trim(),
        format!("ebt {ours}"),
        "the identity is the build's"
    );
    if let Some(commit) = head() {
        assert!(ours.contains(&commit), "{ours} names no commit {commit}");
    }
    // Another build of the same version number: only a hand edit can make one here.
    let mut b = read("b.json");
    let other = format!("{} (000000000000)", env!("CARGO_PKG_VERSION"));
    b["shard"]["identity"]["ebt"] = other.clone().into();
    std::fs::write(dir.join("b.json"), b.to_string()).unwrap();
    let r = ebt_in(&dir, &["merge", "a.json", "b.json"]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    let want = format!("shard `b.json` was run with ebt {other}, shard `a.json` with {ours}");
    assert!(
        crate::binary::unwrapped(&r.stderr).contains(&want),
        "want `{want}` in:\n{}",
        r.stderr
    );
}

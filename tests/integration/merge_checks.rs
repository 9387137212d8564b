//! What `ebt merge` and `ebt sweep --resume` check (docs/scale-out.md): a shard's
//! identity is everything that can change an outcome, and its counts are
//! recomputed from its trials' outcomes, never trusted.

use std::path::{Path, PathBuf};

use serde_json::Value;

use crate::binary::{Run, ebt_in, root};
use crate::cli::tempdir;

/// A small sweep (3 bins of 3 trials) from anywhere: the skill and world by absolute path.
fn base() -> Vec<String> {
    let at = |p: &str| root().join(p).to_str().unwrap().to_string();
    [
        "sweep",
        &at("skills/insert.skill"),
        "--world",
        &at("worlds/block.yaml"),
        "--runtime",
        "free",
        "--vary",
        "block.error.position.x=0..8mm",
        "--bins",
        "0,1mm,3mm,8mm",
        "--trials",
        "3",
        "--max-time",
        "4",
        "--seed",
        "11",
    ]
    .map(String::from)
    .to_vec()
}

/// Runs `ebt ARGS` in `dir`.
fn run(dir: &Path, args: &[String]) -> Run {
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    ebt_in(dir, &args)
}

/// The base sweep with `extra` flags: a flag the base has takes the new value, others are added.
fn with(extra: &[&str]) -> Vec<String> {
    let mut args = base();
    let mut i = 0;
    while i < extra.len() {
        let flag = extra[i];
        let value = extra.get(i + 1).filter(|v| !v.starts_with("--"));
        match (args.iter().position(|a| a == flag), value) {
            (Some(at), Some(v)) => args[at + 1] = v.to_string(),
            (_, v) => args.extend(std::iter::once(flag).chain(v.copied()).map(String::from)),
        }
        i += 1 + usize::from(value.is_some());
    }
    args
}

/// The base sweep with `extra` flags, as shard `shard` written to `dir/name`.
fn part(dir: &Path, name: &str, shard: &str, extra: &[&str]) -> PathBuf {
    let mut args = with(extra);
    args.extend(["--shard", shard, "-o", name].map(String::from));
    let r = run(dir, &args);
    assert_eq!(r.code, 0, "{args:?}: {}", r.stderr);
    dir.join(name)
}

fn merge(dir: &Path, names: &[&str]) -> Run {
    let mut args = vec!["merge".to_string()];
    args.extend(names.iter().map(ToString::to_string));
    run(dir, &args)
}

fn read(p: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

fn write(p: &Path, v: &Value) {
    std::fs::write(p, v.to_string()).unwrap();
}

/// Asserts `r` is exit 2 with `want` in its message.
fn refused(r: &Run, want: &str) {
    assert_eq!(
        r.code, 2,
        "want `{want}`, got exit {}: {}",
        r.code, r.stderr
    );
    assert!(r.stderr.contains(want), "want `{want}` in:\n{}", r.stderr);
}

#[test]
fn merge_names_the_field_in_which_shards_differ_and_both_values() {
    let dir = tempdir();
    part(&dir, "a.json", "0/2", &[]);
    let version = env!("CARGO_PKG_VERSION");
    let cases: [(&[&str], String); 10] = [
        (&["--max-time", "3"], "--max-time 3 s, shard `a.json` with 4 s".into()),
        (&["--runtime", "rapier"], "--runtime rapier, shard `a.json` with free".into()),
        (&["--no-early-end"], "early end off (--no-early-end), shard `a.json` with on".into()),
        (
            &["--set", "robot.mass=3"],
            "--set robot.mass=3, shard `a.json` with (none)".into(),
        ),
        (&["--seed", "12"], "--seed 12, shard `a.json` with 11".into()),
        (&["--trials", "4"], "--trials 4, shard `a.json` with 3".into()),
        (
            &["--bins", "0,2mm,3mm,8mm"],
            "--bins block.error.position.x=0,0.002,0.003,0.008, shard `a.json` with block.error.position.x=0,0.001,0.003,0.008".into(),
        ),
        (
            &["--vary", "misalignment=0..8mm"],
            "--vary misalignment, shard `a.json` with block.error.position.x".into(),
        ),
        (
            &["--skill", "align"],
            "root skill `align`, shard `a.json` with `insert_piston`".into(),
        ),
        (&[], format!("ebt 0.0.1, shard `a.json` with {version}")),
    ];
    for (i, (extra, want)) in cases.iter().enumerate() {
        let name = format!("b{i}.json");
        let b = part(&dir, &name, "1/2", extra);
        if extra.is_empty() {
            // Another version of ebt wrote it: only a hand edit can show that here.
            let mut v = read(&b);
            v["shard"]["identity"]["ebt"] = "0.0.1".into();
            write(&b, &v);
        }
        let r = merge(&dir, &["a.json", &name]);
        refused(&r, &format!("shard `{name}` was run with {want}"));
    }
}

#[test]
fn a_skill_file_reached_through_use_is_part_of_the_identity() {
    let dir = tempdir();
    for f in ["insert_a.skill", "insertion.skill"] {
        std::fs::copy(root().join("skills").join(f), dir.join(f)).unwrap();
    }
    let piston = root().join("worlds/piston.yaml");
    let args = |shard: &str, out: &str| {
        [
            "sweep",
            "insert_a.skill",
            "--world",
            piston.to_str().unwrap(),
            "--runtime",
            "free",
            "--vary",
            "misalignment=0..3mm",
            "--bins",
            "0,3mm",
            "--trials",
            "2",
            "--max-time",
            "1",
            "--shard",
            shard,
            "-o",
            out,
        ]
        .map(String::from)
        .to_vec()
    };
    assert_eq!(run(&dir, &args("0/2", "a.json")).code, 0);
    let used = dir.join("insertion.skill");
    let text = std::fs::read_to_string(&used).unwrap();
    std::fs::write(&used, format!("{text}\n# edited\n")).unwrap();
    assert_eq!(run(&dir, &args("1/2", "b.json")).code, 0);
    let r = merge(&dir, &["a.json", "b.json"]);
    refused(
        &r,
        "shard `b.json` was run with skill files (the entry file and every file it uses) of content hash",
    );
}

#[test]
fn resume_refuses_a_checkpoint_of_another_sweep_naming_the_field() {
    let dir = tempdir();
    part(&dir, "ck.json", "0/1", &[]);
    let mut args = with(&["--max-time", "3"]);
    args.extend(["--shard", "0/1", "--resume", "ck.json"].map(String::from));
    refused(
        &run(&dir, &args),
        "cannot resume from `ck.json`: it was run with --max-time 4 s, this sweep with 3 s",
    );
    let mut args = with(&["--runtime", "rapier"]);
    args.extend(["--shard", "0/1", "--resume", "ck.json"].map(String::from));
    refused(
        &run(&dir, &args),
        "cannot resume from `ck.json`: it was run with --runtime free, this sweep with rapier",
    );
}

#[test]
fn shards_without_an_identity_or_outcomes_cannot_be_verified() {
    let dir = tempdir();
    let p = part(&dir, "old.json", "0/1", &[]);
    // A shard as an older ebt wrote it: index, count, hashes and `done` only.
    let mut v = read(&p);
    let shard = v["shard"].as_object_mut().unwrap();
    shard
        .retain(|k, _| ["index", "count", "file_hash", "world_hash", "done"].contains(&k.as_str()));
    write(&p, &v);
    refused(&merge(&dir, &["old.json"]), "`old.json` cannot be verified");
    let mut args = base();
    args.extend(["--shard", "0/1", "--resume", "old.json"].map(String::from));
    refused(
        &run(&dir, &args),
        "cannot resume from `old.json`: it cannot be verified",
    );
}

#[test]
fn hand_edited_counts_are_refused_with_the_file_and_the_reason() {
    let dir = tempdir();
    let p = part(&dir, "p.json", "0/1", &[]);
    let good = read(&p);
    assert_eq!(merge(&dir, &["p.json"]).code, 0);
    type Edit = fn(&mut Value);
    let edits: [(Edit, &str); 6] = [
        (
            |v| v["bins"][0]["successes"] = 99.into(),
            "bin 0 counts 99 successes of 3 trials",
        ),
        (
            |v| v["bins"][1]["trials"] = 4.into(),
            "bin 1 counts 4 trials, more than the sweep's 3 per bin",
        ),
        (
            |v| {
                // Plausible, but not what the trials gave.
                v["bins"][2]["successes"] = 1.into();
                v["bins"][2]["timeouts"] = 2.into();
                v["bins"][2]["failures"].as_array_mut().unwrap().pop();
            },
            "bin 2 counts 1 success, but its trials' outcomes give 0",
        ),
        (
            |v| {
                v["bins"][0]["failures"].as_array_mut().unwrap().pop();
            },
            "bin 0 lists 2 failures and omits 0, but 3 of its trials did not succeed",
        ),
        (
            |v| v["bins"][0]["failures"][0]["seed"] = "12345".into(),
            "the failure of trial 0 has seed 12345, but the sweep gives trial 0 seed",
        ),
        (
            |v| v["shard"]["count"] = 1_000_000_000_000_000_000u64.into(),
            "its trials' outcomes cover 9 trials, but shard 0/1000000000000000000 of the sweep has 1",
        ),
    ];
    for (edit, want) in edits {
        let mut v = good.clone();
        edit(&mut v);
        write(&p, &v);
        refused(&merge(&dir, &["p.json"]), &format!("`p.json`: {want}"));
    }
    // Truncated: the file and the reason.
    let text = good.to_string();
    std::fs::write(&p, &text[..text.len() / 2]).unwrap();
    refused(
        &merge(&dir, &["p.json"]),
        "`p.json` is not a sweep result: EOF",
    );
}

/// A shard run to its first checkpoint and killed: the checkpoint's path.
fn interrupted(dir: &Path, args: &[String]) -> PathBuf {
    let ck = dir.join("ck.json");
    let mut first = args.to_vec();
    first.extend(["--shard", "0/1", "-o", "ck.json"].map(String::from));
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_ebt"))
        .args(&first)
        .current_dir(dir)
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let start = std::time::Instant::now();
    while !ck.exists() && start.elapsed() < std::time::Duration::from_secs(30) {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    ck
}

#[test]
fn a_widened_done_range_is_refused_by_merge_and_rerun_by_resume() {
    let dir = tempdir();
    // 2000 trials on one thread: seconds, so that the first checkpoint (after 1 s) is partial.
    let args = with(&["--bins", "0,8mm", "--trials", "2000", "--jobs", "1"]);
    let ck = interrupted(&dir, &args);
    let mut v = read(&ck);
    let counted = v["bins"][0]["trials"].as_u64().unwrap();
    assert!(counted > 0 && counted < 2000, "killed mid-run: {counted}");
    v["shard"]["done"] = serde_json::json!([[0, 2000]]);
    write(&ck, &v);
    refused(
        &merge(&dir, &["ck.json"]),
        &format!(
            "`ck.json`: its `done` ranges claim 2000 trials done, but its trials' outcomes record {counted}"
        ),
    );
    let mut again = args.clone();
    again.extend(["--shard", "0/1", "--resume", "ck.json"].map(String::from));
    let r = run(&dir, &again);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let merged = merge(&dir, &["ck.json"]);
    assert_eq!(merged.code, 0, "{}", merged.stderr);
    let mut whole = args.clone();
    whole.extend(["--format", "json"].map(String::from));
    let whole = run(&dir, &whole);
    assert_eq!(merged.stdout, whole.stdout, "every trial counted once");
}

/// docs/scale-out.md's list of checks: `- **TAG**: what ... ``ERROR``` per line.
fn listed_checks() -> Vec<(String, String)> {
    let text = std::fs::read_to_string(root().join("docs/scale-out.md")).unwrap();
    let section = text
        .split("\n## What merge and resume check\n")
        .nth(1)
        .expect("docs/scale-out.md has a section `What merge and resume check`");
    let section = section.split("\n## ").next().unwrap();
    // List items may wrap: join each item's lines.
    let mut items: Vec<String> = Vec::new();
    for line in section.lines() {
        match (line.strip_prefix("- "), items.last_mut()) {
            (Some(item), _) => items.push(item.to_string()),
            (None, Some(last)) if line.starts_with("  ") => {
                last.push(' ');
                last.push_str(line.trim());
            }
            _ => {}
        }
    }
    items
        .iter()
        .map(|item| {
            let tag = item
                .strip_prefix("**")
                .and_then(|t| t.split_once("**"))
                .unwrap();
            let error = item
                .split_once("`` ")
                .and_then(|(_, e)| e.split_once(" ``"));
            let error = error.unwrap_or_else(|| panic!("no ``error`` in: {item}")).0;
            (tag.0.to_string(), error.to_string())
        })
        .collect()
}

/// Shards 0/2 and 1/2 of the base sweep, the second with a made-up monitor
/// (never touched, in plain form): merged.
fn made_up_monitor(dir: &Path) -> Run {
    part(dir, "a.json", "0/2", &[]);
    let b = part(dir, "b.json", "1/2", &[]);
    set_monitors(&b, &|m, column| {
        let made_up = if column {
            "0".repeat(4).into()
        } else {
            serde_json::json!({"successes": 0, "trials": 0})
        };
        m.insert("made_up".into(), made_up);
    });
    merge(dir, &["a.json", "b.json"])
}

/// Sets up the files of one listed check in `dir` and runs it: `p.json` is a
/// complete shard 0/1 of the base sweep, `a.json`/`b.json` are made per check.
fn listed_check(dir: &Path, tag: &str) -> Run {
    let edit = |f: &dyn Fn(&mut Value)| {
        let p = dir.join("a.json");
        std::fs::copy(dir.join("p.json"), &p).unwrap();
        let mut v = read(&p);
        f(&mut v);
        write(&p, &v);
    };
    let resume = |extra: &[&str], shard: &str| {
        let mut args = with(extra);
        args.extend(["--shard", shard, "--resume", "a.json"].map(String::from));
        run(dir, &args)
    };
    match tag {
        "json" => {
            let text = std::fs::read_to_string(dir.join("p.json")).unwrap();
            std::fs::write(dir.join("a.json"), &text[..100]).unwrap();
        }
        "shard" => {
            let mut args = base();
            args.extend(["-o", "a.json"].map(String::from));
            assert_eq!(run(dir, &args).code, 0);
        }
        "verifiable" => edit(&|v| {
            let s = v["shard"].as_object_mut().unwrap();
            s.remove("identity");
            s.remove("record");
        }),
        "identity" => {
            part(dir, "a.json", "0/2", &[]);
            part(dir, "b.json", "1/2", &["--max-time", "3"]);
            return merge(dir, &["a.json", "b.json"]);
        }
        "index" => edit(&|v| v["shard"]["index"] = 3.into()),
        "length" => edit(&|v| v["shard"]["count"] = 2.into()),
        "letters" => edit(&|v| {
            v["shard"]["record"]["outcomes"] = "TTTTXTTTT".into();
        }),
        "per-bin" => edit(&|v| v["bins"][1]["trials"] = 4.into()),
        "impossible" => edit(&|v| v["bins"][0]["successes"] = 99.into()),
        "recount" => edit(&|v| {
            v["bins"][2]["successes"] = 1.into();
            v["bins"][2]["timeouts"] = 2.into();
            v["bins"][2]["failures"].as_array_mut().unwrap().pop();
        }),
        "failures" => edit(&|v| {
            v["bins"][0]["failures"].as_array_mut().unwrap().pop();
        }),
        "failure" => edit(&|v| v["bins"][0]["failures"][0]["seed"] = "12345".into()),
        "done" => edit(&|v| v["shard"]["done"] = serde_json::json!([[0, 10]])),
        "interrupted" => edit(&|v| {
            // The last trial not run yet: as a checkpoint has it.
            v["shard"]["record"]["outcomes"] = "TTTTTTTT.".into();
            v["shard"]["done"] = serde_json::json!([[0, 8]]);
            v["bins"][2]["trials"] = 2.into();
            v["bins"][2]["timeouts"] = 2.into();
            v["bins"][2]["failures"].as_array_mut().unwrap().pop();
        }),
        "monitors" => return made_up_monitor(dir),
        "repeated" => return merge(dir, &["p.json", "p.json"]),
        "missing" => {
            part(dir, "a.json", "1/3", &[]);
        }
        "resume-shard" => {
            part(dir, "a.json", "0/2", &[]);
            return resume(&[], "1/2");
        }
        "resume-identity" => {
            std::fs::copy(dir.join("p.json"), dir.join("a.json")).unwrap();
            return resume(&["--max-time", "3"], "0/1");
        }
        other => panic!("docs/scale-out.md lists a check `{other}` this test does not know"),
    }
    merge(dir, &["a.json"])
}

#[test]
fn scale_out_lists_each_check_with_the_error_it_gives() {
    let checks = listed_checks();
    assert!(checks.len() >= 15, "{checks:?}");
    let first = tempdir();
    part(&first, "p.json", "0/1", &[]);
    for (tag, want) in checks {
        let dir = tempdir();
        std::fs::copy(first.join("p.json"), dir.join("p.json")).unwrap();
        let r = listed_check(&dir, &tag);
        assert_eq!(r.code, 2, "{tag}: exit {}: {}", r.code, r.stderr);
        let said = crate::binary::unwrapped(&r.stderr);
        assert!(said.contains(&want), "{tag}: want\n{want}\nin\n{said}");
    }
}

#[test]
fn the_paths_the_files_were_given_by_do_not_make_another_sweep() {
    // Same contents by other paths: relative from the repository, `./`-prefixed,
    // absolute from another working directory (a cluster task's).
    let dir = tempdir();
    let rel = |skill: &str, world: &str, shard: &str, out: &Path| {
        let mut args = base();
        args[1] = skill.into();
        args[3] = world.into();
        args.extend(["--shard", shard, "-o", out.to_str().unwrap()].map(String::from));
        args
    };
    let a = dir.join("a.json");
    let r = run(
        &root(),
        &rel("skills/insert.skill", "worlds/block.yaml", "0/2", &a),
    );
    assert_eq!(r.code, 0, "{}", r.stderr);
    let b = dir.join("b.json");
    let r = run(
        &root(),
        &rel("./skills/insert.skill", "./worlds/block.yaml", "1/2", &b),
    );
    assert_eq!(r.code, 0, "{}", r.stderr);
    part(&dir, "c.json", "1/2", &[]);
    for other in ["b.json", "c.json"] {
        let r = merge(&dir, &["a.json", other]);
        assert_eq!(r.code, 0, "a.json and {other}: {}", r.stderr);
    }
    // A checkpoint resumes by another path to the same files.
    let mut args = base();
    args.extend(["--shard", "0/2", "--resume", a.to_str().unwrap()].map(String::from));
    let r = run(&dir, &args);
    assert_eq!(r.code, 0, "{}", r.stderr);
}

/// A part's contact monitors: its record's columns and every bin's counts.
fn set_monitors(p: &Path, edit: &dyn Fn(&mut serde_json::Map<String, Value>, bool)) {
    let mut v = read(p);
    edit(
        v["shard"]["record"]["touched"].as_object_mut().unwrap(),
        true,
    );
    for bin in v["bins"].as_array_mut().unwrap() {
        edit(bin["contacts"].as_object_mut().unwrap(), false);
    }
    write(p, &v);
}

#[test]
fn parts_whose_contact_monitors_differ_are_refused_naming_both_sets() {
    let dir = tempdir();
    let piston = root().join("worlds/piston.yaml");
    let skill = root().join("skills/insert_a.skill");
    let shard = |s: &str, out: &str| {
        let mut args = base();
        args[1] = skill.to_str().unwrap().into();
        args[3] = piston.to_str().unwrap().into();
        args[7] = "misalignment=0..3mm".into();
        args[9] = "0,3mm".into();
        args[13] = "1".into();
        args.extend(["--shard", s, "-o", out].map(String::from));
        let r = run(&dir, &args);
        assert_eq!(r.code, 0, "{}", r.stderr);
    };
    shard("0/2", "a.json");
    shard("1/2", "b.json");
    assert_eq!(merge(&dir, &["a.json", "b.json"]).code, 0);
    let b = dir.join("b.json");
    let good = std::fs::read(&b).unwrap();
    // `rod_strike` removed from one shard: its touches would be dropped.
    set_monitors(&b, &|m, _| {
        m.remove("rod_strike");
    });
    refused(
        &merge(&dir, &["a.json", "b.json"]),
        "`b.json` records the contact monitors (none), but `a.json` records `rod_strike`",
    );
    // A made-up monitor beside it.
    std::fs::write(&b, &good).unwrap();
    set_monitors(&b, &|m, column| {
        let made_up = if column {
            // Never touched: `0` wherever a trial ran, run by run.
            let runs = m["rod_strike"].as_array().unwrap().iter();
            let runs = runs.map(|t| {
                let t = t.as_str().unwrap();
                let (n, c) = t.split_at(t.len() - 1);
                format!("{n}{}", if c == "." { "." } else { "0" })
            });
            runs.collect::<Vec<_>>().into()
        } else {
            serde_json::json!({"successes": 0, "trials": 0})
        };
        m.insert("made_up".into(), made_up);
    });
    refused(
        &merge(&dir, &["a.json", "b.json"]),
        "`b.json` records the contact monitors `made_up` and `rod_strike`, but `a.json` records `rod_strike`",
    );
}

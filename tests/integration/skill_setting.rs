//! `--set skill.NAME.PARAM.AXIS=VALUE`: a skill's literal replaced for a run or a sweep
//! trial, checked against the motion generator's closed form.

use crate::binary::{ebt, ebt_json};
use crate::cli::tempdir;

const PUSH: &str = "skill root { processor: Parallel children { push, MotionCtrl } }
skill push { children { ConfigMotion(k.z: 0 N/m, c_F.z: -40 N) } }";

/// The end effector's vertical speed at the end of a 3 s run in free space.
fn descent(extra: &[&str]) -> f64 {
    let dir = tempdir();
    let skill = dir.join("push.skill");
    std::fs::write(&skill, PUSH).unwrap();
    let trace = dir.join("t.csv");
    let mut args = vec![
        "run",
        skill.to_str().unwrap(),
        "--world",
        "worlds/free_space.yaml",
        "--runtime",
        "free",
        "--max-time",
        "3",
        "--trace",
        trace.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let r = ebt(&args);
    assert_eq!(r.code, 1, "a time-out: {}", r.stderr);
    let text = std::fs::read_to_string(&trace).unwrap();
    let last = text.lines().last().unwrap();
    last.split(',').nth(6).unwrap().parse().unwrap()
}

#[test]
fn a_replaced_force_descends_at_its_own_c_over_b() {
    // free_space.yaml: b = m a_max / (2 v_max) = 1000 N s/m; 3 s is 30 time constants m/b.
    let written = descent(&[]);
    assert!((written + 0.040).abs() < 0.040 * 0.005, "{written}");
    let replaced = descent(&["--set", "skill.push.c_F.z=-20N"]);
    assert!((replaced + 0.020).abs() < 0.020 * 0.005, "{replaced}");
}

#[test]
fn a_skill_setting_that_changes_nothing_or_has_the_wrong_unit_is_refused() {
    let dir = tempdir();
    let skill = dir.join("push.skill");
    std::fs::write(&skill, PUSH).unwrap();
    let run = |set: &str| {
        ebt(&[
            "run",
            skill.to_str().unwrap(),
            "--world",
            "worlds/free_space.yaml",
            "--set",
            set,
        ])
    };
    let r = run("skill.psh.c_F.z=-20N");
    assert_eq!(r.code, 2);
    assert!(
        r.stderr.contains("ebt::bad-set") && r.stderr.contains("did you mean `push`?"),
        "{}",
        r.stderr
    );
    let r = run("skill.push.A_F.z=5N");
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("sets `A_F.z`"), "{}", r.stderr);
    let r = run("skill.push.c_F.z=-20mm");
    assert_eq!(r.code, 2);
    assert!(
        r.stderr.contains("ebt::dimension") && r.stderr.contains("a force"),
        "{}",
        r.stderr
    );
    let r = run("skill.push.c_F=-20N");
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("name one (`c_F.z`)"), "{}", r.stderr);
}

#[test]
fn a_sweep_varies_a_skill_setting() {
    let dir = tempdir();
    let skill = dir.join("push.skill");
    std::fs::write(&skill, PUSH).unwrap();
    let (code, doc) = ebt_json(&[
        "sweep",
        skill.to_str().unwrap(),
        "--world",
        "worlds/free_space.yaml",
        "--runtime",
        "free",
        "--vary",
        "skill.push.c_F.z=-40N..-20N",
        "--bins",
        "-40N,-30N,-20N",
        "--trials",
        "2",
        "--max-time",
        "0.2",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{doc}");
    assert_eq!(doc["key"], "skill.push.c_F.z");
    let failure = &doc["bins"][1]["failures"][0];
    let v = failure["value"].as_f64().unwrap();
    assert!((-30.0..=-20.0).contains(&v), "{doc}");
}

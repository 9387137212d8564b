//! Failure explanations: a failed or timed-out run names the node that decided it,
//! the condition that was false and the values it compared (`reason` and `cause`).

use crate::binary::ebt_json;
use crate::cli::tempdir;

/// Writes `skill` to a file of its own and runs it on `world` with the free runtime.
fn run(skill: &str, world: &str, extra: &[&str]) -> serde_json::Value {
    let dir = tempdir();
    let file = dir.join("why.skill");
    std::fs::write(&file, skill).unwrap();
    let file = file.to_str().unwrap();
    let mut args = vec![
        "run",
        file,
        "--world",
        world,
        "--runtime",
        "free",
        "--format",
        "json",
    ];
    args.extend_from_slice(extra);
    let (code, doc) = ebt_json(&args);
    assert_eq!(code, 1, "{doc}");
    doc
}

#[test]
fn a_false_pre_condition_names_the_skill_the_condition_and_the_intervals() {
    // The gripper (x -5..5 mm) is not within the goal frame's x extent (45..55 mm).
    let doc = run(
        "skill root { params { gripper: Gripper, goal: Frame } processor: Serial
           children { MotionCtrl, reach } }
         skill reach { params { gripper: Gripper, goal: Frame }
           pre { relation(goal, dx, gripper) } children { MotionCtrl } }",
        "worlds/free_space.yaml",
        &["--max-time", "1"],
    );
    // MotionCtrl runs forever first: the Serial never reaches `reach`; a time-out.
    assert_eq!(doc["outcome"], "timeout", "{doc}");
    let doc = run(
        "skill root { params { gripper: Gripper, goal: Frame } processor: Serial
           children { reach, MotionCtrl } }
         skill reach { params { gripper: Gripper, goal: Frame }
           pre { relation(goal, dx, gripper) } children { MotionCtrl } }",
        "worlds/free_space.yaml",
        &[],
    );
    assert_eq!(doc["outcome"], "failure", "{doc}");
    let cause = &doc["cause"];
    assert_eq!(cause["node"], "root/reach", "{doc}");
    assert_eq!(cause["condition"], "relation(goal, dx, gripper)", "{doc}");
    let v = cause["values"].as_array().unwrap();
    assert_eq!(v.len(), 2, "{doc}");
    let at = |i: usize, k: &str| v[i][k].as_f64().unwrap();
    assert_eq!(v[0]["object"], "gripper");
    assert_eq!(v[0]["axis"], "x");
    assert!((at(0, "from") + 0.005).abs() < 1e-9 && (at(0, "to") - 0.005).abs() < 1e-9);
    assert_eq!(v[1]["object"], "goal");
    assert!((at(1, "from") - 0.045).abs() < 1e-9 && (at(1, "to") - 0.055).abs() < 1e-9);
    let reason = doc["reason"].as_str().unwrap();
    assert!(
        reason.starts_with("the root skill failed: root/reach: relation(goal, dx, gripper) is false: gripper x -0.0050..0.0050 m is not during goal x 0.0450..0.0550 m (it is before it)"),
        "{reason}"
    );
}

#[test]
fn a_sensed_pre_condition_reports_what_was_sensed() {
    let doc = run(
        "skill root { params { gripper: Gripper } pre { property(> gripper[ForceNorm] 5 N) }
           children { MotionCtrl } }",
        "worlds/free_space.yaml",
        &[],
    );
    assert_eq!(doc["outcome"], "failure", "{doc}");
    let cause = &doc["cause"];
    assert_eq!(cause["node"], "root");
    assert_eq!(cause["condition"], "property(> gripper[ForceNorm] 5 N)");
    let v = &cause["values"][0];
    assert_eq!(v["object"], "gripper");
    assert_eq!(v["property"], "ForceNorm");
    assert_eq!(v["value"], 0.0);
    assert_eq!(v["op"], ">");
    assert_eq!(v["limit"], 5.0);
    assert_eq!(v["unit"], "N");
    let reason = doc["reason"].as_str().unwrap();
    assert!(
        reason.ends_with("gripper[ForceNorm] = 0.000 N, not > 5 N"),
        "{reason}"
    );
}

#[test]
fn a_processor_that_gives_up_is_the_cause() {
    let doc = run(
        "skill root { processor: Timeout(Serial, 0.5 s) children { ConfigMotion(k.z: 0 N/m), MotionCtrl } }",
        "worlds/free_space.yaml",
        &[],
    );
    assert_eq!(doc["outcome"], "failure", "{doc}");
    assert_eq!(doc["cause"]["node"], "root");
    assert_eq!(doc["cause"]["condition"], "Timeout(0.5 s)");
    assert!(
        (doc["sim_time"].as_f64().unwrap() - 0.5).abs() < 1e-9,
        "{doc}"
    );
    let reason = doc["reason"].as_str().unwrap();
    assert!(
        reason
            .ends_with("root: Timeout(0.5 s) is false: 0.5 s passed before its children finished"),
        "{reason}"
    );
}

#[test]
fn a_time_out_lists_what_was_running_and_in_force() {
    let doc = run(
        "skill root { processor: Parallel children { hold, MotionCtrl } }
         skill hold { children { ConfigMotion(k.z: 0 N/m) } }",
        "worlds/free_space.yaml",
        &["--max-time", "0.5"],
    );
    assert_eq!(doc["outcome"], "timeout", "{doc}");
    assert_eq!(doc["cause"]["node"], "root/MotionCtrl");
    assert_eq!(doc["cause"]["condition"], serde_json::Value::Null);
    assert_eq!(
        doc["cause"]["running"],
        serde_json::json!(["root/MotionCtrl"])
    );
    assert_eq!(
        doc["reason"],
        "the time limit of 0.5 s passed; still running: root/MotionCtrl (in force: root/hold/ConfigMotion)"
    );
}

#[test]
fn the_referee_says_what_it_measured() {
    // Stop where it starts: the root succeeds, 5 cm from the goal's target.
    let doc = run(
        "skill root { processor: Parallel children { ConfigMotion(stop: true), MotionCtrl } }",
        "tests/integration/worlds/free_goal.yaml",
        &[],
    );
    assert_eq!(doc["outcome"], "failure", "{doc}");
    let cause = &doc["cause"];
    assert_eq!(cause["node"], "root");
    assert_eq!(cause["condition"], "goal");
    let v = cause["values"].as_array().unwrap();
    assert_eq!(v[0]["quantity"], "depth");
    assert_eq!(v[0]["bound"], 0.001);
    assert_eq!(v[1]["quantity"], "radial");
    assert!(
        (v[1]["value"].as_f64().unwrap() - 0.05).abs() < 1e-6,
        "{doc}"
    );
    assert_eq!(v[1]["bound"], 0.0005);
    let reason = doc["reason"].as_str().unwrap();
    assert!(
        reason.contains("the goal is not met: 0.00 mm above the seat depth, 50.00 mm off the axis (the referee allows 1.00 mm and 0.50 mm)"),
        "{reason}"
    );
}

#[test]
fn a_success_has_no_cause() {
    let (code, doc) = ebt_json(&[
        "run",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{doc}");
    assert_eq!(doc["cause"], serde_json::Value::Null);
}

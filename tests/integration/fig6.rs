//! The paper's Fig. 6 tree on the block world with the contact-free runtime,
//! each behaviour of Sec. IV-B provoked by a scripted sensed force.

use crate::binary::{ebt, root};
use crate::cli::tempdir;

struct Tick {
    t: f64,
    z: f64,
    active: Vec<String>,
}

/// Runs insert.skill on block.yaml with `script` appended; returns the exit code, stdout and the trace.
fn run(script: &str, extra: &[&str]) -> (i32, String, Vec<Tick>) {
    let dir = tempdir();
    let world = dir.join("world.yaml");
    let base = std::fs::read_to_string(root().join("worlds/block.yaml")).unwrap();
    std::fs::write(&world, format!("{base}\n{script}")).unwrap();
    let trace = dir.join("trace.csv");
    // The contact-free runtime: the scripted force is the only one.
    let mut args = vec![
        "run",
        "skills/insert.skill",
        "--runtime",
        "free",
        "--world",
        world.to_str().unwrap(),
        "--trace",
        trace.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let r = ebt(&args);
    let text = std::fs::read_to_string(&trace).unwrap_or_default();
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("t,x,y,z,vx,vy,vz,fx,fy,fz,force_norm,active,qw,qx,qy,qz,tx,ty,tz"),
        "{}",
        r.stderr
    );
    let ticks = lines
        .map(|l| {
            // Paths hold no comma: `active` is the twelfth field.
            let cols: Vec<&str> = l.split(',').collect();
            Tick {
                t: cols[0].parse().unwrap(),
                z: cols[3].parse().unwrap(),
                active: cols[11]
                    .split(';')
                    .filter(|s| !s.is_empty())
                    .map(String::from)
                    .collect(),
            }
        })
        .collect();
    (r.code, r.stdout, ticks)
}

fn has(tick: &Tick, path: &str) -> bool {
    tick.active.iter().any(|a| a == path)
}

const SHAKE: &str = "insert_piston/behaviours/shake/ConfigMotion";
const RETREAT: &str = "insert_piston/behaviours/check_collision/ConfigMotion";
const DONE: &str = "insert_piston/behaviours/base/done/ConfigMotion";
const PUSH: &str = "insert_piston/behaviours/base/push/ConfigMotion";

#[test]
fn optional_branches_neither_abort_nor_end_the_task_and_done_ends_it() {
    let (code, out, ticks) = run("", &[]);
    assert_eq!(code, 0, "{out}");
    assert!(
        out.starts_with("success: the root skill succeeded"),
        "{out}"
    );
    assert!(
        ticks.iter().all(|t| !has(t, SHAKE) && !has(t, RETREAT)),
        "no force: no recovery branch ever contributes"
    );
    // The gripper starts 30 cm up; at Push's 8 cm/s the task cannot be done before 2 s.
    assert!(ticks.last().unwrap().t > 2.0);
    assert!(
        has(ticks.last().unwrap(), DONE),
        "Done is in force when the task ends"
    );
    // Settled means below the settle speed for `settle_time` (0.2 s, 4 tick periods).
    assert!(
        ticks.iter().filter(|t| has(t, DONE)).count() <= 7,
        "and it ends the task promptly"
    );
    let seat = 0.12;
    assert!(
        (ticks.last().unwrap().z - seat).abs() < 0.005,
        "the gripper stops at the seat: {}",
        ticks.last().unwrap().z
    );
}

#[test]
fn shake_contributes_only_while_its_conditions_hold() {
    let (code, out, ticks) = run(
        "script:\n  - { at: 3.9 s, for: 0.3 s, object: gripper, property: ForceNorm, value: 15 N }\n",
        &[],
    );
    assert_eq!(code, 0, "{out}");
    // Approach zone on z: the gripper's 1 cm box inside [0.15, 0.20] with 1 mm tolerance.
    let in_zone = |z: f64| z - 0.005 > 0.151 && z + 0.005 < 0.199;
    let near_edge = |z: f64| [0.156, 0.194].iter().any(|e| (z - e).abs() < 1e-4);
    let mut shaken = 0;
    for t in &ticks {
        let forced = t.t >= 3.9 - 1e-9 && t.t < 4.2 - 1e-9;
        if near_edge(t.z) {
            continue;
        }
        assert_eq!(
            has(t, SHAKE),
            forced && in_zone(t.z),
            "t = {}, z = {}",
            t.t,
            t.z
        );
        shaken += has(t, SHAKE) as usize;
    }
    assert!(shaken >= 3, "Shake ran {shaken} ticks");
    assert!(
        ticks.iter().filter(|t| has(t, SHAKE)).all(|t| has(t, PUSH)),
        "Shake is superposed on Push"
    );
}

#[test]
fn check_collision_holds_its_retreat_through_the_whole_wait() {
    // A 0.2 s force far above the block: the retreat must hold for the 5 s Wait.
    let (code, out, ticks) = run(
        "script:\n  - { at: 0.3 s, for: 0.2 s, object: gripper, property: ForceNorm, value: 15 N }\n",
        &[],
    );
    assert_eq!(code, 0, "{out}");
    let held: Vec<f64> = ticks
        .iter()
        .filter(|t| has(t, RETREAT))
        .map(|t| t.t)
        .collect();
    assert_eq!(held.len(), 100, "5 s at 20 Hz: {held:?}");
    assert!((held[0] - 0.3).abs() < 1e-6, "it starts with the force");
    assert!(
        held.windows(2).all(|w| (w[1] - w[0] - 0.05).abs() < 1e-6),
        "one unbroken retreat"
    );
    // The retreat lifts the gripper towards 20 cm above the target (z = 0.32).
    let top = ticks
        .iter()
        .filter(|t| has(t, RETREAT))
        .map(|t| t.z)
        .fold(0.0, f64::max);
    assert!(top > 0.30, "the gripper rose to {top}");
    // Then normal behaviour resumes and the task still ends with Done.
    assert!(has(ticks.last().unwrap(), DONE));
}

#[test]
fn the_same_inputs_give_the_same_trace_bytes() {
    let dir = tempdir();
    let script = "script:\n  - { at: 3.9 s, for: 0.3 s, object: gripper, property: ForceNorm, value: 15 N }\n";
    let world = dir.join("w.yaml");
    std::fs::write(
        &world,
        format!(
            "{}\n{script}",
            std::fs::read_to_string(root().join("worlds/block.yaml")).unwrap()
        ),
    )
    .unwrap();
    let mut traces = Vec::new();
    for (i, ext) in ["csv", "csv", "jsonl"].iter().enumerate() {
        let out = dir.join(format!("t{i}.{ext}"));
        let r = ebt(&[
            "run",
            "skills/insert.skill",
            "--world",
            world.to_str().unwrap(),
            "--seed",
            "7",
            "--trace",
            out.to_str().unwrap(),
        ]);
        assert_eq!(r.code, 0);
        traces.push(std::fs::read(&out).unwrap());
    }
    assert_eq!(traces[0], traces[1]);
    let first: serde_json::Value = serde_json::from_str(
        std::str::from_utf8(&traces[2])
            .unwrap()
            .lines()
            .next()
            .unwrap(),
    )
    .unwrap();
    for key in [
        "t",
        "x",
        "y",
        "z",
        "vx",
        "vy",
        "vz",
        "fx",
        "fy",
        "fz",
        "force_norm",
        "active",
    ] {
        assert!(first.get(key).is_some(), "jsonl has `{key}`");
    }
}

#[test]
fn run_reports_json_and_exit_codes() {
    let r = ebt(&[
        "run",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--format",
        "json",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let doc: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(doc["outcome"], "success");
    for key in ["sim_time", "ticks", "max_force"] {
        assert!(doc[key].is_number(), "{key}");
    }
    assert_eq!(doc["final_position"].as_array().unwrap().len(), 3);
    // Too little time: a timeout, exit 1.
    let r = ebt(&[
        "run",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--max-time",
        "0.5",
        "--format",
        "json",
    ]);
    assert_eq!(r.code, 1);
    let doc: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(doc["outcome"], "timeout");
    // An abstract gripper: the root's isGrounded(gripper) fails, exit 1.
    let r = ebt(&[
        "run",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--set",
        "gripper.id=-1",
    ]);
    assert_eq!(r.code, 1, "{}", r.stdout);
    assert!(r.stdout.starts_with("failure:"), "{}", r.stdout);
    // A world that does not fit the skills: exit 2.
    let r = ebt(&[
        "run",
        "skills/insert.skill",
        "--world",
        "tests/integration/worlds/no_cylinder.yaml",
    ]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("grounds in no object"), "{}", r.stderr);
}

#[test]
fn jsonl_traces_give_every_nodes_status_each_tick() {
    // The retreat of CheckCollision again, as JSON lines with the tree's statuses.
    let dir = tempdir();
    let world = dir.join("world.yaml");
    let base = std::fs::read_to_string(root().join("worlds/block.yaml")).unwrap();
    let script = "script:\n  - { at: 0.3 s, for: 0.2 s, object: gripper, property: ForceNorm, value: 15 N }\n";
    std::fs::write(&world, format!("{base}\n{script}")).unwrap();
    let trace = dir.join("trace.jsonl");
    let r = ebt(&[
        "run",
        "skills/insert.skill",
        "--runtime",
        "free",
        "--world",
        world.to_str().unwrap(),
        "--trace",
        trace.to_str().unwrap(),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let rows: Vec<serde_json::Value> = std::fs::read_to_string(&trace)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    let retreat = RETREAT.trim_end_matches("/ConfigMotion");
    let mut waiting = 0;
    for (k, row) in rows.iter().enumerate() {
        let nodes = row["nodes"].as_array().unwrap();
        let status = |path: &str| {
            nodes
                .iter()
                .find(|n| n["path"] == path)
                .map(|n| n["status"].as_str().unwrap().to_string())
                .unwrap_or_else(|| panic!("no node {path}"))
        };
        // The root runs until the last tick, which it ends with success.
        let root = if k + 1 == rows.len() {
            "success"
        } else {
            "running"
        };
        assert_eq!(status("insert_piston"), root, "tick {k}");
        for n in nodes {
            let (path, s) = (n["path"].as_str().unwrap(), n["status"].as_str().unwrap());
            assert!(
                ["idle", "running", "success", "failure", "skipped"].contains(&s),
                "{s}"
            );
            // A contribution that succeeded this tick is in force.
            if path.ends_with("/ConfigMotion") && s == "success" {
                let active = row["active"].as_str().unwrap();
                assert!(active.split(';').any(|a| a == path), "{path} at tick {k}");
            }
            // Below a skipped or idle node, nothing was visited.
            if s == "skipped" || s == "idle" {
                for m in nodes
                    .iter()
                    .filter(|m| m["path"].as_str().unwrap().starts_with(&format!("{path}/")))
                {
                    assert_eq!(m["status"], "idle", "{} under {path}", m["path"]);
                }
            }
        }
        waiting += usize::from(status(retreat) == "running");
    }
    // CheckCollision runs (its Wait) for the whole 5 s hold but its last tick.
    assert_eq!(waiting, 100, "ticks with the retreat running");
}

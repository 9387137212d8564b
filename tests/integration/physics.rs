//! The contact runtime on the block world: physical facts, not recorded numbers.
//! The peg is 60 mm long below the tool point, the hole 40 mm deep in a 100 mm
//! block: seated, the tool point is at z = 0.12 m; resting on the block, 0.16 m.

use crate::run::ebt;

fn run(sets: &[&str], max_time: &str) -> (i32, serde_json::Value) {
    let mut args = vec![
        "run",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--format",
        "json",
        "--max-time",
        max_time,
    ];
    for s in sets {
        args.extend_from_slice(&["--set", s]);
    }
    let r = ebt(&args);
    assert_ne!(r.code, 2, "{}", r.stderr);
    (r.code, serde_json::from_str(&r.stdout).unwrap())
}

fn z(doc: &serde_json::Value) -> f64 {
    doc["final_position"][2].as_f64().unwrap()
}

#[test]
fn an_aligned_peg_reaches_its_seat_depth() {
    let (code, doc) = run(
        &["gripper.position=[0.5, 0, 0.3]", "block.body.chamfer=0"],
        "10",
    );
    assert_eq!(code, 0, "{doc}");
    // The peg's tip on the hole's floor: within 1 mm of the seat, not through it.
    assert!((z(&doc) - 0.12).abs() < 0.001, "seated at {}", z(&doc));
}

#[test]
fn a_peg_off_the_hole_rests_on_the_block_and_feels_the_push() {
    // The block really is 5 mm from where the robot believes: only the physics knows.
    let (code, doc) = run(
        &[
            "gripper.position=[0.5, 0, 0.3]",
            "block.error.position.x=5mm",
            "block.body.chamfer=0",
        ],
        "4",
    );
    assert_eq!(code, 1, "it cannot succeed: {doc}");
    assert_eq!(doc["outcome"], "timeout");
    assert!(
        (z(&doc) - 0.16).abs() < 0.0005,
        "resting on the top face at {}",
        z(&doc)
    );
    // At rest the contact carries Push's 80 N (and Shake's 10 N circle on top).
    let f = doc["max_force"].as_f64().unwrap();
    assert!((80.0..95.0).contains(&f), "sensed {f} N");
}

#[test]
fn the_belief_drives_the_skills_and_the_truth_the_contacts() {
    // With the perception error the same run that seats the peg without it stalls.
    let (ok, _) = run(&["gripper.position=[0.5, 0, 0.3]"], "10");
    let (bad, doc) = run(
        &[
            "gripper.position=[0.5, 0, 0.3]",
            "block.error.position.y=-6mm",
        ],
        "6",
    );
    assert_eq!(ok, 0);
    assert_eq!(bad, 1);
    assert!(z(&doc) > 0.15, "the peg never entered: {}", z(&doc));
}

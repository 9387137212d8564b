//! The contact runtime on the block world: physical facts, not recorded numbers.
//! The peg is 60 mm long below the tool point, the hole 40 mm deep in a 100 mm
//! block: seated, the tool point is at z = 0.12 m; resting on the block, 0.16 m.

use crate::binary::ebt_json;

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
    ebt_json(&args)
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

/// The contact runtime of a world with a rod on a hinge, and the rod's index.
pub(crate) fn hinged(yaml: &str) -> (ebt_sim::Rapier, usize) {
    let mut sources = ebt_lang::SourceMap::default();
    let file = sources.add("hinged.yaml".into(), yaml.to_string().into());
    let world = ebt_world::parse(file, yaml, &[]).unwrap_or_else(|d| panic!("{}", d[0].message));
    let rt = ebt_sim::Rapier::new(&world).unwrap();
    (rt, world.find("rod").unwrap())
}

/// One 1 ms step with the end effector left alone.
pub(crate) fn idle(rt: &mut ebt_sim::Rapier) {
    use ebt_sim::Runtime;
    let hold = ebt_motion::Command {
        force: nalgebra::Vector3::zeros(),
        torque: nalgebra::Vector3::zeros(),
        damping: 0.0,
        angular_damping: 0.0,
    };
    let zero = nalgebra::Vector3::zeros();
    rt.step(&hold, &zero, &zero, 1e-3);
}

/// A rod hanging on a revolute joint swings with the period of a physical pendulum.
#[test]
fn a_rod_on_a_hinge_swings_with_the_pendulum_period() {
    let (l, w, m, theta0) = (0.152f64, 0.02f64, 0.5f64, 0.1f64);
    let (y, z) = ((l / 2.0) * theta0.sin(), 1.0 - (l / 2.0) * theta0.cos());
    let yaml = format!(
        "robot: {{ ee: hand }}
objects:
  hand: {{ id: 0, type: Gripper, position: [2, 0, 1] }}
  pivot: {{ id: 1, type: Pin, position: [0, 0, 1], size: [0.01, 0.01, 0.01], body: {{ kind: fixed }} }}
  rod: {{ id: 2, type: Rod, position: [0, {y}, {z}], orientation: [{theta0}, 0, 0], size: [{w}, {w}, {l}], body: {{ kind: dynamic, mass: {m} }} }}
joints:
  - {{ kind: revolute, parent: pivot, child: rod, anchor: [0, 0, 0], axis: [1, 0, 0] }}
"
    );
    let (mut rt, rod) = hinged(&yaml);
    let dt = 1e-3;
    let angle = |rt: &ebt_sim::Rapier| {
        let r = ebt_sim::Runtime::pose_of(rt, rod)
            .unwrap()
            .rotation
            .to_rotation_matrix();
        r[(2, 1)].atan2(r[(1, 1)])
    };
    let (mut crossings, mut prev) = (Vec::new(), angle(&rt));
    for n in 1..=5000 {
        idle(&mut rt);
        let a = angle(&rt);
        if prev < 0.0 && a >= 0.0 {
            crossings.push(n as f64 * dt - dt * a / (a - prev));
        }
        prev = a;
    }
    assert!(
        crossings.len() >= 5,
        "{crossings:?} final angle {}",
        angle(&rt)
    );
    let measured = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    // Small-angle period of a box swinging about its end: 2 pi sqrt(I_pivot / (m g d)).
    let i_pivot = m * (w * w + l * l) / 12.0 + m * (l / 2.0) * (l / 2.0);
    let expected = std::f64::consts::TAU * (i_pivot / (m * 9.81 * l / 2.0)).sqrt();
    assert!(
        (measured / expected - 1.0).abs() < 0.02,
        "period {measured:.4} s, expected {expected:.4} s"
    );
}

#[test]
fn joints_between_missing_bodies_are_refused() {
    let yaml = "robot: { ee: hand }\nobjects:\n  hand: { id: 0, type: Gripper }\n  rod: { id: 1, type: Rod, body: { kind: dynamic } }\njoints:\n  - { kind: revolute, parent: hand, child: rdo }\n";
    let mut sources = ebt_lang::SourceMap::default();
    let file = sources.add("j.yaml".into(), yaml.into());
    let errs = ebt_world::parse(file, yaml, &[]).unwrap_err();
    let msgs: Vec<&str> = errs.iter().map(|d| d.message.as_str()).collect();
    assert!(
        msgs.iter().any(|m| m.contains("`hand` has no body")),
        "{msgs:?}"
    );
    assert!(
        msgs.iter()
            .any(|m| m.contains("`rdo`, which is not an object")),
        "{msgs:?}"
    );
    assert!(
        errs.iter().all(|d| d.primary().is_some()),
        "each points at the file"
    );
}

//! One motion-generator model, both runtimes: on `worlds/free_space.yaml` (the end
//! effector alone) the rapier runtime must move as `m dv/dt = F_c - b v` says, as the
//! free runtime does; each test runs the same tree in both and checks the closed form.

use crate::binary::{ebt, ebt_json};
use crate::cli::tempdir;

const RUNTIMES: [&str; 2] = ["free", "rapier"];
/// The trace columns the CLI contract names, in its order.
const CONTRACT_COLUMNS: [&str; 12] = [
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
];
/// The free-space world's end effector: its mass and its start.
const M: f64 = 2.0;
const START: [f64; 3] = [0.0, 0.0, 0.5];

/// One trace row: t, position, velocity, sensed force norm.
pub(crate) struct Row {
    pub(crate) t: f64,
    pub(crate) x: [f64; 3],
    pub(crate) v: [f64; 3],
    pub(crate) force: f64,
}

/// Runs an inline skill on `world` in `runtime` and returns its trace.
pub(crate) fn traced(
    skill: &str,
    world: &str,
    runtime: &str,
    sets: &[&str],
    max_time: &str,
) -> Vec<Row> {
    let dir = tempdir();
    let (file, trace) = (dir.join("s.skill"), dir.join("t.csv"));
    std::fs::write(&file, skill).unwrap();
    let mut args = vec![
        "run",
        file.to_str().unwrap(),
        "--world",
        world,
        "--runtime",
        runtime,
        "--max-time",
        max_time,
        "--trace",
        trace.to_str().unwrap(),
    ];
    for s in sets {
        args.extend_from_slice(&["--set", s]);
    }
    let r = ebt(&args);
    assert_ne!(r.code, 2, "{}", r.stderr);
    let text = std::fs::read_to_string(&trace).unwrap();
    text.lines()
        .skip(1)
        .map(|l| {
            let f: Vec<f64> = l.split(',').take(11).map(|x| x.parse().unwrap()).collect();
            Row {
                t: f[0],
                x: [f[1], f[2], f[3]],
                v: [f[4], f[5], f[6]],
                force: f[10],
            }
        })
        .collect()
}

fn free_space(skill: &str, runtime: &str, sets: &[&str], max_time: &str) -> Vec<Row> {
    traced(skill, "worlds/free_space.yaml", runtime, sets, max_time)
}

/// `m x'' + b x' + k x = k x_g` from rest at 0, over-damped.
fn step_response(m: f64, b: f64, k: f64, x_g: f64, t: f64) -> f64 {
    let disc = (b * b - 4.0 * m * k).sqrt();
    let (r1, r2) = ((-b + disc) / (2.0 * m), (-b - disc) / (2.0 * m));
    x_g * (1.0 + (r2 * (r1 * t).exp() - r1 * (r2 * t).exp()) / (r1 - r2))
}

/// A 5 cm step toward a goal frame, in both runtimes, with `sets`: its trace rows.
fn step_rows(runtime: &str, sets: &[&str]) -> Vec<Row> {
    let skill = "skill step : Step {
    params { goal: Frame }
    processor: Parallel
    children { ConfigMotion(x_g: goal), MotionCtrl }
}
";
    free_space(skill, runtime, sets, "4")
}

/// Every row of a step within 0.5 % of the step of the closed form with damping `b`.
fn assert_step_response(runtime: &str, rows: &[Row], b: f64) {
    for r in rows {
        let want = step_response(M, b, 1000.0, 0.05, r.t);
        let err = (r.x[0] - START[0] - want).abs();
        assert!(
            err < 0.005 * 0.05,
            "{runtime} at t = {}: x = {:.6} m, the closed form {want:.6} m",
            r.t,
            r.x[0]
        );
    }
}

#[test]
fn a_five_centimetre_step_is_the_closed_form() {
    // b = m a_max / (2 v_max) = 1000 N s/m; k = 1000 N/m; 50 N, below F_max = 100 N.
    for runtime in RUNTIMES {
        let rows = step_rows(runtime, &[]);
        assert!(rows.len() >= 70, "{runtime}: {} rows", rows.len());
        assert_step_response(runtime, &rows, 1000.0);
    }
}

#[test]
fn a_step_at_the_piston_worlds_damping_is_the_closed_form() {
    // worlds/piston.yaml's v_max: b = 2 * 100 / (2 * 0.05) = 2000 N s/m, so m / b is
    // one controller step (b dt / m = 1): the implicit damping must still follow eq. 1.
    for runtime in RUNTIMES {
        let rows = step_rows(runtime, &["robot.v_max=0.05"]);
        let last = rows.last().unwrap();
        // Slow pole k / b = 0.5 /s: after 4 s the step is 1 - e^-2 = 86 % done.
        assert!(
            last.x[0] - START[0] > 0.8 * 0.05,
            "{runtime}: {:.4} m",
            last.x[0]
        );
        assert_step_response(runtime, &rows, 2000.0);
    }
}

#[test]
fn a_constant_force_descends_at_c_f_over_b() {
    let skill = "skill descend {
    processor: Parallel
    children { ConfigMotion(k.z: 0 N/m, c_F.z: -40 N), MotionCtrl }
}
";
    let want = -40.0 / 1000.0;
    for runtime in RUNTIMES {
        let rows = free_space(skill, runtime, &[], "2");
        // After the transient (m / b = 2 ms), the positions' slope and the velocity.
        for w in rows.windows(2).filter(|w| w[0].t > 0.1) {
            let slope = (w[1].x[2] - w[0].x[2]) / (w[1].t - w[0].t);
            assert!(
                (slope / want - 1.0).abs() < 0.005,
                "{runtime} at t = {}: dz/dt = {slope:.6} m/s, c_F/b = {want} m/s",
                w[1].t
            );
            assert!(
                (w[1].v[2] / want - 1.0).abs() < 0.005,
                "{runtime}: vz {}",
                w[1].v[2]
            );
        }
    }
}

#[test]
fn two_constant_forces_override_or_sum_as_robot_constants_says() {
    // Two contributions of -15 N and -25 N on z: the later wins by default (-25 N),
    // eq. 5's sum (`robot.constants: sum`) gives -40 N; the descent is c_F / b.
    let skill = "skill descend {
    processor: Parallel
    children {
        ConfigMotion(k.z: 0 N/m, c_F.z: -15 N),
        ConfigMotion(c_F.z: -25 N),
        MotionCtrl
    }
}
";
    for (rule, force) in [("override", -25.0), ("sum", -40.0)] {
        let set = format!("robot.constants={rule}");
        for runtime in RUNTIMES {
            let rows = free_space(skill, runtime, &[&set], "1");
            let (a, b) = (&rows[rows.len() / 2], &rows[rows.len() - 1]);
            let slope = (b.x[2] - a.x[2]) / (b.t - a.t);
            let want = force / 1000.0;
            assert!(
                (slope / want - 1.0).abs() < 0.005,
                "{rule}, {runtime}: dz/dt = {slope:.6} m/s, c_F/b = {want} m/s"
            );
        }
    }
    let r = ebt(&[
        "run",
        "skills/insert.skill",
        "--world",
        "worlds/free_space.yaml",
        "--set",
        "robot.constants=add",
    ]);
    assert_eq!(r.code, 2);
    assert!(
        r.stderr
            .contains("robot.constants is `override` or `sum`, not `add`"),
        "{}",
        r.stderr
    );
    let r = ebt(&[
        "enumerate",
        "skills/insert.skill",
        "--world",
        "tests/integration/worlds/constants_sum.yaml",
    ]);
    assert_eq!(r.code, 2, "enumerate does not analyse sums: {}", r.stderr);
    assert!(
        r.stderr.contains("not analysed by enumerate"),
        "{}",
        r.stderr
    );
}

#[test]
fn a_disturbance_torque_turns_the_end_effector_by_tau_over_kappa() {
    // 2 N m about z against kappa = 2000 N m/rad: a yaw of 1 mrad at rest
    // (b_rot / kappa = 83 ms), the trace's quaternion qz = sin(theta / 2), and the
    // torque sensed as the disturbance.
    let dir = tempdir();
    let world = dir.join("torqued.yaml");
    let text = std::fs::read_to_string("worlds/free_space.yaml").unwrap()
        + "\nscript:\n  - { at: 0 s, torque: [0, 0, 2] }\n";
    std::fs::write(&world, text).unwrap();
    let skill = "skill hold { children { ConfigMotion(k.z: 1000 N/m), MotionCtrl } }\n";
    let file = dir.join("hold.skill");
    std::fs::write(&file, skill).unwrap();
    for runtime in RUNTIMES {
        let trace = dir.join(format!("{runtime}.csv"));
        let r = ebt(&[
            "run",
            file.to_str().unwrap(),
            "--world",
            world.to_str().unwrap(),
            "--runtime",
            runtime,
            "--max-time",
            "1",
            "--trace",
            trace.to_str().unwrap(),
        ]);
        assert_ne!(r.code, 2, "{}", r.stderr);
        let text = std::fs::read_to_string(&trace).unwrap();
        let mut lines = text.lines();
        let head: Vec<&str> = lines.next().unwrap().split(',').collect();
        let col = |name: &str| head.iter().position(|h| *h == name).unwrap();
        let last: Vec<&str> = lines.last().unwrap().split(',').collect();
        let num = |name: &str| last[col(name)].parse::<f64>().unwrap();
        let (qw, qz, tz) = (num("qw"), num("qz"), num("tz"));
        let want = (2.0_f64 / 2000.0 / 2.0).sin();
        assert!(
            (qz / want - 1.0).abs() < 0.02,
            "{runtime}: qz {qz}, sin(tau/2 kappa) {want}"
        );
        assert!(
            (qw * qw + qz * qz - 1.0).abs() < 1e-5,
            "{runtime}: a unit quaternion"
        );
        assert!((tz - 2.0).abs() < 0.02, "{runtime}: sensed tz {tz} N m");
        assert_eq!(
            &head[..12],
            &CONTRACT_COLUMNS,
            "the contract's columns first"
        );
    }
    for (flag, name) in [("--trace", "t.txt"), ("--plot", "p.png")] {
        let out = dir.join(name);
        let r = ebt(&[
            "run",
            "skills/insert.skill",
            "--world",
            "worlds/block.yaml",
            flag,
            out.to_str().unwrap(),
        ]);
        assert_eq!(r.code, 2, "{flag} {name}");
        assert!(r.stderr.contains("is written as"), "{}", r.stderr);
        assert!(!out.exists(), "nothing written for {flag} {name}");
    }
}

#[test]
fn shakes_circle_has_the_impedance_radius() {
    // The piston world's b: v_max = 0.6 m/s gives b = 166.7 N s/m.
    let skill = "skill circle {
    processor: Parallel
    children { ConfigMotion(A_F.x: 10 N, A_F.y: 10 N, f_F.x: 2 Hz, f_F.y: 2 Hz, phi_F.y: 90 deg), MotionCtrl }
}
";
    let (k, b, w) = (
        1000.0f64,
        2.0 * 100.0 / (2.0 * 0.6),
        std::f64::consts::TAU * 2.0,
    );
    let want = 10.0 / (k - M * w * w).hypot(b * w);
    for runtime in RUNTIMES {
        let rows = free_space(skill, runtime, &["robot.v_max=0.6"], "4");
        // After the transient: the slowest pole decays at 6.1 /s.
        for r in rows.iter().filter(|r| r.t > 2.0) {
            let radius = (r.x[0] - START[0]).hypot(r.x[1] - START[1]);
            assert!(
                (radius / want - 1.0).abs() < 0.01,
                "{runtime} at t = {}: radius {radius:.6} m, analytic {want:.6} m",
                r.t
            );
        }
    }
}

#[test]
fn the_speed_never_exceeds_v_max() {
    // 500 N saturates at F_max = 100 N, which b = 1000 N s/m balances at v_max = 0.1 m/s.
    let skill = "skill rush {
    processor: Parallel
    children { ConfigMotion(k.z: 0 N/m, c_F.z: -500 N, x_g.x: 2 m), MotionCtrl }
}
";
    let v_max = 0.1;
    for runtime in RUNTIMES {
        let rows = free_space(skill, runtime, &[], "1");
        let mut fastest: f64 = 0.0;
        for w in rows.windows(2) {
            let speed = w[1].v.iter().map(|v| v * v).sum::<f64>().sqrt();
            let moved = (0..3)
                .map(|a| (w[1].x[a] - w[0].x[a]).powi(2))
                .sum::<f64>()
                .sqrt()
                / (w[1].t - w[0].t);
            assert!(
                speed <= v_max * (1.0 + 1e-3),
                "{runtime}: |v| = {speed} m/s"
            );
            assert!(
                moved <= v_max * (1.0 + 1e-3),
                "{runtime}: moved at {moved} m/s"
            );
            fastest = fastest.max(moved);
        }
        assert!(fastest > 0.99 * v_max, "{runtime}: at most {fastest} m/s");
    }
}

#[test]
fn with_v_max_near_zero_nothing_moves() {
    let skill = "skill rush {
    processor: Parallel
    children { ConfigMotion(k.z: 0 N/m, c_F.z: -80 N, x_g.x: 2 m), MotionCtrl }
}
";
    for runtime in RUNTIMES {
        let rows = free_space(skill, runtime, &["robot.v_max=1e-9"], "1");
        let last = rows.last().unwrap();
        for (x, start) in last.x.iter().zip(START) {
            assert!((x - start).abs() < 1e-6, "{runtime}: moved to {:?}", last.x);
        }
    }
    // The insertion on the block world: it cannot even start.
    for runtime in RUNTIMES {
        let (code, doc) = ebt_json(&[
            "run",
            "skills/insert.skill",
            "--world",
            "worlds/block.yaml",
            "--runtime",
            runtime,
            "--set",
            "robot.v_max=1e-9",
            "--max-time",
            "2",
            "--format",
            "json",
        ]);
        assert_eq!(code, 1, "{runtime}: {doc}");
        let z = doc["final_position"][2].as_f64().unwrap();
        assert!((z - 0.5).abs() < 1e-6, "{runtime}: z = {z}");
    }
}

#[test]
fn a_resting_peg_senses_the_push() {
    // The peg stands on the block's top face, 5 cm off the hole, pushed down by 80 N.
    let skill = "skill press {
    processor: Parallel
    children { ConfigMotion(k.z: 0 N/m, c_F.z: -80 N), MotionCtrl }
}
";
    let rows = traced(
        skill,
        "worlds/block.yaml",
        "rapier",
        &["gripper.position=[0.55, 0.05, 0.17]"],
        "2",
    );
    let resting: Vec<&Row> = rows.iter().filter(|r| r.t > 1.0).collect();
    assert!(!resting.is_empty());
    for r in resting {
        assert!(
            (r.x[2] - 0.16).abs() < 5e-4,
            "on the top face: z = {}",
            r.x[2]
        );
        assert!(
            (r.force / 80.0 - 1.0).abs() < 0.02,
            "at t = {} the sensor reads {} N",
            r.t,
            r.force
        );
    }
}

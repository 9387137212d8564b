//! The piston world (docs/reproduction.md): physical facts of single runs, the
//! pin friction against its analytic decay, the paper's Table II cell for cell as
//! docs/data/ publishes it, and the swing sweep from physics.
//!
//! Geometry: the deck is at z = 0.36 m; the target (the gripper, the crown's centre,
//! with the piston's underside 2 mm into the bore) is 58 mm above it; the piston is
//! 60 mm tall; radial clearance 0.1 mm. The motion generator's damping is
//! b = m a_max / (2 v_max) = 2 x 100 / (2 x 0.05) = 2000 N s/m (docs/operating-point.md). The
//! single runs start the gripper above the believed axis (`start_offset=0`), so
//! that no arm motion swings the rod unless a test asks for it.

use crate::binary::ebt_json;

fn run(skill: &str, sets: &[&str], seed: &str, max_time: &str) -> (i32, serde_json::Value) {
    let mut args = vec![
        "run",
        skill,
        "--world",
        "worlds/piston.yaml",
        "--format",
        "json",
        "--seed",
        seed,
        "--max-time",
        max_time,
        "--set",
        "start_offset=0",
    ];
    for s in sets {
        args.extend_from_slice(&["--set", s]);
    }
    ebt_json(&args)
}

fn goal(doc: &serde_json::Value, what: &str) -> f64 {
    doc["goal"][what].as_f64().unwrap()
}

#[test]
fn a_caught_piston_is_seated_inside_the_bore() {
    let (code, doc) = run(
        "skills/insert_a.skill",
        &["misalignment=0.5mm", "swing=0"],
        "1",
        "20",
    );
    assert_eq!(code, 0, "{doc}");
    // Within the success criterion's 1 mm of the seat depth...
    assert!(goal(&doc, "depth").abs() <= 0.001, "{doc}");
    // ...and inside the bore: the axis can be off by the radial clearance (0.1 mm),
    // at most 0.29 mm where the 32-sided bore's corners widen it.
    assert!(goal(&doc, "radial") <= 0.000_3, "{doc}");
    assert_eq!(doc["contacts"]["rod_strike"], serde_json::Value::Null);
}

#[test]
fn beyond_the_catch_range_the_piston_stands_on_the_deck() {
    // 3 mm off: the crown's rim misses the chamfer (0.55 mm + 0.3 mm edge + 0.1 mm
    // clearance), so the piston's underside stands on the deck, 2 mm above the target
    // (Push covers the 160 mm to the deck in 4 s at 80 N / b = 40 mm/s).
    let (code, doc) = run(
        "skills/insert_a.skill",
        &["misalignment=3mm", "swing=0"],
        "1",
        "8",
    );
    assert_eq!(code, 1, "{doc}");
    assert_eq!(doc["outcome"], "timeout");
    assert!((goal(&doc, "depth") - 0.002).abs() < 0.000_2, "{doc}");
    // Standing there, the deck carries Push's 80 N.
    let f = doc["max_force"].as_f64().unwrap();
    assert!(f > 75.0 && f < 100.0, "max force {f}");
}

#[test]
fn shake_finds_the_bore_that_push_alone_misses() {
    let sets = ["misalignment=1.6mm", "swing=0"];
    let (a, _) = run("skills/insert_a.skill", &sets, "2", "10");
    let (b, doc) = run("skills/insert_b.skill", &sets, "2", "20");
    assert_eq!((a, b), (1, 0), "{doc}");
    assert!(goal(&doc, "depth").abs() <= 0.001, "{doc}");
}

#[test]
fn a_swinging_rod_strikes_the_deck_and_the_retreat_recovers() {
    // A 0.3 rad swing: the big end (56 mm across, 12 mm from the bore's edge when
    // hanging) lands on the deck at this phase. B stays stuck; C retreats, waits
    // for the pin friction to calm the rod, and pushes again. The retreat returns
    // the piston over the believed axis, so the second Push lands `misalignment`
    // off the bore: it catches within R + c - (r - e) = 40.1 + 0.55 - 39.7 = 0.95 mm
    // of the axis (round_bore.rs), hence 0.5 mm, well inside; at 1 mm the outcome
    // turned on how far the retreat left the piston from the axis, and flipped with
    // the contact model.
    let sets = ["misalignment=0.5mm", "swing=0.3"];
    let (b, doc_b) = run("skills/insert_b.skill", &sets, "5", "20");
    let (c, doc_c) = run("skills/insert_c.skill", &sets, "5", "20");
    let strike = |d: &serde_json::Value| d["contacts"]["rod_strike"].as_f64();
    // The big end hangs 52 mm above the deck: Push at 40 mm/s brings it there in 1.3 s.
    assert!(
        strike(&doc_b).is_some_and(|t| (1.2..2.0).contains(&t)),
        "{doc_b}"
    );
    assert_eq!(
        strike(&doc_b),
        strike(&doc_c),
        "the same physics until the retreat"
    );
    assert_eq!(b, 1, "{doc_b}");
    assert_eq!(c, 0, "{doc_c}");
    // The retreat holds for 5 s: C cannot be done before that.
    assert!(doc_c["sim_time"].as_f64().unwrap() > 5.0, "{doc_c}");
}

/// The rod's swing decays as exp(-c t / (2 I)) under pin friction c (N m s/rad).
#[test]
fn pin_friction_damps_the_swing_at_the_analytic_rate() {
    let (m, l, w, c, theta0) = (0.4f64, 0.12f64, 0.02f64, 0.004f64, 0.1f64);
    let yaml = format!(
        "robot: {{ ee: hand }}
objects:
  hand: {{ id: 0, type: Gripper, position: [2, 0, 1] }}
  pivot: {{ id: 1, type: Pin, position: [0, 0, 1], size: [0.01, 0.01, 0.01], body: {{ kind: fixed }} }}
  rod: {{ id: 2, type: Rod, position: [0, 0, {z}], size: [{w}, {w}, {l}], body: {{ kind: dynamic, mass: {m} }} }}
joints:
  - {{ kind: revolute, parent: pivot, child: rod, anchor: [0, 0, 0], axis: [0, 1, 0], friction: {c}, swing: {theta0} }}
",
        z = 1.0 - l / 2.0
    );
    let (mut rt, rod) = crate::physics::hinged(&yaml);
    let angle = |rt: &ebt_sim::Rapier| {
        let r = ebt_sim::Runtime::pose_of(rt, rod)
            .unwrap()
            .rotation
            .to_rotation_matrix();
        r[(0, 2)].atan2(r[(2, 2)])
    };
    // The swing starts at its amplitude (phase 0); find the later positive peaks.
    let dt = 1e-3;
    let mut a = vec![angle(&rt)];
    for _ in 0..4000 {
        crate::physics::idle(&mut rt);
        a.push(angle(&rt));
    }
    let peaks: Vec<(f64, f64)> = (1..a.len() - 1)
        .filter(|&n| a[n] > 0.0 && a[n] >= a[n - 1] && a[n] > a[n + 1])
        .map(|n| (n as f64 * dt, a[n]))
        .collect();
    assert!(peaks.len() >= 5, "{peaks:?}");
    let i_pivot = m * (w * w + l * l) / 12.0 + m * (l / 2.0) * (l / 2.0);
    let expected = c / (2.0 * i_pivot);
    let (first, last) = (peaks[0], peaks[peaks.len() - 1]);
    let measured = (first.1 / last.1).ln() / (last.0 - first.0);
    assert!(
        (measured / expected - 1.0).abs() < 0.05,
        "decay rate {measured:.4}/s, analytic c/2I = {expected:.4}/s"
    );
    assert!(
        (a[0] - theta0).abs() < 1e-9,
        "starts at the amplitude: {}",
        a[0]
    );
}

fn sweep(
    skill: &str,
    sets: &[&str],
    key: &str,
    bins: &str,
    trials: &str,
    seed: &str,
) -> Vec<serde_json::Value> {
    let mut extra = Vec::new();
    for s in sets {
        extra.extend(["--set", s]);
    }
    sweep_with(skill, &extra, key, bins, trials, seed)
}

/// A sweep on the piston world with `extra` flags (`--set K=V`, `--only-bin N`):
/// its bins.
fn sweep_with(
    skill: &str,
    extra: &[&str],
    key: &str,
    bins: &str,
    trials: &str,
    seed: &str,
) -> Vec<serde_json::Value> {
    let mut args = vec![
        "sweep",
        skill,
        "--world",
        "worlds/piston.yaml",
        "--vary",
        key,
        "--bins",
        bins,
        "--trials",
        trials,
        "--seed",
        seed,
        "--format",
        "json",
    ];
    args.extend_from_slice(extra);
    let (code, doc) = ebt_json(&args);
    assert_eq!(code, 0, "{doc}");
    doc["bins"].as_array().unwrap().clone()
}

fn rate(b: &serde_json::Value) -> f64 {
    b["successes"].as_f64().unwrap() / b["trials"].as_f64().unwrap()
}

/// The published Table II (docs/data/table2_*.json, from docs/regenerate.sh).
fn published_table_two(x: &str) -> Vec<serde_json::Value> {
    let path = crate::binary::root().join(format!("docs/data/table2_{x}.json"));
    let published: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    published["bins"].as_array().unwrap().clone()
}

/// Row `x` of the paper's Table II from contact physics on the default world (the
/// gripper starts 5 cm off the axis), as docs/data/table2_`x`.json publishes it (seed
/// 1, 100 trials a bin), whole.
fn table_two_row(x: &str) {
    let published = published_table_two(x);
    let file: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(crate::binary::root().join(format!("docs/data/table2_{x}.json")))
            .unwrap(),
    )
    .unwrap();
    let (trials, seed) = (file["trials"].to_string(), file["seed"].to_string());
    let bins = sweep_with(
        &format!("skills/insert_{x}.skill"),
        &[],
        "misalignment=0..5mm",
        "0,1mm,2mm,5mm",
        &trials,
        &seed,
    );
    assert_eq!(bins, published, "{x}: run docs/regenerate.sh");
}

/// The reduced Table II: the first 20 trials of each bin of row `x`, seed 1, re-run
/// and checked against the published 100. A trial's seed depends on its bin and index
/// alone (`ebt_sim::trial_seed`), so a 20-trial sweep runs the published sweep's first
/// 20 trials: its failures must be exactly the published failures among them.
fn table_two_row_reduced(x: &str) {
    let published = published_table_two(x);
    let bins = sweep_with(
        &format!("skills/insert_{x}.skill"),
        &[],
        "misalignment=0..5mm",
        "0,1mm,2mm,5mm",
        "20",
        "1",
    );
    for (c, (mine, all)) in bins.iter().zip(&published).enumerate() {
        let first: std::collections::BTreeSet<String> = (0..20)
            .map(|t| ebt_world::random::splitmix(ebt_sim::trial_seed(1, c, t)).to_string())
            .collect();
        let seeds = |b: &serde_json::Value| -> std::collections::BTreeSet<String> {
            b["failures"]
                .as_array()
                .unwrap()
                .iter()
                .map(|f| f["seed"].as_str().unwrap().to_string())
                .collect()
        };
        let want: std::collections::BTreeSet<String> =
            seeds(all).intersection(&first).cloned().collect();
        assert_eq!(seeds(mine), want, "{x}, bin {c}: run docs/regenerate.sh");
        assert_eq!(
            mine["successes"].as_u64().unwrap(),
            20 - want.len() as u64,
            "{x}, bin {c}"
        );
    }
}

#[test]
fn table_two_row_a_first_20_trials_are_the_published_ones() {
    table_two_row_reduced("a");
}

#[test]
fn table_two_row_b_first_20_trials_are_the_published_ones() {
    table_two_row_reduced("b");
}

#[test]
fn table_two_row_c_first_20_trials_are_the_published_ones() {
    table_two_row_reduced("c");
}

#[test]
#[ignore = "long (300 trials, a few minutes): .ci/run runs it with --ignored"]
fn table_two_row_a_emerges_from_the_physics() {
    table_two_row("a");
}

#[test]
#[ignore = "long (300 trials, a few minutes): .ci/run runs it with --ignored"]
fn table_two_row_b_emerges_from_the_physics() {
    table_two_row("b");
}

#[test]
#[ignore = "long (300 trials, a few minutes): .ci/run runs it with --ignored"]
fn table_two_row_c_emerges_from_the_physics() {
    table_two_row("c");
}

/// Each branch added never lowers a bin's rate, in the published table. This reads
/// docs/data only; the tests above hold that data to the physics (the full rows in
/// the long checks).
#[test]
fn table_two_rows_are_ordered() {
    let rates: Vec<Vec<f64>> = ["a", "b", "c"]
        .iter()
        .map(|x| published_table_two(x).iter().map(rate).collect())
        .collect();
    for bin in 0..3 {
        assert!(
            rates[0][bin] <= rates[1][bin] && rates[1][bin] <= rates[2][bin],
            "bin {bin}: A {:?}, B {:?}, C {:?}",
            rates[0],
            rates[1],
            rates[2]
        );
    }
}

/// Branch 3's value: where the rod's initial swing makes it strike the deck,
/// B fails and C recovers.
#[test]
fn the_retreat_recovers_from_rod_strikes() {
    // The bore 0.5 mm off, inside a straight Push's catch (0.95 mm, see above):
    // the strike is then the only way to fail.
    let b = sweep(
        "skills/insert_b.skill",
        &["start_offset=0", "misalignment=0.5mm"],
        "swing=0..0.4",
        "0,0.05,0.2,0.4",
        "10",
        "7",
    );
    let c = sweep(
        "skills/insert_c.skill",
        &["start_offset=0", "misalignment=0.5mm"],
        "swing=0..0.4",
        "0,0.05,0.2,0.4",
        "10",
        "7",
    );
    let strikes = |b: &serde_json::Value| b["contacts"]["rod_strike"]["trials"].as_u64().unwrap();
    let recovered =
        |b: &serde_json::Value| b["contacts"]["rod_strike"]["successes"].as_u64().unwrap();
    // A rod hanging almost still clears the 12 mm between the big end and the bore.
    assert_eq!(strikes(&b[0]), 0, "{:?}", b[0]);
    assert!(rate(&b[0]) >= 0.9 && rate(&c[0]) >= 0.9);
    // A wide swing, decayed to 0.42 of itself by the time Push brings the big end to
    // the deck (1.3 s against the pin's 1.5 s), strikes in several trials: the same
    // trials in B and C, since they are the same physics until the retreat. B fails
    // on some of them; C recovers from every one.
    assert!(strikes(&b[2]) >= 3, "{:?}", b[2]);
    assert_eq!(strikes(&b[2]), strikes(&c[2]));
    assert!(recovered(&b[2]) < strikes(&b[2]), "{:?}", b[2]);
    assert_eq!(recovered(&c[2]), strikes(&c[2]), "{:?}", c[2]);
    assert!(rate(&c[2]) >= 0.9, "{:?}", c[2]);
}

/// Runs an inline skill on the piston world and returns its trace rows (t, x, y, z, force norm).
fn traced(skill: &str, runtime: &str, sets: &[&str], max_time: &str) -> Vec<[f64; 5]> {
    let sets: Vec<&str> = ["start_offset=0"].iter().chain(sets).copied().collect();
    crate::one_model::traced(skill, "worlds/piston.yaml", runtime, &sets, max_time)
        .iter()
        .map(|r| [r.t, r.x[0], r.x[1], r.x[2], r.force])
        .collect()
}

/// Row B's mechanism: Shake's 10 N circle at 2 Hz moves the gripper on a circle
/// of radius F / |k - m w^2 + i b w| (k 1000 N/m, m 2 kg, b 2000 N s/m): 0.40 mm.
#[test]
fn shakes_search_radius_is_the_lateral_impedance_response() {
    let rows = traced(
        "skill circle : Circle {
    params { target: Cylinder }
    processor: Parallel
    children { ConfigMotion(x_g: target, A_F.x: 10 N, A_F.y: 10 N, f_F.x: 2 Hz, f_F.y: 2 Hz, phi_F.y: 90 deg), MotionCtrl }
}
",
        "free",
        &[],
        "14",
    );
    let (k, m, b, w) = (
        1000.0f64,
        2.0f64,
        2.0 * 100.0 / (2.0 * 0.05),
        std::f64::consts::TAU * 2.0,
    );
    let expected = 10.0 / (k - m * w * w).hypot(b * w);
    // After the transient (its slow pole k / b = 0.5 /s: e^-5 by 10 s), about the
    // believed target at (0.5, 0).
    for r in rows.iter().filter(|r| r[0] > 10.0) {
        let radius = (r[1] - 0.5).hypot(r[2]);
        assert!(
            (radius / expected - 1.0).abs() < 0.01,
            "radius {radius:.5} m, analytic {expected:.5} m"
        );
    }
}

/// The piston pressed onto the deck with 80 N, Shake's 10 N turning at 2 Hz.
pub(crate) const SHAKE_ON_THE_DECK: &str = "skill deck : Deck {
    params { target: Cylinder }
    processor: Parallel
    children { ConfigMotion(x_g: target, k.z: 0 N/m, c_F.z: -80 N, A_F.x: 10 N, A_F.y: 10 N, f_F.x: 2 Hz, f_F.y: 2 Hz, phi_F.y: 90 deg), MotionCtrl }
}
";

/// The radius of Shake's steady circle on the deck with Coulomb friction,
/// mu N = 0.05 x 80 N, opposing the velocity: the positive root of
/// (k - m w^2)^2 r^2 + (b w r + mu N)^2 = A^2 (k 1000 N/m, m 2 kg, b 2000 N s/m).
pub(crate) fn coulomb_ring_radius() -> f64 {
    let (k, m, b, w) = (
        1000.0f64,
        2.0f64,
        2.0 * 100.0 / (2.0 * 0.05),
        std::f64::consts::TAU * 2.0,
    );
    let (a, friction) = (10.0f64, 0.05 * 80.0);
    let (qa, qb, qc) = (
        (k - m * w * w).powi(2) + (b * w).powi(2),
        2.0 * b * w * friction,
        friction * friction - a * a,
    );
    (-qb + (qb * qb - 4.0 * qa * qc).sqrt()) / (2.0 * qa)
}

/// Shake on the deck of the round bore (the world's `surface`): the piston pressed down
/// with 80 N, 8 mm from the bore (its rod hangs in the bore, clear of the wall), Shake's
/// 10 N turning at 2 Hz, the wrist stiff enough to keep it upright (the closed form's
/// premise). In steady circular motion Coulomb friction, mu N = 0.05 x 80 N, opposes
/// the velocity: (k - m w^2)^2 r^2 + (b w r + mu N)^2 = A^2, r = 0.24 mm. The wedges
/// are not held to it: their faceted contact with parry's cylinder gives 0.224 to
/// 0.252 mm at 32 segments and 0.167 to 0.264 mm at 256, beyond the 5 % here (at the
/// earlier point's b = 166.7 N s/m the ring was 2.78 mm, and the wedges met it).
#[test]
fn shake_on_the_deck_circles_at_the_radius_friction_leaves() {
    let rows = traced(
        SHAKE_ON_THE_DECK,
        "rapier",
        &["misalignment=8mm", "swing=0", crate::round_bore::UPRIGHT],
        "16",
    );
    let expected = coulomb_ring_radius();
    // On the deck by 4 s; the circle from 12 s (the slow pole's e^-4 after it), about
    // its own centre.
    let circle: Vec<&[f64; 5]> = rows.iter().filter(|r| r[0] > 12.0).collect();
    let n = circle.len() as f64;
    let centre = [1, 2].map(|i| circle.iter().map(|r| r[i]).sum::<f64>() / n);
    for r in circle {
        let radius = (r[1] - centre[0]).hypot(r[2] - centre[1]);
        assert!(
            (radius / expected - 1.0).abs() < 0.05,
            "at {} s: radius {radius:.5} m, closed form {expected:.5} m",
            r[0]
        );
        // The crown 60 mm above the deck (0.36 m): standing on it.
        assert!((r[3] - 0.42).abs() < 1e-4, "at {} s: z {}", r[0], r[3]);
    }
}

/// The robot carries the hanging rod's weight and its force sensor is tared with
/// it: a still rod neither pulls the gripper down nor reads as a force.
#[test]
fn a_still_rod_is_payload_the_robot_carries() {
    let rows = traced(
        "skill hold : Hold {
    params { target: Cylinder }
    processor: Parallel
    children { ConfigMotion(x_g: target, k.z: 0 N/m), MotionCtrl }
}
",
        "rapier",
        &["swing=0"],
        "2",
    );
    for r in &rows {
        // No vertical stiffness: an uncompensated 4.4 N would sink it at 4.4 / 2000 m/s,
        // 4.4 mm in 2 s, which the 1 um bound would see.
        assert!((r[3] - 0.58).abs() < 1e-6, "z {} at {} s", r[3], r[0]);
        assert!(r[4] < 0.01, "sensed {} N at {} s", r[4], r[0]);
    }
}

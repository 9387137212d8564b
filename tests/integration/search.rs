//! Experiment D's spiral search (skills/insert_d.skill, docs/reproduction.md,
//! "Experiment D"): its waypoints cover the 5 mm disc within the piston world's
//! catch range, and the search seats a piston whose bore is beyond the reach of
//! experiments B and C, as the referee reads the true poses.

use crate::binary::{ebt_json, root};

/// The waypoints of `visit(offset: [x, y, 0] mm)` in the spiral, in order (m).
fn waypoints() -> Vec<(f64, f64)> {
    let text = std::fs::read_to_string(root().join("skills/insert_d.skill")).unwrap();
    let points: Vec<(f64, f64)> = text
        .lines()
        .filter_map(|l| l.trim().strip_prefix("visit(offset: ["))
        .map(|rest| {
            let inside = rest.split(']').next().unwrap();
            let xs: Vec<f64> = inside
                .split(',')
                .map(|v| v.trim().parse().unwrap())
                .collect();
            assert_eq!(xs[2], 0.0, "a waypoint off the deck's plane: {rest}");
            (xs[0] * 1e-3, xs[1] * 1e-3)
        })
        .collect();
    assert!(points.len() > 10, "the spiral's waypoints were not found");
    points
}

/// The catch range of the piston world: a piston whose axis is this close to the
/// bore's finds its chamfer (chamfer + the piston's edge radius + the clearance).
fn catch_range() -> f64 {
    let yaml = std::fs::read_to_string(root().join("worlds/piston.yaml")).unwrap();
    let mut sources = ebt_lang::SourceMap::default();
    let file = sources.add("piston.yaml".into(), yaml.clone().into());
    let world = ebt_world::parse(file, &yaml, &[]).unwrap_or_else(|d| panic!("{}", d[0].message));
    let body = |name: &str| {
        world.objects[world.find(name).unwrap()]
            .body
            .clone()
            .unwrap()
    };
    let (bore, piston) = (body("block"), body("piston"));
    bore.chamfer.unwrap() + piston.edge_radius.unwrap() + bore.radius.unwrap()
        - piston.radius.unwrap()
}

fn distance_to_segment(p: (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
    let (vx, vy) = (b.0 - a.0, b.1 - a.1);
    let len2 = vx * vx + vy * vy;
    let t = if len2 > 0.0 {
        (((p.0 - a.0) * vx + (p.1 - a.1) * vy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p.0 - a.0 - t * vx).hypot(p.1 - a.1 - t * vy)
}

#[test]
fn the_spiral_leaves_no_point_of_the_5_mm_disc_beyond_the_catch_range() {
    let path = waypoints();
    let catch = catch_range();
    assert!(
        (catch - 0.95e-3).abs() < 1e-9,
        "the skill's comment says 0.95 mm: {catch}"
    );
    assert_eq!(
        path[0],
        (0.0, 0.0),
        "the search starts where the piston landed"
    );
    for w in path.windows(2) {
        let step = (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1);
        // 1 mm of arc at the step's first radius: 1.05 mm at most.
        assert!(step <= 1.05e-3, "waypoints {step} m apart");
    }
    let (h, reach) = (2e-5, 5e-3);
    let n = (reach / h) as i32;
    let mut worst: (f64, (f64, f64)) = (0.0, (0.0, 0.0));
    for i in -n..=n {
        for j in -n..=n {
            let p = (f64::from(i) * h, f64::from(j) * h);
            if p.0.hypot(p.1) > reach {
                continue;
            }
            let d = (path.windows(2))
                .map(|w| distance_to_segment(p, w[0], w[1]))
                .fold(f64::INFINITY, f64::min);
            if d > worst.0 {
                worst = (d, p);
            }
        }
    }
    assert!(
        worst.0 <= catch,
        "the bore at {:?} m lies {} m from the path, beyond the {catch} m catch",
        worst.1,
        worst.0
    );
}

fn run(skill: &str, misalignment: &str) -> (i32, serde_json::Value) {
    ebt_json(&[
        "run",
        skill,
        "--world",
        "worlds/piston.yaml",
        "--set",
        &format!("misalignment={misalignment}"),
        "--seed",
        "1",
        "--format",
        "json",
    ])
}

#[test]
fn the_search_seats_a_piston_whose_bore_is_beyond_shakes_reach() {
    // 4.8 mm off: C's Shake circles 0.24 mm about the believed axis on the deck and
    // its walk stops at the edge of Push's 2.5 mm window (docs/reproduction.md, Table II).
    let (code, c) = run("skills/insert_c.skill", "4.8mm");
    assert_eq!((code, c["outcome"].as_str()), (1, Some("timeout")), "{c}");
    let (code, d) = run("skills/insert_d.skill", "4.8mm");
    assert_eq!(code, 0, "{d}");
    let goal = &d["goal"];
    assert_eq!(goal["met"], true, "{d}");
    // Seated on the true bore: within the referee's 1 mm of the target's depth and
    // inside the 0.1 mm clearance (plus the tolerance) of its axis, 4.8 mm from where
    // the robot believed it.
    assert!(goal["depth"].as_f64().unwrap().abs() <= 1e-3, "{goal}");
    assert!(goal["radial"].as_f64().unwrap() <= 0.5e-3, "{goal}");
}

#[test]
fn the_corner_that_defeats_d_is_counted_from_its_published_runs() {
    // docs/reproduction.md counts D's failed worlds of the robustness study by
    // their chamfer and misalignment; the counts are the file's.
    let text = std::fs::read_to_string(root().join("docs/data/robustness_d.json")).unwrap();
    let study: serde_json::Value = serde_json::from_str(&text).unwrap();
    let keys: Vec<&str> = (study["draws"].as_array().unwrap().iter())
        .map(|d| d["key"].as_str().unwrap())
        .collect();
    let at = |k: &str| keys.iter().position(|x| *x == k).unwrap();
    let (chamfer, misalignment) = (at("block.body.chamfer"), at("misalignment"));
    let (mut failed, mut deep, mut deep_far) = (0, 0, 0);
    let (mut corner, mut corner_ok, mut rest, mut rest_ok) = (0, 0, 0, 0);
    for run in study["runs"].as_array().unwrap() {
        let v = |k: usize| run["values"][k].as_f64().unwrap();
        let ok = run["outcome"] == "success";
        let (is_deep, is_far) = (v(chamfer) > 0.8e-3, v(misalignment) > 3.8e-3);
        failed += usize::from(!ok);
        deep += usize::from(!ok && is_deep);
        deep_far += usize::from(!ok && is_deep && is_far);
        if is_deep && is_far {
            (corner, corner_ok) = (corner + 1, corner_ok + usize::from(ok));
        } else {
            (rest, rest_ok) = (rest + 1, rest_ok + usize::from(ok));
        }
    }
    let doc = std::fs::read_to_string(root().join("docs/reproduction.md")).unwrap();
    let doc = doc.split_whitespace().collect::<Vec<_>>().join(" ");
    for said in [
        format!("{deep} of its {failed} failed worlds have a chamfer deeper than 0.8 mm"),
        format!("and {deep_far} of those a misalignment above 3.8 mm"),
        format!("D succeeds in {corner_ok} of {corner} worlds, elsewhere in {rest_ok} of {rest}"),
    ] {
        assert!(
            doc.contains(&said),
            "docs/reproduction.md does not say: {said}"
        );
    }
}

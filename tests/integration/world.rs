//! World files: values, seeded random values, the polar perception error, the
//! goal and contact monitors, as the loader builds them.

use crate::binary::{ebt, ebt_json};

fn world(yaml: &str, sets: &[&str], seed: u64) -> Result<ebt_world::World, String> {
    let mut sources = ebt_lang::SourceMap::default();
    let file = sources.add("w.yaml".into(), yaml.to_string().into());
    let sets: Vec<String> = sets.iter().map(ToString::to_string).collect();
    ebt_world::parse_seeded(file, yaml, &sets, seed).map_err(|d| d[0].message.clone())
}

const W: &str = "
values: { misalignment: 2 mm }
random:
  direction: { uniform: [0 deg, 360 deg] }
  swing: { uniform: [0.1, 0.3] }
objects:
  block: { id: 0, type: Block, position: [0.5, 0, 0.3], error: { distance: misalignment, direction: direction } }
  hole: { id: 1, type: Cylinder, parent: block, position: [0, 0, 0.06] }
goal: { target: hole }
";

#[test]
fn random_values_are_drawn_from_the_seed_within_their_range() {
    let mut directions = Vec::new();
    for seed in 0..200 {
        let w = world(W, &[], seed).unwrap();
        let (d, s) = (w.value("direction").unwrap(), w.value("swing").unwrap());
        assert!((0.0..std::f64::consts::TAU).contains(&d), "{d}");
        assert!((0.1..0.3).contains(&s), "{s}");
        // The same seed, the same world.
        assert_eq!(world(W, &[], seed).unwrap().value("direction"), Some(d));
        directions.push(d);
    }
    // Spread over the circle: every quadrant is drawn.
    for q in 0..4 {
        let lo = q as f64 * std::f64::consts::FRAC_PI_2;
        assert!(
            directions
                .iter()
                .any(|d| (lo..lo + std::f64::consts::FRAC_PI_2).contains(d))
        );
    }
}

#[test]
fn the_polar_error_moves_the_block_and_what_it_contains() {
    let w = world(W, &["direction=90deg"], 3).unwrap();
    let truth = w.true_poses();
    let (block, hole) = (w.find("block").unwrap(), w.find("hole").unwrap());
    let off = truth[hole].translation.vector - nalgebra::Vector3::new(0.5, 0.0, 0.36);
    // 2 mm along +y: the believed poses do not move, the true ones do.
    assert!(
        (off - nalgebra::Vector3::new(0.0, 0.002, 0.0)).norm() < 1e-12,
        "{off}"
    );
    assert!((truth[block].translation.y - 0.002).abs() < 1e-12);
    let mut believed = Vec::new();
    w.poses(None, &mut believed);
    assert_eq!(believed[hole].translation.vector.y, 0.0);
    // The referee measures from the true target.
    let g = w.goal.as_ref().unwrap();
    let at = nalgebra::Isometry3::translation(0.5, 0.002, 0.3605);
    let v = g.judge(&w, &at);
    assert!(
        v.met && (v.depth - 0.0005).abs() < 1e-12 && v.radial < 1e-12,
        "{v:?}"
    );
    let v = g.judge(&w, &nalgebra::Isometry3::translation(0.5, 0.0, 0.36));
    assert!(!v.met && (v.radial - 0.002).abs() < 1e-12, "{v:?}");
}

#[test]
fn set_fixes_a_random_value_and_refuses_unknown_names() {
    let a = world(W, &["swing=0.25"], 1).unwrap();
    let b = world(W, &["swing=0.25"], 2).unwrap();
    assert_eq!(a.value("swing"), Some(0.25));
    assert_eq!(b.value("swing"), Some(0.25));
    assert_ne!(a.value("direction"), b.value("direction"));
    let e = world(W, &["swimg=0.2"], 1).unwrap_err();
    assert!(e.contains("did you mean `swing`?"), "{e}");
}

#[test]
fn a_sweep_can_vary_a_random_value_and_counts_contacts() {
    let (code, doc) = ebt_json(&[
        "sweep",
        "skills/insert_c.skill",
        "--world",
        "worlds/piston.yaml",
        "--vary",
        "swing=0.3..0.4",
        "--bins",
        "0.3,0.4",
        "--trials",
        "2",
        "--seed",
        "5",
        "--max-time",
        "0.5",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{doc}");
    assert_eq!(doc["file"], "skills/insert_c.skill");
    let bin = &doc["bins"][0];
    // Half a second is too short to insert: every trial is listed, replayable.
    assert_eq!(bin["failures"].as_array().unwrap().len(), 2, "{bin}");
    let f = &bin["failures"][0];
    let (_, run) = ebt_json(&[
        "run",
        "skills/insert_c.skill",
        "--world",
        "worlds/piston.yaml",
        "--seed",
        f["seed"].as_str().expect("a failure's seed is a string"),
        "--set",
        &format!("swing={}", f["value"].as_f64().unwrap()),
        "--max-time",
        "0.5",
        "--format",
        "json",
    ]);
    assert_eq!(run["outcome"], f["outcome"]);
    // The sweep keeps the headline; the replay adds the cause.
    let (replayed, kept) = (
        run["reason"].as_str().unwrap(),
        f["reason"].as_str().unwrap(),
    );
    assert!(replayed.starts_with(kept), "{replayed} / {kept}");
    let touched = bin["contacts"]["rod_strike"]["trials"].as_u64().unwrap();
    assert!(touched <= 2);
}

#[test]
fn curve_draws_sweeps_and_refuses_other_files() {
    let dir = crate::cli::tempdir();
    let json = dir.join("s.json");
    std::fs::write(
        &json,
        r#"{"key": "swing", "file": "skills/insert_b.skill", "bins": [{"from": 0, "to": 0.1, "trials": 4, "successes": 3, "contacts": {"rod_strike": {"trials": 1, "successes": 0}}}]}"#,
    )
    .unwrap();
    let out = dir.join("c.svg");
    let r = ebt(&["curve", json.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let svg = std::fs::read_to_string(&out).unwrap();
    assert!(
        svg.starts_with("<svg")
            && svg.contains("insert_b: success")
            && svg.contains("insert_b: rod_strike")
    );
    let bad = dir.join("bad.json");
    std::fs::write(&bad, "{\"bins\": [{\"from\": 0}]}").unwrap();
    let r = ebt(&["curve", bad.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("is not a sweep result"), "{}", r.stderr);
}

#[test]
fn plots_measure_from_the_goal_or_say_they_do_not() {
    let dir = crate::cli::tempdir();
    let hold = dir.join("hold.skill");
    std::fs::write(
        &hold,
        "skill hold { processor: Parallel children { ConfigMotion(k.z: 0 N/m), MotionCtrl } }",
    )
    .unwrap();
    for (world, skill, of) in [
        (
            "worlds/piston.yaml",
            "skills/insert_a.skill",
            "error to target",
        ),
        (
            "worlds/block.yaml",
            "skills/insert.skill",
            "error to target",
        ),
        // Free space has no goal: the plot says what it measures from instead.
        (
            "worlds/free_space.yaml",
            hold.to_str().unwrap(),
            "error to origin",
        ),
    ] {
        let out = dir.join("p.svg");
        let r = ebt(&[
            "run",
            skill,
            "--world",
            world,
            "--max-time",
            "0.5",
            "--plot",
            out.to_str().unwrap(),
        ]);
        assert_eq!(r.code, 1, "{}", r.stderr);
        let svg = std::fs::read_to_string(&out).unwrap();
        assert!(
            svg.contains(of) && svg.contains("force norm (N)"),
            "{world}"
        );
    }
    // An unwritable plot is a usage error, after the run.
    let r = ebt(&[
        "run",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--max-time",
        "0.1",
        "--plot",
        "/nonexistent/dir/p.svg",
    ]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(r.stderr.contains("cannot write the plot"), "{}", r.stderr);
}

/// The free-space world with `script` appended, and a skill that waits 0.5 s once
/// the gripper's sensed `ForceNorm` is above 10 N (skipped, exit 1, when it is not):
/// the directory holding `w.yaml` and `felt.skill`.
fn scripted(script: &str) -> std::path::PathBuf {
    let dir = crate::cli::tempdir();
    let free = std::fs::read_to_string(crate::binary::root().join("worlds/free_space.yaml"));
    let world = format!("{}\nscript:\n{script}", free.unwrap());
    std::fs::write(dir.join("w.yaml"), world).unwrap();
    std::fs::write(
        dir.join("felt.skill"),
        "skill felt { params { g: Gripper } pre { property(> g[ForceNorm] 10 N) } children { Wait(0.5 s) } }\n",
    )
    .unwrap();
    dir
}

/// `ebt run felt.skill` in `dir` under `runtime`, tracing into `trace`: its exit
/// code and its JSON report.
fn run_felt(dir: &std::path::Path, runtime: &str, trace: &str) -> (i32, serde_json::Value) {
    let args = ["run", "felt.skill", "--world", "w.yaml", "--format", "json"];
    let r = crate::binary::ebt_in(
        dir,
        &[&args[..], &["--runtime", runtime, "--trace", trace]].concat(),
    );
    assert_ne!(r.code, 2, "{runtime}: {}", r.stderr);
    (r.code, serde_json::from_str(&r.stdout).unwrap())
}

#[test]
fn a_scripted_force_moves_the_end_effector_under_either_runtime() {
    // docs/world.md: the script's wrench acts on the end effector in both runtimes.
    let pushed = scripted(
        "  - { at: 0 s, force: [0, 30, 0] }\n  - { at: 0 s, object: gripper, property: ForceNorm, value: 15 N }\n",
    );
    let still = scripted("  - { at: 0 s, object: gripper, property: ForceNorm, value: 15 N }\n");
    for runtime in ["rapier", "free"] {
        let (_, moved) = run_felt(&pushed, runtime, "t.csv");
        let (_, held) = run_felt(&still, runtime, "t.csv");
        let y = |doc: &serde_json::Value| doc["final_position"][1].as_f64().unwrap();
        // 30 N against k = 1000 N/m and b = 1000 N s/m for 0.5 s: about 12 mm.
        assert!((y(&moved) - 0.0118).abs() < 5e-4, "{runtime}: {moved}");
        assert!(y(&held).abs() < 1e-9, "{runtime}: {held}");
    }
}

#[test]
fn a_scripted_sensed_value_fires_a_condition_under_either_runtime() {
    let felt = scripted("  - { at: 0 s, object: gripper, property: ForceNorm, value: 15 N }\n");
    let unfelt = scripted("  - { at: 0 s, object: gripper, property: ForceNorm, value: 5 N }\n");
    for runtime in ["rapier", "free"] {
        let (code, doc) = run_felt(&felt, runtime, "t.csv");
        assert_eq!(
            (code, &doc["outcome"]),
            (0, &"success".into()),
            "{runtime}: {doc}"
        );
        let (code, doc) = run_felt(&unfelt, runtime, "t.csv");
        assert_eq!(code, 1, "{runtime}: {doc}");
    }
}

#[test]
fn the_traces_force_norm_is_what_the_tree_sensed() {
    // The script pushes with 30 N and sets the sensed ForceNorm to 15 N: the condition
    // reads 15 N, and so does the trace's `force_norm`; `fx..fz` keep the measured force.
    let dir = scripted(
        "  - { at: 0 s, force: [0, 30, 0] }\n  - { at: 0 s, object: gripper, property: ForceNorm, value: 15 N }\n",
    );
    for runtime in ["rapier", "free"] {
        run_felt(&dir, runtime, "t.csv");
        run_felt(&dir, runtime, "t.jsonl");
        let csv = std::fs::read_to_string(dir.join("t.csv")).unwrap();
        let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
        let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
        let jsonl = std::fs::read_to_string(dir.join("t.jsonl")).unwrap();
        for (row, line) in csv.lines().skip(2).zip(jsonl.lines().skip(1)) {
            let cells: Vec<&str> = row.split(',').collect();
            let value = |name: &str| cells[col(name)].parse::<f64>().unwrap();
            assert_eq!(value("force_norm"), 15.0, "{runtime}: {row}");
            assert!((value("fy") - 30.0).abs() < 1e-6, "{runtime}: {row}");
            let json: serde_json::Value = serde_json::from_str(line).unwrap();
            assert_eq!(json["force_norm"], 15.0, "{runtime}: {line}");
        }
    }
}

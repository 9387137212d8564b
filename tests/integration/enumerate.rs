//! `ebt enumerate` against the list docs/enumerate.md derives by hand, and at scale.

use std::collections::BTreeSet;

use crate::binary::{ebt, root};
use crate::cli::tempdir;

mod branches {
    include!("../../benches/branches.rs");
}

fn short(path: &str) -> String {
    let skill = path
        .trim_end_matches("/ConfigMotion")
        .rsplit('/')
        .next()
        .unwrap();
    if skill == "check_collision" {
        "retreat".into()
    } else {
        skill.into()
    }
}

struct Row {
    members: BTreeSet<String>,
    overlaps: BTreeSet<(String, String)>,
    verdict: String,
    kept: bool,
}

fn table() -> Vec<Row> {
    let doc = std::fs::read_to_string(root().join("docs/enumerate.md")).unwrap();
    let start = doc
        .find("| in force | overlaps (winner) | verdict | with block.yaml |")
        .expect("the table");
    doc[start..]
        .lines()
        .skip(2)
        .take_while(|l| l.starts_with('|'))
        .map(|l| {
            let cells: Vec<&str> = l.trim_matches('|').split('|').map(str::trim).collect();
            let members = cells[0].split(", ").map(String::from).collect();
            let overlaps = cells[1]
                .split("), ")
                .filter(|s| !s.is_empty())
                .map(|s| {
                    let (p, w) = s.trim_end_matches(')').split_once(" (").unwrap();
                    (p.to_string(), w.to_string())
                })
                .collect();
            Row {
                members,
                overlaps,
                verdict: cells[2].to_string(),
                kept: cells[3] == "kept",
            }
        })
        .collect()
}

fn tool(args: &[&str]) -> serde_json::Value {
    let r = ebt(args);
    assert_eq!(r.code, 0, "{}", r.stderr);
    serde_json::from_str(&r.stdout).unwrap()
}

fn compare(doc: &serde_json::Value, rows: &[&Row]) {
    let combos = doc["combinations"].as_array().unwrap();
    assert_eq!(doc["count"].as_u64().unwrap() as usize, rows.len());
    assert_eq!(combos.len(), rows.len());
    for c in combos {
        let members: BTreeSet<String> = c["active"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| short(p.as_str().unwrap()))
            .collect();
        let row = rows
            .iter()
            .find(|r| r.members == members)
            .unwrap_or_else(|| panic!("{members:?} is not in the hand-derived list"));
        let overlaps: BTreeSet<(String, String)> = c["overlaps"]
            .as_array()
            .unwrap()
            .iter()
            .map(|o| {
                (
                    o["parameter"].as_str().unwrap().to_string(),
                    short(o["winner"].as_str().unwrap()),
                )
            })
            .collect();
        assert_eq!(overlaps, row.overlaps, "{members:?}");
        let violations: Vec<String> = c["safety"]["violations"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v["message"].as_str().unwrap().to_string())
            .collect();
        match row.verdict.as_str() {
            "safe" => assert!(c["safety"]["ok"] == true, "{members:?}: {violations:?}"),
            "free drift on z" => assert_eq!(
                violations,
                ["free drift on z: no stiffness, no force"],
                "{members:?}"
            ),
            other => panic!("unknown verdict {other}"),
        }
    }
}

#[test]
fn insert_skill_matches_the_hand_derived_list() {
    let rows = table();
    assert_eq!(rows.len(), 12);
    compare(
        &tool(&["enumerate", "skills/insert.skill", "--format", "json"]),
        &rows.iter().collect::<Vec<_>>(),
    );
    let doc = tool(&[
        "enumerate",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--format",
        "json",
        "--explain",
    ]);
    compare(&doc, &rows.iter().filter(|r| r.kept).collect::<Vec<_>>());
    let pruned = doc["pruned"].as_array().unwrap();
    assert_eq!(pruned.len(), 1);
    let why = pruned[0]["why"].as_str().unwrap();
    assert!(
        why.contains("seat") && why.contains("approach_zone") && why.contains("disjoint"),
        "{why}"
    );
}

#[test]
fn deny_unsafe_fails_on_a_reachable_unsafe_set() {
    let r = ebt(&[
        "enumerate",
        "skills/insert.skill",
        "--deny",
        "unsafe",
        "--count",
    ]);
    assert_eq!(r.code, 1, "align's free z is reachable: {}", r.stdout);
    assert!(r.stdout.contains("2 unsafe (free-drift 2)"), "{}", r.stdout);
    let r = ebt(&[
        "enumerate",
        "skills/guarded_search.skill",
        "--world",
        "worlds/block.yaml",
        "--deny",
        "unsafe",
    ]);
    assert_eq!(r.code, 0, "{}", r.stdout);
}

#[test]
fn contradictory_conditions_are_pruned_and_explained() {
    let dir = tempdir();
    let f = dir.join("c.skill");
    std::fs::write(
        &f,
        "skill root { params { g: Gripper, zone: Region } processor: Parallel children { hard, soft, above, inside, MotionCtrl } }
         skill hard { params { g: Gripper } pre { property(> g[ForceNorm] 10 N) } children { ConfigMotion(k.x: 100 N/m) } }
         skill soft { params { g: Gripper } pre { property(< g[ForceNorm] 5 N) } children { ConfigMotion(k.y: 100 N/m) } }
         skill above { params { g: Gripper, zone: Region } pre { relation(zone, piz, g) } children { ConfigMotion(c_F.z: 1 N) } }
         skill inside { params { g: Gripper, zone: Region } pre { relation(zone, dz, g) } children { ConfigMotion(c_F.x: 1 N) } }",
    )
    .unwrap();
    let r = ebt(&["enumerate", f.to_str().unwrap(), "--count", "--explain"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    // 2 x 2 x 2 x 2 = 16 without pruning; hard with soft and above with inside are impossible: 3 x 3 = 9.
    assert!(r.stdout.starts_with("9 combinations"), "{}", r.stdout);
    assert!(
        r.stdout
            .contains("g[ForceNorm] cannot be Gt 10 and Lt 5 at once"),
        "{}",
        r.stdout
    );
    assert!(
        r.stdout
            .contains("cannot be both after and during zone on z"),
        "{}",
        r.stdout
    );
}

#[test]
fn forty_optional_branches_are_counted_and_judged_exactly() {
    let dir = tempdir();
    let f = dir.join("forty.skill");
    std::fs::write(&f, branches::optional_branches(40)).unwrap();
    let r = ebt(&[
        "enumerate",
        f.to_str().unwrap(),
        "--count",
        "--format",
        "json",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let doc: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(doc["count"].as_u64(), Some(1u64 << 40));
    assert!(
        doc["combinations"].as_array().unwrap().is_empty(),
        "--count lists nothing"
    );
    // Each branch adds 3 N of oscillation on x: 34 branches or more exceed F_max = 100 N.
    let binomial = |n: u64, k: u64| (0..k).fold(1u64, |acc, i| acc * (n - i) / (i + 1));
    let expected: u64 = (34..=40).map(|j| binomial(40, j)).sum();
    assert_eq!(doc["safety"]["unsafe"].as_u64(), Some(expected));
    assert_eq!(
        doc["safety"]["by_kind"]["saturation"].as_u64(),
        Some(expected)
    );
}

#[test]
fn a_limit_streams_the_first_sets_of_a_huge_tree() {
    let dir = tempdir();
    let f = dir.join("wide.skill");
    std::fs::write(&f, branches::wide_tree(2_000)).unwrap();
    let r = ebt(&[
        "enumerate",
        f.to_str().unwrap(),
        "--limit",
        "5",
        "--format",
        "json",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let doc: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(doc["combinations"].as_array().unwrap().len(), 5);
    assert!(
        doc["count_log2"].as_f64().unwrap() > 128.0,
        "far more than 2^128 sets"
    );
    let human = ebt(&["enumerate", f.to_str().unwrap(), "--limit", "3"]);
    assert!(human.stdout.starts_with("about 2^"), "{}", human.stdout);
    assert!(human.stdout.contains("more (raise --limit)"));
}

#[test]
fn independent_branches_are_judged_in_closed_form() {
    // 40 optional branches: k.z = 0 (Z), c_F.z = -5 N (C), two 60 N oscillations on x
    // (A1, A2; together 120 N > F_max = 100 N), and 36 on goals, offsets and
    // frequencies that no verdict reads. Free drift on z: Z and not C, 2^38 sets;
    // saturation: A1 and A2, 2^38; both: 2^36.
    let mut settings = vec![
        "k.z: 0 N/m".to_string(),
        "c_F.z: -5 N".to_string(),
        "A_F.x: 60 N".to_string(),
        "A_F.x: 60 N, f_F.x: 2 Hz".to_string(),
    ];
    let irrelevant = ["x_g.x", "x_g.y", "x_off.z", "f_F.y", "phi_F.z", "F_w.x"];
    for i in 0..36 {
        let p = irrelevant[i % irrelevant.len()];
        let unit = if p.starts_with("f_") {
            "Hz"
        } else if p.starts_with("phi") {
            "deg"
        } else if p.starts_with("F_w") {
            "N"
        } else {
            "cm"
        };
        settings.push(format!("{p}: {} {unit}", i + 1));
    }
    let mut s = String::from("skill root { params { g: Gripper } processor: Parallel children { ");
    for i in 0..40 {
        s.push_str(&format!("b{i}, "));
    }
    s.push_str("MotionCtrl } }\n");
    for (i, set) in settings.iter().enumerate() {
        s.push_str(&format!(
            "skill b{i} {{ params {{ g: Gripper }} pre {{ property(> g[ForceNorm] {i} N) }} children {{ ConfigMotion({set}) }} }}\n"
        ));
    }
    let dir = tempdir();
    let f = dir.join("closed_form.skill");
    std::fs::write(&f, s).unwrap();
    let r = ebt(&[
        "enumerate",
        f.to_str().unwrap(),
        "--count",
        "--format",
        "json",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let doc: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    let (fd, sat, both) = (1u64 << 38, 1u64 << 38, 1u64 << 36);
    assert_eq!(
        doc["safety"]["by_kind"]["free-drift"].as_u64(),
        Some(fd),
        "{doc}"
    );
    assert_eq!(
        doc["safety"]["by_kind"]["saturation"].as_u64(),
        Some(sat),
        "{doc}"
    );
    assert_eq!(
        doc["safety"]["unsafe"].as_u64(),
        Some(fd + sat - both),
        "{doc}"
    );
}

#[test]
fn forty_branches_on_different_parameters_are_summarised() {
    for (name, text) in [
        ("distinct", branches::distinct_branches()),
        ("mixed", branches::mixed_branches()),
    ] {
        let dir = tempdir();
        let f = dir.join(format!("{name}.skill"));
        std::fs::write(&f, text).unwrap();
        let r = ebt(&["enumerate", f.to_str().unwrap(), "--count"]);
        assert_eq!(r.code, 0, "{}", r.stderr);
        assert!(
            r.stdout.starts_with("1099511627776 combinations: ") && r.stdout.contains(" unsafe ("),
            "{name}: {}",
            r.stdout
        );
        assert!(!r.stdout.contains("not summarised"), "{name}: {}", r.stdout);
    }
}

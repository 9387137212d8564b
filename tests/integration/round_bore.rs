//! The bore as its exact surface of revolution (`block.body.surface: round`): what a
//! cylinder meets in closed form instead of the 32 wedges. Facts of geometry and of
//! Coulomb friction, the same ones the wedge model is held to where they apply.

use crate::binary::ebt_json;

/// `--set` values for the round bore with the gripper over the believed axis and a
/// still rod, plus `extra`.
fn round<'a>(extra: &[&'a str]) -> Vec<&'a str> {
    let mut sets = vec!["block.body.surface=round", "start_offset=0", "swing=0"];
    sets.extend_from_slice(extra);
    sets
}

/// `ebt run SKILL` on the piston world for `max_time` with `--set` `sets`, as JSON
/// if `json`.
fn run_args<'a>(skill: &'a str, max_time: &'a str, sets: &[&'a str], json: bool) -> Vec<&'a str> {
    let mut args = vec![
        "run",
        skill,
        "--world",
        "worlds/piston.yaml",
        "--max-time",
        max_time,
    ];
    if json {
        args.extend_from_slice(&["--format", "json"]);
    }
    for s in sets {
        args.extend_from_slice(&["--set", s]);
    }
    args
}

/// Push alone (skill A) with the bore `misalignment` off toward `direction`.
fn push(misalignment: &str, direction: &str) -> serde_json::Value {
    let m = format!("misalignment={misalignment}");
    let d = format!("misalignment_direction={direction}");
    ebt_json(&run_args(
        "skills/insert_a.skill",
        "8",
        &round(&[&m, &d, UPRIGHT]),
        true,
    ))
    .1
}

/// A wrist stiff enough that the piston stays upright (the closed forms' premise).
pub(crate) const UPRIGHT: &str = "robot.angular_stiffness=[2000, 2000, 2000]";

/// A straight Push catches the bore when the piston's rounded rim lands inside the
/// chamfer's top edge: its core's radius `r - e` (39.7 mm) plus the offset within
/// `R + c` (40.1 + 0.55 mm), so below 0.95 mm in every direction, and stands on the
/// deck beyond it. "Straight": the wrist stiff enough (2000 N m/rad) that the piston
/// does not tip; at the iiwa's 300 N m/rad it tips into the bore from further off
/// (docs/operating-point.md). (The wedges catch from 0.90 to 0.95 mm toward a wedge's corner
/// and from 0.95 to 0.96 mm toward a chord's middle: a straight landing does not
/// tell the two apart.)
#[test]
fn a_straight_push_catches_the_bore_within_the_chamfers_reach() {
    for direction in ["0deg", "5.625deg", "45deg", "200deg"] {
        let inside = push("0.85mm", direction);
        assert_eq!(inside["outcome"], "success", "{direction}: {inside}");
        let outside = push("1.05mm", direction);
        assert_eq!(outside["outcome"], "timeout", "{direction}: {outside}");
        // Standing on the deck: the crown 2 mm above the target, whose underside is 2 mm in.
        let depth = outside["goal"]["depth"].as_f64().unwrap();
        assert!((depth - 0.002).abs() < 2e-4, "{direction}: depth {depth}");
    }
}

/// Seated in the round bore, the piston is within the clearance of the axis: the
/// goal's radial error is at most R - r = 0.1 mm.
#[test]
fn a_caught_piston_is_seated_within_the_clearance() {
    let doc = push("0.5mm", "30deg");
    assert_eq!(doc["outcome"], "success", "{doc}");
    let radial = doc["goal"]["radial"].as_f64().unwrap();
    assert!(radial <= 1e-4 + 1e-6, "radial {radial}");
}

/// The contact solver's substeps are a world setting, a whole number from 1 to 16;
/// anything else is refused at the `--set` with the range in the help.
#[test]
fn substeps_outside_their_range_are_refused() {
    for bad in ["0", "2.5", "17"] {
        let set = format!("robot.substeps={bad}");
        let r = crate::binary::ebt(&run_args("skills/insert_a.skill", "0.1", &[&set], false));
        assert_eq!(r.code, 2, "{bad}: {}", r.stderr);
        assert!(r.stderr.contains("1 to 16 substeps"), "{bad}: {}", r.stderr);
    }
    let ok = crate::binary::ebt(&run_args(
        "skills/insert_a.skill",
        "0.1",
        &["robot.substeps=2"],
        false,
    ));
    assert_eq!(ok.code, 1, "{}", ok.stderr);
}

/// The substeps reach the solver: a contact run with one substep a step ends
/// elsewhere than with the default four.
#[test]
fn substeps_change_the_contact_solution() {
    let at = |sets: &[&str]| {
        ebt_json(&run_args("skills/insert_a.skill", "2", sets, true)).1["final_position"].clone()
    };
    let four = at(&["misalignment=3mm"]);
    let one = at(&["misalignment=3mm", "robot.substeps=1"]);
    assert_ne!(four, one);
}

/// The block world's peg in its round bore: the only pair that touches the bore is
/// the peg's, so nothing else makes rapier rebuild its contact graph every step; the
/// pair's changing list of manifolds must be handled as a composite's. Seated when
/// the bore is where the robot believes; standing on the block 6 mm off.
#[test]
fn the_block_worlds_peg_meets_a_round_bore() {
    for (offset, code) in [("0", 0), ("0.5mm", 0), ("6mm", 1)] {
        let set = format!("block.error.position.x={offset}");
        let r = crate::binary::ebt(&[
            "run",
            "skills/insert.skill",
            "--world",
            "worlds/block.yaml",
            "--max-time",
            "20",
            "--set",
            "block.body.surface=round",
            "--set",
            &set,
        ]);
        assert_eq!(r.code, code, "{offset}: {}", r.stderr);
    }
}

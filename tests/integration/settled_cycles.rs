//! A run that repeats itself every few ticks ends early as the time-out it would
//! become (docs/cli.md, "Ending at rest"): a Table II row-B trial held on the deck
//! under Shake, run through `ebt_sim::run` with the early end on and off.

use std::path::Path;

use ebt_sim::{Outcome, Report, RuntimeKind};

/// The first failure of docs/data/table2_b.json's 2-5 mm bin: the bore 5.0 mm off
/// the believed axis; the piston lands beside it and stays, held by friction under
/// Push, while the gripper traces Shake's orbit (2 Hz: 10 ticks a turn) to the limit.
const SEED: u64 = 18_423_847_350_733_858_352;
const MISALIGNMENT: &str = "misalignment=0.004996276298481043m";

/// The trial, with the early end on or off; also the fastest the end effector moved
/// at a tick in the last second before the end, and the contributions in force then.
fn shaken(early_end: bool) -> (Report, f64, Vec<String>) {
    let checked = ebt_lang::check_path(Path::new("skills/insert_b.skill"), &Default::default());
    assert!(checked.is_valid(), "{:?}", checked.diags);
    let mut sources = ebt_lang::SourceMap::default();
    let sets = [MISALIGNMENT.to_owned()];
    let world = ebt_world::load(
        Path::new("worlds/piston.yaml"),
        &sets,
        SEED,
        1 << 20,
        &mut sources,
    )
    .unwrap_or_else(|d| panic!("{:?}", d[0].message));
    let root = checked.program.root.expect("a root skill");
    let mut exec = ebt_exec::build(&checked.program, root, &world)
        .unwrap_or_else(|d| panic!("{:?}", d[0].message));
    let mut runtime = RuntimeKind::Rapier.build(&world).expect("the piston scene");
    let mut rows: Vec<(f64, f64, String)> = Vec::new();
    let report = ebt_sim::run(
        &mut exec,
        &world,
        runtime.as_mut(),
        world.robot.max_time,
        early_end,
        &mut |row| rows.push((row.t, row.ee.v.norm(), row.active.to_owned())),
    );
    let end = rows.last().map_or(0.0, |r| r.0);
    let last: Vec<_> = rows.iter().filter(|r| r.0 > end - 1.0).collect();
    let fastest = last.iter().map(|r| r.1).fold(0.0, f64::max);
    let active = last.iter().map(|r| r.2.clone()).collect();
    (report, fastest, active)
}

#[test]
fn a_trial_held_under_shake_ends_early_as_the_time_out_it_becomes() {
    let (early, moving, window) = shaken(true);
    let (full, _, _) = shaken(false);
    assert_eq!(full.outcome, Outcome::Timeout, "{}", full.explanation());
    assert!(full.at_rest_from.is_none());
    let since = early.at_rest_from.unwrap_or_else(|| {
        panic!(
            "the chatter ran to {} s without ending early",
            early.sim_time
        )
    });
    // What the sweep counts and a replay explains: the same.
    assert_eq!(early.outcome, full.outcome);
    assert_eq!(early.reason, full.reason);
    assert_eq!(
        early.cause, full.cause,
        "the same contribution in force at the limit"
    );
    assert_eq!(early.contacts, full.contacts);
    assert_eq!((early.ticks, early.sim_time), (full.ticks, full.sim_time));
    let (a, b) = (early.goal.expect("a goal"), full.goal.expect("a goal"));
    assert_eq!(a.met, b.met);
    // Where it stands: the cycle ends at the limit's point of the orbit, and the
    // drift it allows, continued to the limit, stays within 10 um.
    let creep = (early.final_position - full.final_position).norm();
    assert!(creep < 1e-5, "{creep} m from the full run's end");
    assert!((a.depth - b.depth).abs() <= creep + 1e-12);
    assert!((a.radial - b.radial).abs() <= creep + 1e-12);
    // A cycle, not a rest: the end effector moves far faster than the 10 um/s of a
    // body at rest (3.4 mm/s), with Shake's excitation in force.
    assert!(moving > 1e-3, "fastest {moving} m/s in the last second");
    assert!(window.iter().all(|a| a.contains("shake")), "{window:?}");
    assert!(
        since < full.sim_time - 20.0,
        "ended from {since} s: most of the {} s is repetition",
        full.sim_time
    );
}

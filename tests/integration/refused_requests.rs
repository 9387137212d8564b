//! Requests refused before they run, and a trial's refusal at its place: a time
//! limit that is not a finite non-negative number (through `ebt_api`, as a
//! library caller sends it), `--precision` without a text trace, a `--vary` value
//! the world refuses only in a later bin.

use std::path::PathBuf;

use crate::binary::{ebt_in, root};
use crate::cli::tempdir;

fn at(p: &str) -> PathBuf {
    root().join(p)
}

fn run_request(max_time: f64) -> ebt_api::RunRequest {
    ebt_api::RunRequest {
        file: at("skills/insert.skill"),
        world: at("worlds/block.yaml"),
        skill: None,
        sets: Vec::new(),
        warn_bare_numbers: false,
        seed: 0,
        runtime: ebt_sim::RuntimeKind::Free,
        robot: None,
        max_time: Some(max_time),
        trace: None,
        precision: None,
        plot: None,
        max_file_bytes: 1 << 24,
    }
}

fn sweep_request(max_time: f64) -> ebt_api::SweepRequest {
    ebt_api::SweepRequest {
        file: at("skills/insert.skill"),
        world: at("worlds/block.yaml"),
        axes: vec![ebt_sim::Axis {
            key: "block.error.position.x".into(),
            edges: vec![0.0, 0.001],
        }],
        trials: 1,
        seed: 0,
        jobs: None,
        skill: None,
        sets: Vec::new(),
        runtime: ebt_sim::RuntimeKind::Free,
        shard: None,
        out: None,
        resume: None,
        max_time: Some(max_time),
        early_end: true,
        only_cell: None,
        max_file_bytes: 1 << 24,
    }
}

/// Asserts `r` is a refusal naming `value`.
fn refused_naming<T: std::fmt::Debug>(r: Result<T, ebt_api::Error>, value: &str) {
    match r {
        Err(ebt_api::Error::Refused { reason }) => {
            assert!(reason.contains(value), "`{value}` not in `{reason}`");
            assert!(reason.contains("max_time"), "{reason}");
        }
        other => panic!("want a refusal naming `{value}`, got {other:?}"),
    }
}

#[test]
fn a_time_limit_that_is_not_a_finite_non_negative_number_is_refused() {
    for (v, shown) in [(f64::NAN, "NaN"), (f64::INFINITY, "inf"), (-1.0, "-1")] {
        refused_naming(ebt_api::run(&run_request(v), &mut |_| {}), shown);
        refused_naming(ebt_api::sweep(&sweep_request(v), &()), shown);
    }
    // Zero is a limit: the run times out at once.
    assert!(ebt_api::run(&run_request(0.0), &mut |_| {}).is_ok());
}

#[test]
fn precision_without_a_text_trace_is_refused() {
    let dir = tempdir();
    let base = [
        "run",
        "skills/insert.skill",
        "--world",
        "worlds/block.yaml",
        "--runtime",
        "free",
        "--max-time",
        "0.1",
        "--precision",
        "3",
    ];
    let mcap = dir.join("t.mcap");
    let mcap = mcap.to_str().unwrap();
    for extra in [&[][..], &["--trace", mcap][..]] {
        let args: Vec<&str> = base.iter().chain(extra).copied().collect();
        let r = ebt_in(&root(), &args);
        assert_eq!(r.code, 2, "{args:?}: {}", r.stderr);
        assert!(
            r.stderr.contains("--precision") && r.stderr.contains(".csv"),
            "{}",
            r.stderr
        );
    }
    assert!(!dir.join("t.mcap").exists());
}

/// `ebt sweep` over one key with these bins, a trial each, from the root.
fn sweep(world: &str, runtime: &str, vary: &str, bins: &str) -> crate::binary::Run {
    ebt_in(
        &root(),
        &[
            "sweep",
            "skills/insert.skill",
            "--world",
            world,
            "--runtime",
            runtime,
            "--vary",
            vary,
            "--bins",
            bins,
            "--trials",
            "1",
            "--max-time",
            "0.05",
        ],
    )
}

#[test]
fn a_value_refused_in_a_later_bin_is_a_diagnostic_naming_the_vary() {
    // A swing of 0..1 rad is fine; the second bin draws more than a half turn. The
    // value came from the command line: no frame in the world file, as `--set`'s.
    let r = sweep("worlds/piston.yaml", "free", "swing=0..4", "0,1,4");
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(r.stderr.contains("ebt::bad-joint"), "{}", r.stderr);
    assert!(r.stderr.contains("--vary swing drew 3.65"), "{}", r.stderr);
    assert!(r.stderr.contains("more than a half turn"), "{}", r.stderr);
    assert!(
        r.stderr.contains("help: a swing's amplitude"),
        "{}",
        r.stderr
    );
}

#[test]
fn a_scene_refused_in_a_later_bin_is_shown_at_its_line_and_column() {
    // The first two bins leave the block below the peg; the third raises it into it.
    let r = sweep(
        "worlds/block.yaml",
        "rapier",
        "block.position.z=0.075..0.45",
        "0.075,0.1,0.42,0.45",
    );
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(r.stderr.contains("ebt::bad-body"), "{}", r.stderr);
    assert!(
        r.stderr.contains("`peg` starts inside `block`"),
        "{}",
        r.stderr
    );
    assert!(r.stderr.contains("worlds/block.yaml:42:5"), "{}", r.stderr);
    assert!(r.stderr.contains("worlds/block.yaml:100:5"), "{}", r.stderr);
}

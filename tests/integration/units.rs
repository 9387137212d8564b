//! Numbers on the command line (issue 29, item 4): every `--vary`, `--bins` and
//! `--set` value is checked against its key's dimension; a unit written once in a
//! range or an edge list applies to its bare numbers; a bare number is SI, and
//! one for a key the world writes in another unit is read so with a warning.

use crate::binary::{ebt, ebt_json, unwrapped};

/// `ebt sweep` of one free-runtime trial per bin, too short to matter.
fn sweep(world: &str, skill: &str, extra: &[&str]) -> crate::binary::Run {
    let mut args = vec![
        "sweep",
        skill,
        "--world",
        world,
        "--runtime",
        "free",
        "--trials",
        "1",
        "--max-time",
        "0.05",
    ];
    args.extend_from_slice(extra);
    ebt(&args)
}

fn block(extra: &[&str]) -> crate::binary::Run {
    sweep("worlds/block.yaml", "skills/insert.skill", extra)
}

fn piston(extra: &[&str]) -> crate::binary::Run {
    sweep("worlds/piston.yaml", "skills/insert_a.skill", extra)
}

#[test]
fn vary_and_bins_refuse_a_unit_of_another_dimension() {
    for (r, key, unit, value) in [
        (
            block(&["--vary", "misalignment=0..5N", "--bins", "0,5N"]),
            "misalignment",
            "mm",
            "5N",
        ),
        (
            piston(&["--vary", "start_offset=0..2s", "--bins", "0,2s"]),
            "start_offset",
            "cm",
            "2s",
        ),
        (
            piston(&[
                "--vary",
                "skill.push.c_F.z=-120mm..-40mm",
                "--bins",
                "-120mm,-40mm",
            ]),
            "skill.push.c_F.z",
            "N",
            "-120mm",
        ),
    ] {
        let err = unwrapped(&r.stderr);
        assert_eq!(r.code, 2, "{key}: {}", r.stderr);
        for word in [key, unit, value] {
            assert!(err.contains(word), "{key}: no `{word}` in {err}");
        }
    }
    // An edge in another dimension than the key's, though the range is right.
    let r = block(&["--vary", "misalignment=0..5mm", "--bins", "0,2N,5mm"]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(r.stderr.contains("2N"), "{}", r.stderr);
}

#[test]
fn a_unit_on_one_end_or_edge_applies_to_the_bare_numbers() {
    let args = |vary: &'static str, bins: &'static str| {
        vec![
            "sweep",
            "skills/insert.skill",
            "--world",
            "worlds/block.yaml",
            "--runtime",
            "free",
            "--trials",
            "1",
            "--max-time",
            "0.05",
            "--format",
            "json",
            "--vary",
            vary,
            "--bins",
            bins,
        ]
    };
    let (_, doc) = ebt_json(&args("misalignment=1..5mm", "1,2,5mm"));
    let bins = doc["bins"].as_array().unwrap();
    let edges: Vec<f64> = bins
        .iter()
        .map(|b| b["from"].as_f64().unwrap())
        .chain([bins[1]["to"].as_f64().unwrap()])
        .collect();
    let want = [0.001, 0.002, 0.005];
    assert!(
        edges.iter().zip(want).all(|(a, b)| (a - b).abs() < 1e-12),
        "{edges:?}"
    );
}

#[test]
fn bare_bins_outside_a_range_with_a_unit_say_what_to_write() {
    let r = block(&["--vary", "misalignment=0..5mm", "--bins", "0,1,5"]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    let err = unwrapped(&r.stderr);
    assert!(err.contains("bare numbers are SI"), "{err}");
    assert!(err.contains("`0,1,5mm`"), "{err}");
    // Two units in one list leave a bare number ambiguous: write one on each.
    let r = block(&["--vary", "misalignment=0..5mm", "--bins", "0,1cm,3,5mm"]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(unwrapped(&r.stderr).contains("`3`"), "{}", r.stderr);
}

#[test]
fn a_bare_number_for_a_key_written_in_another_unit_warns() {
    let run = |set: &str| {
        ebt(&[
            "run",
            "skills/insert.skill",
            "--world",
            "worlds/block.yaml",
            "--runtime",
            "free",
            "--max-time",
            "0.05",
            "--set",
            set,
        ])
    };
    let r = run("misalignment=2");
    assert_ne!(r.code, 2, "{}", r.stderr);
    let err = unwrapped(&r.stderr);
    assert!(err.contains("warning"), "{err}");
    assert!(err.contains("2 m"), "{err}");
    assert!(err.contains("2000 mm"), "{err}");
    assert!(err.contains("`misalignment=2mm`"), "{err}");
    // With its unit, or zero, nothing to warn of.
    for set in ["misalignment=2mm", "misalignment=0"] {
        let r = run(set);
        assert!(!r.stderr.contains("warning"), "{set}: {}", r.stderr);
    }
    // The same in a sweep, for `--set` and for a bare `--vary`.
    let r = block(&[
        "--set",
        "misalignment=0.002",
        "--vary",
        "block.error.position.x=0..1mm",
        "--bins",
        "0,1mm",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(unwrapped(&r.stderr).contains("2 mm"), "{}", r.stderr);
    let r = piston(&["--vary", "start_offset=0..0.1", "--bins", "0,0.1"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let err = unwrapped(&r.stderr);
    assert!(err.contains("warning") && err.contains("cm"), "{err}");
}

#[test]
fn every_help_that_takes_a_number_says_what_a_bare_one_means() {
    for (command, flags) in [
        ("run", &["--set", "--max-time"][..]),
        ("sweep", &["--vary", "--bins", "--set", "--max-time"][..]),
    ] {
        let help = ebt(&[command, "--help"]).stdout;
        for flag in flags {
            let start = help
                .find(&format!("      {flag} <"))
                .unwrap_or_else(|| panic!("{command} --help has no {flag}"));
            let rest = &help[start + 6..];
            let end = rest[2..].find("\n      -").map_or(rest.len(), |e| e + 2);
            let text = unwrapped(&rest[..end]);
            assert!(
                text.contains("bare number") && (text.contains("SI") || text.contains("seconds")),
                "{command} {flag}: {text}"
            );
        }
    }
}

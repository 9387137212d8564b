//! Hostile input: every case ends in a diagnostic and exit 2 (or 0 where valid),
//! never a panic, a hang or a stack overflow.

use crate::binary::ebt;
use crate::cli::tempdir;

/// Writes `bytes` to a file, checks it, and returns the run.
fn check_bytes(name: &str, bytes: &[u8]) -> crate::binary::Run {
    let dir = tempdir();
    let f = dir.join(name);
    std::fs::write(&f, bytes).unwrap();
    let run = ebt(&["check", f.to_str().unwrap()]);
    assert!(
        run.code == 0 || run.code == 2,
        "{name}: exit {} (101 is a panic)\n{}",
        run.code,
        run.stderr
    );
    assert!(!run.stderr.contains("panicked"), "{name}: {}", run.stderr);
    run
}

#[test]
fn an_empty_file_declares_nothing() {
    let run = check_bytes("empty.skill", b"");
    assert_eq!(run.code, 2);
    assert!(run.stderr.contains("declares no skill"), "{}", run.stderr);
}

#[test]
fn binary_bytes_and_invalid_utf8_are_located() {
    let bytes: Vec<u8> = (0..4096u32)
        .map(|i| (i.wrapping_mul(2654435761) >> 13) as u8)
        .collect();
    let run = check_bytes("binary.skill", &bytes);
    assert_eq!(run.code, 2);
    let run = check_bytes(
        "latin1.skill",
        b"skill a { children { MotionCtrl } }\n# caf\xe9\n",
    );
    assert_eq!(run.code, 2);
    assert!(run.stderr.contains("latin1.skill:2:6"), "{}", run.stderr);
    let run = check_bytes("nul.skill", b"skill a {\0 children { MotionCtrl } }");
    assert_eq!(run.code, 2);
}

#[test]
fn twenty_thousand_nested_levels() {
    let deep = format!(
        "skill a {{ processor: {}Serial{} children {{ MotionCtrl }} }}",
        "NoFail(".repeat(20_000),
        ")".repeat(20_000)
    );
    let run = check_bytes("deep.skill", deep.as_bytes());
    assert_eq!(run.code, 2);
    assert!(run.stderr.contains("nest more than"), "{}", run.stderr);
    let brackets = format!("skill a {{ children {{ {}", "[".repeat(20_000));
    assert_eq!(check_bytes("brackets.skill", brackets.as_bytes()).code, 2);
    let nots = format!(
        "skill a {{ params {{ x: G }} pre {{ {}isGrounded(x) }} children {{ MotionCtrl }} }}",
        "not ".repeat(20_000)
    );
    assert_eq!(
        check_bytes("nots.skill", nots.as_bytes()).code,
        0,
        "20,000 negations are valid"
    );
}

#[test]
fn a_chain_of_twenty_thousand_skills() {
    let n = 20_000;
    let mut src = String::new();
    for i in 0..n {
        src.push_str(&format!("skill s{i} {{ children {{ s{} }} }}\n", i + 1));
    }
    src.push_str(&format!("skill s{n} {{ children {{ MotionCtrl }} }}\n"));
    assert_eq!(check_bytes("chain.skill", src.as_bytes()).code, 0);
    let dir = tempdir();
    let f = dir.join("chain.skill");
    std::fs::write(&f, &src).unwrap();
    let tree = ebt(&["tree", f.to_str().unwrap()]);
    assert_eq!(tree.code, 0, "{}", tree.stderr);
    assert!(tree.stdout.contains("deeper levels not drawn"));
    assert!(tree.stdout.len() < 1_000_000, "the drawing stays small");
    let dot = ebt(&["tree", f.to_str().unwrap(), "--format", "dot"]);
    assert_eq!(dot.code, 0);
    // Close the chain into a cycle of 20,001 skills.
    let cyclic = src.replace("children { MotionCtrl }", "children { s0 }");
    let run = check_bytes("cycle.skill", cyclic.as_bytes());
    assert_eq!(run.code, 2);
    assert!(run.stderr.contains("contains itself"), "{}", run.stderr);
}

#[test]
fn an_identifier_of_200000_characters() {
    let name = "a".repeat(200_000);
    let run = check_bytes(
        "long.skill",
        format!("skill {name} {{ children {{ MotionCtrl }} }}").as_bytes(),
    );
    assert_eq!(run.code, 0);
    let run = check_bytes(
        "long_bad.skill",
        format!("skill r {{ children {{ {name} }} }}").as_bytes(),
    );
    assert_eq!(run.code, 2);
    assert!(
        run.stderr.len() < 10_000,
        "the diagnostic shows an excerpt, not the whole line"
    );
}

#[test]
fn a_ten_megabyte_file() {
    let text = generated::generate(10_000_000);
    assert!(text.len() >= 10_000_000);
    let run = check_bytes("big.skill", text.as_bytes());
    assert_eq!(run.code, 0, "{}", &run.stderr[..run.stderr.len().min(2000)]);
    // The same file broken at its very end.
    let broken = format!("{text}skill broken {{ children {{ s1 ) }}");
    let run = check_bytes("big_broken.skill", broken.as_bytes());
    assert_eq!(run.code, 2);
}

mod generated {
    include!("../../benches/gen.rs");
}

/// Inputs the fuzzer found, each named after the bug it caught.
#[test]
fn fuzz_regressions_end_in_a_diagnostic() {
    let dir = crate::binary::root().join("tests/integration/regressions");
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        n += 1;
        let p = path.to_str().unwrap();
        let run = if p.ends_with(".yaml") {
            ebt(&["check", "skills/insert.skill", "--world", p])
        } else {
            ebt(&["check", p])
        };
        assert!(
            run.code == 0 || run.code == 2,
            "{}: exit {}\n{}",
            path.display(),
            run.code,
            run.stderr
        );
    }
    assert!(n >= 1);
}

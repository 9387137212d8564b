//! The lints that need no world run in plain `ebt check`: a `Timeout` that can
//! never fire is a fact of the tree's shape.

use crate::binary::ebt;

#[test]
fn plain_check_warns_of_a_timeout_that_never_fires() {
    let r = ebt(&[
        "check",
        "tests/integration/lint_corpus/timeout_never_fires.skill",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(
        r.stderr.contains("ebt::timeout-never-fires"),
        "{}",
        r.stderr
    );
    assert!(
        r.stderr.contains("timeout_never_fires.skill:"),
        "positioned: {}",
        r.stderr
    );
    // Once, with a world as without.
    let w = ebt(&[
        "check",
        "tests/integration/lint_corpus/timeout_never_fires.skill",
        "--world",
        "worlds/block.yaml",
    ]);
    assert_eq!(w.code, 0, "{}", w.stderr);
    assert_eq!(
        w.stderr.matches("ebt::timeout-never-fires").count(),
        1,
        "{}",
        w.stderr
    );
}

//! Where exact agreement is impossible, pinned so that a change on either side shows.

use crate::oracle::{Verdict, pest_rejects, tree_sitter_rejects, verdict};

/// The tree-sitter runtime skips a byte-order mark at byte 0 before any lexer
/// or external scanner runs (lib/src/lexer.c, `ts_lexer_start`), so no grammar
/// can refuse it; pest refuses it (U+FEFF is not WHITESPACE).
#[test]
fn a_leading_byte_order_mark_is_skipped_by_tree_sitter_only() {
    let src = "\u{feff}skill a { children { MotionCtrl } }\n";
    assert_eq!(pest_rejects(src), Ok(true));
    assert!(!tree_sitter_rejects(src));
    // Anywhere else it is a stray character to both.
    for src in [
        " \u{feff}skill a {}",
        "skill a {\u{feff}}",
        "skill a {} \u{feff}",
    ] {
        assert_eq!(verdict(src), Verdict::Agree(true), "{src:?}");
    }
}

/// Brackets nested deeper than 64 levels are refused by the loader before pest
/// runs (`ebt::too-deep`), so pest gives no verdict there; the grammar itself
/// nests without limit, and tree-sitter accepts such a processor.
#[test]
fn deep_nesting_has_no_pest_verdict() {
    let nested = |depth: usize| {
        format!(
            "skill a {{ processor: {}Serial{} }}",
            "NoFail(".repeat(depth),
            ")".repeat(depth)
        )
    };
    // The body's `{` is the first level.
    assert_eq!(verdict(&nested(63)), Verdict::Agree(false));
    assert!(matches!(verdict(&nested(64)), Verdict::Unjudged(_)));
    assert!(!tree_sitter_rejects(&nested(64)));
}

//! Random texts from the language's tokens, in random contexts, joined by
//! random blanks and comments: both parsers must give the same verdict.

use std::cell::RefCell;

use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestRunner};

use crate::oracle::{Tally, verdict};

/// A context with a hole (`@`) for the generated tokens, and the tokens that
/// make sense there (besides [`COMMON`]), separated by `|`. Some are several
/// tokens, where the grammar's look-aheads decide: `5 y:` (a unit or the next
/// name), `k .z`, `Serial *`.
const CONTEXTS: [(&str, &str); 9] = [
    (
        "@",
        r#"skill|primitive|use|library|"a.skill"|a|:|T|{|}|skill a {}"#,
    ),
    (
        "skill a @",
        "{|}|:|T|params|pre|post|processor|children|exec|pre {}|processor: ?",
    ),
    (
        "skill a { params { @ } }",
        r#"g|:|Gripper|(|"l"|)|80|N|m|[0, 0, 1]|true|user|x: 5|y:|y :|nan|Inf("l")|[,]|[]"#,
    ),
    (
        "skill a { pre { @ } }",
        "not|nothing|c|(|)|g|isType|g[P]|notx|{|not c()|nan",
    ),
    (
        "skill a { post { c(@) } }",
        "g|g[P]|[|]|<|>=|!=|=|10|N|dx|not|true|µm|5 m:|[1,]|[,]|x [P]|-nan|-nanx|g[1]",
    ),
    (
        "skill a { children { @ } }",
        "a|F|(|)|k.z|:|0|N/m|MotionCtrl|F()|F(,)",
    ),
    (
        "skill a { children { F(@) } }",
        "k.z|k.3|k|.|z|:|0|N/m|true|x|[1, 2, 3]|m|-80|k .z|k. z|nan|inf.z|false:|k.3e",
    ),
    (
        "skill a { processor: @ }",
        "Serial|*|->|->*|?|?*|(|)|3|5|s|Timeout|1e2|Serial *|-> *|inf|-inf|nan*",
    ),
    (
        "primitive p { exec: @ }",
        "Foo|(|)|stop|:|true|false|x|.|1|m|Foo(true)",
    ),
];

/// Tokens and pieces of tokens offered in every context.
const COMMON: &str = concat!(
    r#",|:|[|]|(|)|{|}|*|/|^|-|+|.|e|0.2|1.|5e|s^-2|5 s^-2|"|"x\"y"|"a"#,
    "\0b\"|\"a\nb\"|\"\\|\\|#|µ|nan|-inf|Infinity|+|\u{c}|1 m/s^-2|2 N*|3 m^"
);

/// Between two tokens: nothing, blanks, or a comment.
const GAPS: [&str; 9] = ["", "", " ", "  ", "\n", "\t", "\r\n", " # c\n", "#\0\n"];

fn pool(tokens: &'static str) -> Vec<&'static str> {
    tokens.split('|').collect()
}

/// One generated text: a context and its hole's tokens, each after a gap.
fn text() -> impl Strategy<Value = String> {
    (0..CONTEXTS.len()).prop_flat_map(|c| {
        let (template, own) = CONTEXTS[c];
        let token = prop_oneof![
            4 => proptest::sample::select(pool(own)),
            1 => proptest::sample::select(pool(COMMON)),
        ];
        let gap = proptest::sample::select(&GAPS[..]);
        proptest::collection::vec((token, gap), 0..9).prop_map(move |tokens| {
            let hole: String = tokens.iter().map(|(t, g)| format!("{g}{t}")).collect();
            template.replace('@', &hole)
        })
    })
}

/// Texts per run; each run draws new ones (PROPTEST_RNG_SEED=N replays a run).
const CASES: u32 = 16_000;

#[test]
fn generated_texts_get_one_verdict() {
    let tally = RefCell::new(Tally::default());
    let config = Config {
        cases: CASES,
        failure_persistence: None,
        ..Config::default()
    };
    let result = TestRunner::new(config).run(&text(), |src| {
        tally
            .borrow_mut()
            .record("generated", verdict(&src))
            .map_err(TestCaseError::fail)
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    let tally = tally.into_inner();
    tally.assert_agreement(CASES as usize);
    // The generator reaches both verdicts often, so neither side is tested by luck.
    assert!(
        tally.accepted >= CASES as usize / 15 && tally.refused >= CASES as usize / 15,
        "accepted {}, refused {}",
        tally.accepted,
        tally.refused
    );
}

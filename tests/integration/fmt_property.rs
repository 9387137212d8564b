//! `ebt fmt` as a property over generated skills (the cargo-fuzz target `fmt`
//! runs the same property on the fuzzer's bytes): idempotent, and keeping the
//! syntax tree, every comment and `ebt tree`'s drawings.

use proptest::prelude::*;

use crate::skill_gen::{drawings, fmt_keeps, generate};

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn fmt_keeps_the_tree_the_comments_and_the_drawings(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        fmt_keeps(&generate(&bytes));
    }
}

#[test]
fn most_generated_skills_check_so_their_drawings_are_compared() {
    let mut drawn = 0;
    for seed in 0..100u32 {
        let bytes: Vec<u8> = (0..400u32)
            .map(|i| (seed.wrapping_mul(2_654_435_761) ^ i.wrapping_mul(40_503)).to_le_bytes()[1])
            .collect();
        drawn += usize::from(drawings(&generate(&bytes)).is_some());
    }
    assert!(drawn >= 80, "only {drawn} of 100 generated skills check");
}

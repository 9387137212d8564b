//! What `--seed` changes: the world's `random:` values, under either runtime.

use crate::binary::{ebt, ebt_json};

fn final_position(seed: &str) -> serde_json::Value {
    let (_, doc) = ebt_json(&[
        "run",
        "skills/insert_a.skill",
        "--world",
        "worlds/piston.yaml",
        "--runtime",
        "free",
        "--max-time",
        "1",
        "--seed",
        seed,
        "--format",
        "json",
    ]);
    doc["final_position"].clone()
}

#[test]
fn the_seed_changes_a_free_run_and_run_help_says_so() {
    // The piston world draws its misalignment and start direction from the seed.
    assert_eq!(final_position("1"), final_position("1"));
    assert_ne!(final_position("1"), final_position("2"));
    let help = ebt(&["run", "--help"]).stdout;
    let help = crate::binary::unwrapped(&help);
    assert!(
        !help.contains("free runtime has none") && help.contains("under either runtime"),
        "{help}"
    );
}

//! Writes a valid skill file of about N bytes to stdout, for benchmarks:
//! `cargo run --release --example gen_skills -- 10000000 > big.skill`.
//!
//! Skills form a binary tree (skill i has children 2i and 2i+1), so the file
//! has one root, depth log2(count), and every kind of field and condition.

use std::io::Write;

fn main() {
    let bytes: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(10_000_000);
    let text = ebt_gen::generate(bytes);
    std::io::stdout()
        .write_all(text.as_bytes())
        .expect("stdout");
}

mod ebt_gen {
    include!("../benches/gen.rs");
}

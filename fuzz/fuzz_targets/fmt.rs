#![no_main]
//! `ebt fmt` as a property over skills generated from the fuzzer's bytes: the
//! generator and the property are tests/integration/skill_gen.rs, which the
//! integration test `fmt_property` also runs (without nightly).

use libfuzzer_sys::fuzz_target;

#[path = "../../tests/integration/skill_gen.rs"]
mod skill_gen;

fuzz_target!(|data: &[u8]| {
    skill_gen::fmt_keeps(&skill_gen::generate(data));
});

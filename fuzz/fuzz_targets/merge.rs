//! `ebt merge` and `ebt sweep --resume` fed random and mutated shard files: the
//! readers (JSON into a `SweepResult`), the checks (identity, counts recomputed
//! from the record) and the merge itself. No panic, no hang; a result that
//! passes must print again.
#![no_main]

use ebt_sim::SweepResult;
use libfuzzer_sys::fuzz_target;

fn parse(bytes: &[u8]) -> Option<SweepResult> {
    serde_json::from_slice(bytes).ok()
}

fuzz_target!(|data: &[u8]| {
    // Two files split at the first NUL byte; without one, the same file twice.
    let (a, b) = match data.iter().position(|&x| x == 0) {
        Some(i) => (&data[..i], &data[i + 1..]),
        None => (data, data),
    };
    let Some(first) = parse(a) else {
        return;
    };
    let second = parse(b);
    let mut parts = vec![("a.json".to_owned(), first.clone())];
    check(ebt_sim::merge(&parts));
    let resumed = ebt_sim::resume(first.clone(), &first);
    if let Err(e) = &resumed {
        let _ = e.to_string();
    }
    let _ = serde_json::to_string(&first);
    if let Some(second) = second {
        parts.push(("b.json".to_owned(), second.clone()));
        check(ebt_sim::merge(&parts));
        if let Err(e) = ebt_sim::resume(first, &second) {
            let _ = e.to_string();
        }
    }
});

/// A merged result prints; a refusal has a message.
fn check(merged: Result<SweepResult, ebt_sim::MergeError>) {
    match merged {
        Ok(r) => {
            let text = serde_json::to_string(&r).unwrap_or_default();
            assert!(parse(text.as_bytes()).is_some(), "a merged result reads back");
        }
        Err(e) => {
            let _ = e.to_string();
        }
    }
}

#![no_main]
//! Parse + validate + render: no input may panic, hang or overflow the stack.

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let checked = ebt_lang::check_bytes("fuzz.skill", data, &Default::default());
    for d in &checked.diags {
        let _ = ebt_lang::render_human(&checked.sources, d, Default::default());
        let _ = serde_json::to_string(&ebt_lang::DiagnosticReport::new(&checked.sources, d));
    }
    if let (true, Some(root)) = (checked.is_valid(), checked.program.root) {
        let _ = ebt_report::tree_text(&checked.program, &checked.sources, root, 64);
        let _ = ebt_report::tree_dot(&checked.program, &checked.sources, root);
    }
});

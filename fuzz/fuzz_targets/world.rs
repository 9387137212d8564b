#![no_main]
//! The world loader: any bytes, with or without `--set` overrides, end in a world or diagnostics.

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let mut sources = ebt::diag::SourceMap::default();
    let file = sources.add("fuzz.yaml".into(), text.into());
    // The last line, if it looks like one, doubles as a `--set`.
    let sets: Vec<String> = text.lines().last().filter(|l| l.contains('=')).map(|l| l.to_string()).into_iter().collect();
    match ebt::world::file::parse(file, text, &sets) {
        Ok(world) => {
            let state = ebt::world::State::new(&world);
            let _ = world.true_poses();
            let _ = state.boxes.len();
        }
        Err(diags) => {
            for d in &diags {
                let _ = ebt::diag::render_human(&sources, d, Default::default());
            }
        }
    }
});

#![no_main]
//! The world loader: any bytes, with or without `--set` overrides, end in a world or diagnostics.

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let mut sources = ebt_lang::SourceMap::default();
    let file = sources.add("fuzz.yaml".into(), text.into());
    // The last line, if it looks like one, doubles as a `--set`.
    let sets: Vec<String> = text.lines().last().filter(|l| l.contains('=')).map(|l| l.to_string()).into_iter().collect();
    match ebt_world::parse_seeded(file, text, &sets, data.len() as u64) {
        Ok(world) => {
            use ebt_sim::Runtime;
            let state = ebt_world::State::new(&world);
            let _ = world.true_poses();
            let _ = state.boxes.len();
            // A valid world builds a scene (or says why not) and steps without a panic.
            if let Ok(mut rt) = ebt_sim::Rapier::new(&world) {
                let hold = ebt_motion::Command {
                    force: nalgebra::Vector3::new(0.0, 0.0, -10.0),
                    torque: nalgebra::Vector3::zeros(),
                    damping: 10.0,
                    angular_damping: 1.0,
                };
                let zero = nalgebra::Vector3::zeros();
                for _ in 0..5 {
                    rt.step(&hold, &zero, &zero, 1e-3);
                }
                let _ = rt.touched().len();
            }
        }
        Err(diags) => {
            for d in &diags {
                let _ = ebt_lang::render_human(&sources, d, Default::default());
            }
        }
    }
});

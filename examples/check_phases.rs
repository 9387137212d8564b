//! Times the two phases of `ebt check` on one file and prints peak memory:
//! `cargo run --release --example check_phases -- big.skill`.

fn peak_rss() -> String {
    std::fs::read_to_string("/proc/self/status")
        .unwrap_or_default()
        .lines()
        .find(|l| l.starts_with("VmHWM"))
        .unwrap_or("VmHWM: unknown")
        .split_whitespace()
        .skip(1)
        .collect::<Vec<_>>()
        .join(" ")
}

fn main() {
    let Some(path) = std::env::args().nth(1) else {
        eprintln!("usage: check_phases FILE");
        std::process::exit(2);
    };
    let t = std::time::Instant::now();
    let loaded = ebt_lang::load(std::path::Path::new(&path));
    let load = t.elapsed();
    let t = std::time::Instant::now();
    let checked = ebt_lang::check(loaded, &Default::default());
    let check = t.elapsed();
    println!(
        "load (read + parse + AST) {load:?}, check {check:?}, peak {}, {} skills, {} diagnostics",
        peak_rss(),
        checked.program.skills.len(),
        checked.diags.len()
    );
}

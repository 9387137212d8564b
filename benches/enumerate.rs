//! `ebt enumerate` at scale, whole process (what a user waits for): `--count` with
//! the safety summary on 40 optional branches (2^40 sets) setting one shared
//! parameter, 40 different ones, or a mix, and `--limit 100` on a 10,000-instance
//! tree. Medians of 5 runs; run with `cargo bench --bench enumerate`.

use std::process::Command;
use std::time::Instant;

mod branches {
    include!("branches.rs");
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn time(args: &[&str]) -> (f64, String) {
    let mut runs = Vec::new();
    let mut out = String::new();
    for _ in 0..5 {
        let t = Instant::now();
        let o = Command::new(env!("CARGO_BIN_EXE_ebt"))
            .args(args)
            .output()
            .expect("ebt runs");
        runs.push(t.elapsed().as_secs_f64());
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        out = String::from_utf8_lossy(&o.stdout).into_owned();
    }
    (median(runs), out)
}

fn main() {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let forty = dir.join("forty.skill");
    std::fs::write(&forty, branches::optional_branches(40)).unwrap();
    let wide = dir.join("wide.skill");
    std::fs::write(&wide, branches::wide_tree(10_000)).unwrap();
    let (t, out) = time(&["enumerate", forty.to_str().unwrap(), "--count"]);
    println!(
        "40 optional branches, --count and safety summary: median {t:.3} s: {}",
        out.trim()
    );
    for (name, text) in [
        (
            "40 optional branches on 40 different parameters",
            branches::distinct_branches(),
        ),
        (
            "40 optional branches mixing shared and distinct parameters",
            branches::mixed_branches(),
        ),
    ] {
        let f = dir.join("branches.skill");
        std::fs::write(&f, text).unwrap();
        let (t, out) = time(&["enumerate", f.to_str().unwrap(), "--count"]);
        println!(
            "{name}, --count and safety summary: median {t:.3} s: {}",
            out.trim()
        );
    }
    let (t, out) = time(&["enumerate", wide.to_str().unwrap(), "--limit", "100"]);
    println!(
        "10,000 instances, --limit 100: median {t:.3} s: {}",
        out.lines().next().unwrap_or("")
    );
}

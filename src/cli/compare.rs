//! `ebt compare BASE.json OTHER.json...`: two sweeps of the same trials, bin by bin.

use std::path::PathBuf;

use ebt_api::{Comparison, PairedCell};

use super::OutputFormat;
use super::error::{Exit, Outcome};
use super::output::print_json;

#[derive(clap::Args, Debug)]
pub(crate) struct CompareArgs {
    /// Sweep results (`ebt sweep --format json`) in pairs, base then other, each pair
    /// run with the same seed, trials and bins: `a.json b.json`, or `a_s1.json b_s1.json
    /// a_s2.json b_s2.json` for several seeds, reported each and pooled.
    #[arg(required = true, value_name = "SWEEP.json")]
    files: Vec<PathBuf>,
    /// How results are printed on stdout: for people, or one JSON document.
    #[arg(long, value_enum, default_value_t = OutputFormat::Human)]
    pub(crate) format: OutputFormat,
}

pub(crate) fn run(a: &CompareArgs, limit: u64) -> Outcome {
    let comparison = ebt_api::compare(&ebt_api::CompareRequest {
        files: a.files.clone(),
        max_file_bytes: limit,
    })?;
    match a.format {
        OutputFormat::Human => print_human(&comparison),
        OutputFormat::Json => print_json(&comparison, false),
    }
    Ok(Exit::Success)
}

/// A table: per bin, a row per seed and the pooled row.
fn print_human(c: &Comparison) {
    let first = &c.pairs[0];
    let seeds: Vec<String> = c.pairs.iter().map(|p| p.seed.to_string()).collect();
    outln!(
        "{}: {} (base) against {} (other), paired trial by trial; seeds {}",
        c.key,
        first.base_skill,
        first.other_skill,
        seeds.join(", ")
    );
    let head = [
        c.unit.label(&c.key),
        "seed".into(),
        "base".into(),
        "other".into(),
        "other - base (95 % CI)".into(),
        "base only / other only".into(),
        "McNemar p".into(),
        "Fisher p".into(),
    ];
    let mut rows = vec![head];
    for bin in &c.bins {
        let span = format!("{}-{}", c.unit.number(bin.from), c.unit.number(bin.to));
        let per = c.pairs.iter().map(|p| p.seed.to_string()).zip(&bin.seeds);
        let pooled = (c.pairs.len() > 1).then(|| ("pooled".to_string(), &bin.pooled));
        for (i, (seed, cell)) in per.chain(pooled).enumerate() {
            let span = if i == 0 { span.clone() } else { String::new() };
            rows.push(row(span, seed, cell));
        }
    }
    let widths: Vec<usize> = (0..8)
        .map(|k| rows.iter().map(|r| r[k].chars().count()).max().unwrap_or(0))
        .collect();
    for r in &rows {
        let cells: Vec<String> = (r.iter().zip(&widths))
            .map(|(text, &w)| format!("{text:<w$}"))
            .collect();
        outln!("{}", cells.join("  ").trim_end());
    }
    outln!("(an interval of the difference that contains 0: the two are not distinguishable)");
}

fn row(span: String, seed: String, c: &PairedCell) -> [String; 8] {
    let rate = |r: &ebt_api::Rate| {
        format!(
            "{}/{} ({:.0} %, {:.0}-{:.0} %)",
            r.successes,
            c.trials,
            100.0 * r.rate,
            100.0 * r.low,
            100.0 * r.high
        )
    };
    let d = &c.difference;
    let diff = format!(
        "{:+.0} points ({} to {})",
        100.0 * d.estimate,
        points(d.low),
        points(d.high)
    );
    [
        span,
        seed,
        rate(&c.base),
        rate(&c.other),
        diff,
        format!("{} / {}", c.base_only, c.other_only),
        p_value(c.mcnemar_p),
        p_value(c.fisher_p),
    ]
}

/// An interval's end in percentage points: one decimal near 0, where its sign matters.
fn points(x: f64) -> String {
    let p = 100.0 * x;
    if p.abs() < 1.0 {
        format!("{p:+.1}")
    } else {
        format!("{p:+.0}")
    }
}

/// A p-value to two significant digits.
fn p_value(p: f64) -> String {
    if p >= 0.01 {
        format!("{p:.2}")
    } else {
        format!("{p:.1e}")
    }
}

//! `ebt enumerate FILE`: every motion combination the tree can produce, with safety verdicts.

use std::path::PathBuf;

use clap::ValueEnum;

use ebt_api::Safety;

use super::OutputFormat;
use super::error::{Error, Exit, Outcome};
use super::output::{print_diagnostics, print_json};

#[derive(clap::Args, Debug)]
pub(crate) struct EnumerateArgs {
    /// The skill file whose root skill is analysed.
    file: PathBuf,
    /// The root skill, when a file has several candidates.
    #[arg(long, value_name = "NAME")]
    skill: Option<String>,
    /// Take the defaults and the zones' geometry from this world (prunes disjoint zones).
    #[arg(long, value_name = "WORLD")]
    world: Option<PathBuf>,
    /// Count the combinations and judge them all, without listing them.
    #[arg(long)]
    count: bool,
    /// List at most N combinations (they are produced one by one).
    #[arg(long, value_name = "N")]
    limit: Option<u64>,
    /// Say why each pruned combination was pruned.
    #[arg(long)]
    explain: bool,
    /// `unsafe`: exit 1 when a reachable combination is unsafe.
    #[arg(long, value_enum, value_name = "WHAT")]
    deny: Option<Deny>,
    /// How results are printed on stdout: for people, or one JSON document.
    #[arg(long, value_enum, default_value_t = OutputFormat::Human)]
    pub(crate) format: OutputFormat,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum Deny {
    Unsafe,
}

/// A value as JSON writes it (`[0.0,0.0,800.0]`, `0.1`): the human listing quotes the JSON's numbers.
fn json(v: &impl serde::Serialize) -> String {
    serde_json::to_string(v).expect("numbers serialise")
}

pub(crate) fn run(a: &EnumerateArgs, limit: u64) -> Outcome {
    let e = ebt_api::enumerate(&ebt_api::EnumerateRequest {
        file: a.file.clone(),
        skill: a.skill.clone(),
        world: a.world.clone(),
        count: a.count,
        limit: a.limit,
        deny_unsafe: a.deny.is_some(),
        max_file_bytes: limit,
    })?;
    print_diagnostics(&e.warnings.sources, &e.warnings.diags);
    match a.format {
        OutputFormat::Human => print_human(a, &e),
        OutputFormat::Json => print_json(&e.report(a.explain), false),
    }
    if a.deny.is_some() {
        return match e.unsafe_known {
            Some(0) => Ok(Exit::Success),
            Some(_) => Ok(Exit::Failed),
            None => Err(Error::invalid(format!(
                "cannot decide --deny unsafe: {}",
                safety_text(&e.safety)
            ))),
        };
    }
    Ok(Exit::Success)
}

/// The safety summary in words: `all safe`, `3 unsafe (force 2, speed 1)`, or why there is none.
fn safety_text(safety: &Safety) -> String {
    match safety {
        Safety::Summarised(s) if s.unsafe_sets == 0 => "all safe".to_string(),
        Safety::Summarised(s) => format!(
            "{} unsafe ({})",
            s.unsafe_sets,
            s.by_kind
                .iter()
                .map(|(k, n)| format!("{k} {n}"))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        Safety::OverBudget => format!(
            "safety not summarised: more than {} distinct configurations",
            ebt_api::SUMMARY_BUDGET
        ),
        Safety::NotAsked => "safety summary: run with --count".to_string(),
    }
}

/// The count and safety line, each listed combination, what was left unlisted,
/// and (with `--explain`) the pruned pairs.
fn print_human(a: &EnumerateArgs, e: &ebt_api::Enumeration) {
    let total = e.total;
    // Past 2^128 the exact count saturates: say how large instead.
    let shown = if total == u128::MAX {
        format!("about 2^{:.1}", e.count_log2)
    } else {
        total.to_string()
    };
    outln!(
        "{shown} combination{}: {}",
        if total == 1 { "" } else { "s" },
        safety_text(&e.safety)
    );
    for (i, c) in e.listed.iter().enumerate() {
        print_combination(i + 1, c);
    }
    if (e.listed.len() as u128) < total && !a.count {
        outln!(
            "... {} more (raise --limit)",
            total - e.listed.len() as u128
        );
    }
    if a.explain {
        for p in &e.pruned {
            outln!(
                "pruned: {} together with {}: {}",
                json(&p.with),
                json(&p.and),
                p.why
            );
        }
        if e.pruned.is_empty() {
            outln!("pruned: nothing (no two members' conditions contradict each other)");
        }
    }
}

/// Combination number `n`: its members, its merged configuration, its overlaps and its verdict.
fn print_combination(n: usize, c: &ebt_enumerate::Combination) {
    outln!(
        "[{n}] {}",
        if c.active.is_empty() {
            "(nothing in force)".to_string()
        } else {
            c.active.join(" + ")
        }
    );
    let cf = &c.config;
    outln!(
        "    x_g {} m, x_off {} m, k {} N/m, c_F {} N, oscillations {} force + {} torque, v_max {} m/s, a_max {} m/s^2, b {:.1} N s/m, F_max {:.1} N{}",
        json(&cf.x_g),
        json(&cf.x_off),
        json(&cf.k),
        json(&cf.c_f),
        cf.force_oscillations.len(),
        cf.torque_oscillations.len(),
        json(&cf.v_max),
        json(&cf.a_max),
        cf.b,
        cf.f_max,
        if cf.stop { ", stop" } else { "" }
    );
    for o in &c.overlaps {
        outln!(
            "    overlap {}: {} ({})",
            o.parameter,
            o.set_by.join(", "),
            o.rule
        );
    }
    if c.violations.is_empty() {
        outln!("    safe");
    } else {
        for v in &c.violations {
            outln!("    UNSAFE: {}", v.describe());
        }
    }
}

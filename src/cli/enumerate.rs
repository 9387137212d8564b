//! `ebt enumerate FILE`: every motion combination the tree can produce, with safety verdicts.

use std::path::PathBuf;

use clap::ValueEnum;

use ebt_enumerate::{CombinationReport, Count, EnumerationReport, PrunedReport, SafetyReport};

use super::OutputFormat;
use super::error::{Error, Exit, Outcome};
use super::load::{build_exec, checked_root, load_world};
use super::output::print_json;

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

/// Abstract states the safety summary may use before it gives up.
const SUMMARY_BUDGET: usize = 2_000_000;

/// A value as JSON writes it (`[0.0,0.0,800.0]`, `0.1`): the human listing quotes the JSON's numbers.
fn json(v: &impl serde::Serialize) -> String {
    serde_json::to_string(v).expect("numbers serialise")
}

pub(crate) fn run(a: &EnumerateArgs, limit: u64) -> Outcome {
    let (mut checked, root) = checked_root(&a.file, &a.skill, limit)?;
    let world = match &a.world {
        Some(w) => Some(load_world(w, &[], 0, limit, &mut checked)?),
        None => None,
    };
    if let Some(w) = &world
        && w.robot.constants == ebt_world::ConstantRule::Sum
    {
        // The safety verdicts fold contributions with the later one winning; a sum of
        // constant wrenches is another algebra, not analysed yet.
        return Err(Error::invalid(format!(
            "{}: `robot.constants: sum` is not analysed by enumerate (its safety verdicts assume `override`); `run` and `sweep` honour it",
            a.world
                .as_ref()
                .map_or_else(String::new, |p| p.display().to_string())
        )));
    }
    let stand_in = ebt_enumerate::stand_in_world(&checked.program);
    let w = world.as_ref().unwrap_or(&stand_in);
    let mut ex = build_exec(&mut checked, root, w)?;
    let an = ebt_enumerate::analyse(&ex, world.as_ref());
    let total = an.zdd.count(an.all);
    let deltas = ebt_enumerate::deltas(&ex);
    let listing_all = !a.count && a.limit.is_none_or(|l| u128::from(l) >= total);
    let summary = (a.count || a.deny.is_some() || listing_all)
        .then(|| ebt_enumerate::summarise(&an.zdd, an.all, &deltas, &w.robot, SUMMARY_BUDGET))
        .flatten();
    let summary_text = match &summary {
        Some(s) if s.unsafe_sets == 0 => "all safe".to_string(),
        Some(s) => format!(
            "{} unsafe ({})",
            s.unsafe_sets,
            s.by_kind
                .iter()
                .map(|(k, n)| format!("{k} {n}"))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        None if a.count || a.deny.is_some() || listing_all => {
            format!("safety not summarised: more than {SUMMARY_BUDGET} distinct configurations")
        }
        None => "safety summary: run with --count".to_string(),
    };
    let pruned: Vec<PrunedReport> = an
        .pruned
        .iter()
        .map(|p| {
            let names = |v: &[u32]| {
                v.iter()
                    .map(|&n| ex.nodes[n as usize].path.clone())
                    .collect::<Vec<_>>()
            };
            PrunedReport {
                with: names(&p.a),
                and: names(&p.b),
                why: p.why.clone(),
            }
        })
        .collect();
    let mut listed = Vec::new();
    let mut unsafe_listed = 0u128;
    if !a.count {
        let limit = a.limit.map_or(u128::MAX, u128::from);
        let mut sets: Vec<Vec<u32>> = Vec::new();
        if limit > 0 {
            an.zdd.each(an.all, &mut |s| {
                sets.push(s.to_vec());
                (sets.len() as u128) < limit
            });
        }
        for s in &sets {
            let c = ebt_enumerate::describe(&mut ex, w, &deltas, s);
            unsafe_listed += u128::from(!c.violations.is_empty());
            listed.push(c);
        }
    }
    let unsafe_known = summary
        .as_ref()
        .map(|s| s.unsafe_sets)
        .or(listing_all.then_some(unsafe_listed));
    match a.format {
        OutputFormat::Human => {
            // Past 2^128 the exact count saturates: say how large instead.
            let shown = if total == u128::MAX {
                format!("about 2^{:.1}", an.zdd.count_log2(an.all))
            } else {
                total.to_string()
            };
            outln!(
                "{shown} combination{}: {summary_text}",
                if total == 1 { "" } else { "s" }
            );
            for (i, c) in listed.iter().enumerate() {
                outln!(
                    "[{}] {}",
                    i + 1,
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
            if (listed.len() as u128) < total && !a.count {
                outln!("... {} more (raise --limit)", total - listed.len() as u128);
            }
            if a.explain {
                for e in &pruned {
                    outln!(
                        "pruned: {} together with {}: {}",
                        json(&e.with),
                        json(&e.and),
                        e.why
                    );
                }
                if pruned.is_empty() {
                    outln!("pruned: nothing (no two members' conditions contradict each other)");
                }
            }
        }
        OutputFormat::Json => print_json(
            &EnumerationReport {
                count: Count::of(total),
                count_log2: an.zdd.count_log2(an.all),
                combinations: listed.iter().map(CombinationReport::from).collect(),
                safety: summary.as_ref().map(SafetyReport::from),
                pruned: a.explain.then_some(pruned),
            },
            false,
        ),
    }
    if a.deny.is_some() {
        return match unsafe_known {
            Some(0) => Ok(Exit::Success),
            Some(_) => Ok(Exit::Failed),
            None => Err(Error::invalid(format!(
                "cannot decide --deny unsafe: {summary_text}"
            ))),
        };
    }
    Ok(Exit::Success)
}

//! `ebt enumerate`: every motion combination the tree can produce, with safety verdicts.

use std::path::PathBuf;

use ebt_enumerate::{
    Analysis, Combination, CombinationReport, Count, EnumerationReport, PrunedReport, SafetyReport,
    Summary,
};
use ebt_exec::{Executor, NodeId};

use crate::error::{Diagnostics, Error};
use crate::load::{build_exec, checked_root, load_world};

/// Abstract states the safety summary may use before it gives up.
pub const SUMMARY_BUDGET: usize = 2_000_000;

/// What to enumerate.
#[derive(Debug, Clone, Default)]
pub struct EnumerateRequest {
    /// The skill file whose root skill is analysed.
    pub file: PathBuf,
    /// The root skill, when the file has several candidates.
    pub skill: Option<String>,
    /// Take the defaults and the zones' geometry from this world (prunes disjoint zones).
    pub world: Option<PathBuf>,
    /// Count the combinations and judge them all, without listing them.
    pub count: bool,
    /// List at most this many combinations.
    pub limit: Option<u64>,
    /// The caller decides on unsafe combinations (`--deny unsafe`): judge them all.
    pub deny_unsafe: bool,
    /// The largest input file read, in bytes.
    pub max_file_bytes: u64,
}

/// The safety summary over every combination, or why there is none.
#[derive(Debug, Clone)]
pub enum Safety {
    /// Every combination judged.
    Summarised(Summary),
    /// Asked for, but it needed more than [`SUMMARY_BUDGET`] distinct configurations.
    OverBudget,
    /// Not asked for: neither counting, denying, nor listing every combination.
    NotAsked,
}

/// An enumeration's account.
pub struct Enumeration {
    /// How many combinations there are (saturating at `u128::MAX`).
    pub total: u128,
    /// Its base-2 logarithm, exact past the saturation.
    pub count_log2: f64,
    /// The combinations listed, in order (none with `count`).
    pub listed: Vec<Combination>,
    /// The safety summary over all of them.
    pub safety: Safety,
    /// The pairs of members that never run together, and why.
    pub pruned: Vec<PrunedReport>,
    /// How many combinations are unsafe, when that is known (from the summary, or
    /// from a listing of every one).
    pub unsafe_known: Option<u128>,
    /// The input's warnings (the checker's and the world's).
    pub warnings: Diagnostics,
}

impl Enumeration {
    /// The account as `ebt enumerate --format json` prints it; `explain` keeps the
    /// pruned pairs and why.
    pub fn report(&self, explain: bool) -> EnumerationReport {
        EnumerationReport {
            count: Count::of(self.total),
            count_log2: self.count_log2,
            combinations: self.listed.iter().map(CombinationReport::from).collect(),
            safety: match &self.safety {
                Safety::Summarised(s) => Some(SafetyReport::from(s)),
                Safety::OverBudget | Safety::NotAsked => None,
            },
            pruned: explain.then(|| self.pruned.clone()),
        }
    }
}

/// Checks the file, builds its tree (in the world, or in a stand-in world), and
/// enumerates its motion combinations.
pub fn enumerate(request: &EnumerateRequest) -> Result<Enumeration, Error> {
    let limit = request.max_file_bytes;
    let (mut checked, root) = checked_root(&request.file, &request.skill, limit)?;
    let world = match &request.world {
        Some(w) => Some(load_world(w, &[], 0, limit, false, &mut checked)?),
        None => None,
    };
    if let Some(w) = &world
        && w.robot.constants == ebt_world::ConstantRule::Sum
    {
        // The safety verdicts fold contributions with the later one winning; a sum of
        // constant wrenches is another algebra, not analysed yet.
        return Err(Error::refused(format!(
            "{}: `robot.constants: sum` is not analysed by enumerate (its safety verdicts assume `override`); `run` and `sweep` honour it",
            request
                .world
                .as_ref()
                .map_or_else(String::new, |p| p.display().to_string())
        )));
    }
    let stand_in = ebt_enumerate::stand_in_world(&checked.program);
    let w = world.as_ref().unwrap_or(&stand_in);
    let (ex, warnings) = build_exec(&mut checked, root, w)?;
    let an = ebt_enumerate::analyse(&ex, world.as_ref());
    let total = an.zdd.count(an.all);
    let deltas = ebt_enumerate::deltas(&ex);
    let listing_all = !request.count && request.limit.is_none_or(|l| u128::from(l) >= total);
    let safety = if request.count || request.deny_unsafe || listing_all {
        ebt_enumerate::summarise(&an.zdd, an.all, &deltas, &w.robot, SUMMARY_BUDGET)
            .map_or(Safety::OverBudget, Safety::Summarised)
    } else {
        Safety::NotAsked
    };
    let pruned = pruned(&an, &ex);
    let mut listed = Vec::new();
    if !request.count {
        let limit = request.limit.map_or(u128::MAX, u128::from);
        listed = first_sets(&an, limit)
            .iter()
            .map(|s| ebt_enumerate::describe(&ex, w, &deltas, s))
            .collect();
    }
    let unsafe_listed = listed.iter().filter(|c| !c.violations.is_empty()).count() as u128;
    let unsafe_known = match &safety {
        Safety::Summarised(s) => Some(s.unsafe_sets),
        Safety::OverBudget | Safety::NotAsked => listing_all.then_some(unsafe_listed),
    };
    Ok(Enumeration {
        total,
        count_log2: an.zdd.count_log2(an.all),
        listed,
        safety,
        pruned,
        unsafe_known,
        warnings,
    })
}

/// The pruned pairs, their members named by path.
fn pruned(an: &Analysis, ex: &Executor) -> Vec<PrunedReport> {
    let names = |v: &[NodeId]| {
        v.iter()
            .map(|&n| ex.tree().path(n).to_string())
            .collect::<Vec<_>>()
    };
    an.pruned
        .iter()
        .map(|p| PrunedReport {
            with: names(&p.a),
            and: names(&p.b),
            why: p.why.clone(),
        })
        .collect()
}

/// The first `limit` combinations, in the diagram's order.
fn first_sets(an: &Analysis, limit: u128) -> Vec<Vec<NodeId>> {
    let mut sets: Vec<Vec<NodeId>> = Vec::new();
    if limit > 0 {
        an.zdd.each(an.all, &mut |s| {
            sets.push(s.to_vec());
            (sets.len() as u128) < limit
        });
    }
    sets
}

//! A sweep's identity: everything that can change an outcome. Two partial results
//! merge, and a checkpoint resumes, only if every field is alike; the first that
//! differs is named with both values. The files count by their contents alone:
//! the paths they were given by (relative, absolute, from another working
//! directory) are not compared.

use crate::sweep_result::{ShardInfo, SweepResult};

/// A field in which two results differ: its name as a person reads it, then each value.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Difference {
    /// The field, as `was run with FIELD VALUE` reads it.
    pub field: &'static str,
    /// The value in the result named first.
    pub this: String,
    /// The value in the other.
    pub that: String,
}

/// Each field of a shard's sweep, with its value as a person reads it, in the order
/// they are compared. `None` if the result has no shard or no identity.
fn described(r: &SweepResult) -> Option<Vec<(&'static str, String)>> {
    let s: &ShardInfo = r.shard.as_ref()?;
    let id = s.identity.as_ref()?;
    let quoted = |t: &str| format!("`{t}`");
    let bins = (r.keys.iter().zip(&id.bins))
        .map(|(k, edges)| {
            let e: Vec<String> = edges.iter().map(f64::to_string).collect();
            format!("{k}={}", e.join(","))
        })
        .collect::<Vec<_>>();
    let sets = if id.sets.is_empty() {
        "(none)".to_owned()
    } else {
        id.sets.join(" --set ")
    };
    Some(vec![
        ("ebt", id.ebt.clone()),
        ("a shard count of", s.count.to_string()),
        ("root skill", quoted(&id.skill)),
        (
            "skill files (the entry file and every file it uses) of content hash",
            s.file_hash.clone(),
        ),
        ("a world file of content hash", s.world_hash.clone()),
        ("--set", sets),
        ("--vary", r.keys.join(", ")),
        ("--bins", bins.join(" ")),
        ("--trials", r.trials.to_string()),
        ("--seed", r.seed.to_string()),
        (
            "--max-time",
            id.max_time
                .map_or("unset (the world's `robot.max_time`)".into(), |t| {
                    format!("{t} s")
                }),
        ),
        ("--runtime", id.runtime.clone()),
        (
            "early end",
            if id.early_end {
                "on"
            } else {
                "off (--no-early-end)"
            }
            .into(),
        ),
    ])
}

/// Whether a result carries what it takes to compare its sweep with another's.
pub(crate) fn identified(r: &SweepResult) -> bool {
    described(r).is_some()
}

/// The first field in which `this` sweep differs from `that`, if any; results
/// without an identity are refused before they are compared.
pub(crate) fn difference(this: &SweepResult, that: &SweepResult) -> Option<Difference> {
    let (a, b) = (described(this)?, described(that)?);
    a.into_iter()
        .zip(b)
        .find(|(x, y)| x.1 != y.1)
        .map(|((field, this), (_, that))| Difference { field, this, that })
}

//! The enumeration as tools read it (`ebt enumerate --format json`).

use std::collections::BTreeMap;

use serde::Serialize;

use crate::describe::{Combination, MergedConfig, Overlap};
use crate::safety::{Summary, ViolationReport};

/// The whole enumeration: the count, the sets listed, the safety summary, what was pruned.
#[derive(Clone, Debug, Serialize)]
pub struct EnumerationReport {
    /// How many combinations the tree can produce.
    pub count: Count,
    /// log2 of the count, exact past 2^128.
    pub count_log2: f64,
    /// The combinations listed (all, or up to `--limit`; none with `--count`).
    pub combinations: Vec<CombinationReport>,
    /// Unsafe sets by kind over the whole family (null when not summarised).
    pub safety: Option<SafetyReport>,
    /// With `--explain`: the pairs of members whose guards contradict.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pruned: Option<Vec<PrunedReport>>,
}

/// A count: a JSON number while it fits 64 bits, a decimal string beyond.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
#[serde(untagged)]
pub enum Count {
    /// Fits a `u64`.
    Exact(u64),
    /// Too large for a `u64`: its decimal digits.
    Large(String),
}

impl Count {
    /// The count of `n` sets.
    pub fn of(n: u128) -> Count {
        u64::try_from(n).map_or_else(|_| Count::Large(n.to_string()), Count::Exact)
    }
}

/// One listed combination.
#[derive(Clone, Debug, Serialize)]
pub struct CombinationReport {
    /// The members' paths.
    pub active: Vec<String>,
    /// The merged configuration.
    pub config: MergedConfig,
    /// Parameters set by two or more members.
    pub overlaps: Vec<Overlap>,
    /// The set's verdict.
    pub safety: SetSafety,
}

/// One set's verdict.
#[derive(Clone, Debug, Serialize)]
pub struct SetSafety {
    /// No violation.
    pub ok: bool,
    /// The violations.
    pub violations: Vec<ViolationReport>,
}

impl From<&Combination> for CombinationReport {
    fn from(c: &Combination) -> CombinationReport {
        CombinationReport {
            active: c.active.clone(),
            config: c.config.clone(),
            overlaps: c.overlaps.clone(),
            safety: SetSafety {
                ok: c.violations.is_empty(),
                violations: c
                    .violations
                    .iter()
                    .map(super::safety::Violation::report)
                    .collect(),
            },
        }
    }
}

/// Unsafe sets over the whole family.
#[derive(Clone, Debug, Serialize)]
pub struct SafetyReport {
    /// How many sets are unsafe.
    #[serde(rename = "unsafe")]
    pub unsafe_sets: u64,
    /// How many sets have each kind of violation.
    pub by_kind: BTreeMap<String, u64>,
}

impl From<&Summary> for SafetyReport {
    fn from(s: &Summary) -> SafetyReport {
        let clamp = |n: u128| u64::try_from(n).unwrap_or(u64::MAX);
        SafetyReport {
            unsafe_sets: clamp(s.unsafe_sets),
            by_kind: s
                .by_kind
                .iter()
                .map(|(k, n)| ((*k).to_string(), clamp(*n)))
                .collect(),
        }
    }
}

/// Two members that never run together, and why.
#[derive(Clone, Debug, Serialize)]
pub struct PrunedReport {
    /// The first member's paths.
    pub with: Vec<String>,
    /// The second's.
    pub and: Vec<String>,
    /// The contradiction.
    pub why: String,
}

//! What a run reports to tools (`ebt run --format json`).

use std::collections::BTreeMap;

use serde::Serialize;

use crate::run::{Outcome, Report};
use crate::runtime::RuntimeKind;

/// One run, as `ebt run --format json` prints it.
#[derive(Clone, Debug, Serialize)]
pub struct RunSummary {
    /// `success`, `failure` or `timeout`.
    pub outcome: Outcome,
    /// Why, in words.
    pub reason: String,
    /// Simulated seconds.
    pub sim_time: f64,
    /// Ticks of the tree.
    pub ticks: u64,
    /// The end effector's final position (m).
    pub final_position: [f64; 3],
    /// The largest sensed force norm (N).
    pub max_force: f64,
    /// Which node decided a failure, the condition that was false and the values it
    /// compared; what a time-out interrupted; null for a success.
    pub cause: Option<ebt_exec::Cause>,
    /// The referee's measurement, where the world has a goal.
    pub goal: Option<GoalSummary>,
    /// Each contact monitor: when its pair first touched (s), or null.
    pub contacts: BTreeMap<String, Option<f64>>,
    /// The runtime's name.
    pub runtime: &'static str,
    /// The seed of the world's random values.
    pub seed: u64,
}

/// The goal's verdict in a [`RunSummary`].
#[derive(Clone, Debug, Serialize)]
pub struct GoalSummary {
    /// How deep the target went (m).
    pub depth: f64,
    /// How far off the axis (m).
    pub radial: f64,
    /// Whether both are within the goal's bounds.
    pub met: bool,
}

impl RunSummary {
    /// Summarises `report` of a run on `runtime` with world seed `seed`.
    pub fn new(report: &Report, runtime: RuntimeKind, seed: u64) -> RunSummary {
        RunSummary::named(report, runtime.name(), seed)
    }

    /// Summarises `report` of a run on the runtime called `runtime` (`ros2` for a robot).
    pub fn named(report: &Report, runtime: &'static str, seed: u64) -> RunSummary {
        let p = report.final_position;
        // Times are whole ticks or controller steps; nanoseconds drop the float noise
        // (`6.6000000000000005`) without losing a step.
        let time = |t: f64| (t * 1e9).round() / 1e9;
        RunSummary {
            outcome: report.outcome,
            reason: report.explanation(),
            cause: report.cause.clone(),
            sim_time: time(report.sim_time),
            ticks: report.ticks,
            final_position: [p.x, p.y, p.z],
            max_force: report.max_force,
            goal: report.goal.map(|v| GoalSummary {
                depth: v.depth,
                radial: v.radial,
                met: v.met,
            }),
            contacts: report
                .contacts
                .iter()
                .map(|(n, t)| (n.clone(), t.map(time)))
                .collect(),
            runtime,
            seed,
        }
    }
}

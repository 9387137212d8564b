//! How a run ended, and what it reports.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use ebt_exec::Cause;
use ebt_world::Verdict;

/// How a run ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Outcome {
    /// The root succeeded within the time limit and the goal, if any, was met.
    Success,
    /// The root failed, or succeeded without meeting the goal.
    Failure,
    /// The time limit passed first.
    Timeout,
}

impl Outcome {
    /// `success`, `failure` or `timeout`.
    pub fn name(self) -> &'static str {
        match self {
            Outcome::Success => "success",
            Outcome::Failure => "failure",
            Outcome::Timeout => "timeout",
        }
    }
}

/// What a run ended with.
#[derive(Clone, Debug)]
pub struct Report {
    /// How it ended.
    pub outcome: Outcome,
    /// Why, in words: which status the root returned, or the time limit; the same
    /// for every run that ended the same way (sweeps count them).
    pub reason: String,
    /// Simulated seconds.
    pub sim_time: f64,
    /// Ticks of the tree.
    pub ticks: u64,
    /// The end effector's final position (m).
    pub final_position: Vector3<f64>,
    /// The largest sensed force norm over every controller step (N).
    pub max_force: f64,
    /// Where the world has a goal: the referee's verdict at the end.
    pub goal: Option<Verdict>,
    /// Each contact monitor of the world, and when its pair first touched.
    pub contacts: Vec<(String, Option<f64>)>,
    /// Which node decided a failure and why, or what a time-out interrupted; none
    /// for a success.
    pub cause: Option<Cause>,
    /// Since when the run held the fixed point or cycle it was ended early at (the
    /// window's start), if it ended so instead of simulating the rest (see
    /// [`run`](crate::run)).
    pub at_rest_from: Option<f64>,
}

impl Report {
    /// The reason with its cause: the node that decided and the condition that was
    /// false with what it compared, or what a time-out interrupted.
    pub fn explanation(&self) -> String {
        match &self.cause {
            Some(c) if self.outcome == Outcome::Timeout => format!("{}; {c}", self.reason),
            Some(c) if c.condition.as_deref() != Some("goal") => format!("{}: {c}", self.reason),
            _ => self.reason.clone(),
        }
    }
}

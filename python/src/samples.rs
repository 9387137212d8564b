//! A run's trace held in memory, column by column, for numpy: no Python object
//! per sample. The columns are the CSV trace's (docs/traces.md), at full precision.

use std::collections::HashMap;

use ebt_sim::Row;

use crate::worker::StopFlag;

/// The node statuses, in the codes of [`Samples::statuses`].
pub(crate) const STATUS_NAMES: [&str; 5] = ["idle", "running", "success", "failure", "skipped"];

/// One run's rows as columns, and the flag that stops it.
#[derive(Default)]
pub(crate) struct Samples {
    /// Simulated time of each tick (s).
    pub(crate) t: Vec<f64>,
    /// End-effector position, x y z per tick (m).
    pub(crate) position: Vec<f64>,
    /// Orientation as a unit quaternion, w x y z per tick.
    pub(crate) orientation: Vec<f64>,
    /// Velocity, x y z per tick (m/s).
    pub(crate) velocity: Vec<f64>,
    /// Sensed force, x y z per tick (N).
    pub(crate) force: Vec<f64>,
    /// Sensed torque, x y z per tick (N m).
    pub(crate) torque: Vec<f64>,
    /// The end effector's `ForceNorm` as the tree sensed it (N): the measured
    /// force's norm, unless the world's script sets it (the CSV's `force_norm`).
    pub(crate) force_norm: Vec<f64>,
    /// The active contributions of each tick, as an index into `active_names`.
    pub(crate) active: Vec<u32>,
    /// Every distinct `active` value, in order of first appearance.
    pub(crate) active_names: Vec<String>,
    /// Each node's path, in the tree's order.
    pub(crate) nodes: Vec<String>,
    /// Each tick's node statuses, one code per node ([`STATUS_NAMES`]).
    pub(crate) statuses: Vec<u8>,
    /// Where each `active` value is in `active_names`.
    active_index: HashMap<String, u32>,
    /// Set when Python is interrupted.
    stop: StopFlag,
}

impl Samples {
    /// An empty trace for a run `stop` can end.
    pub(crate) fn new(stop: StopFlag) -> Samples {
        Samples {
            stop,
            ..Samples::default()
        }
    }

    /// The ticks recorded.
    pub(crate) fn len(&self) -> usize {
        self.t.len()
    }

    fn record(&mut self, r: &Row<'_>) {
        self.t.push(r.t);
        self.position.extend(r.ee.x.iter());
        let q = r.ee.q.quaternion();
        self.orientation.extend([q.w, q.i, q.j, q.k]);
        self.velocity.extend(r.ee.v.iter());
        self.force.extend(r.force.iter());
        self.torque.extend(r.torque.iter());
        self.force_norm.push(r.force_norm());
        let code = self.active_code(r.active);
        self.active.push(code);
        let tree = r.tree.tree();
        if self.nodes.is_empty() {
            self.nodes = tree.iter().map(|(_, n)| n.path.clone()).collect();
        }
        self.statuses
            .extend(tree.ids().map(|id| status_code(r.tree.last_status(id))));
    }

    /// The code of `active`, a new one the first time it is seen: a tick with the
    /// contributions of the one before allocates nothing.
    fn active_code(&mut self, active: &str) -> u32 {
        if let Some(&code) = self.active_index.get(active) {
            return code;
        }
        let code = self.active_names.len() as u32;
        self.active_index.insert(active.to_owned(), code);
        self.active_names.push(active.to_owned());
        code
    }
}

/// A node's status as a code into [`STATUS_NAMES`].
fn status_code(s: Option<ebt_exec::Status>) -> u8 {
    match s {
        None => 0,
        Some(ebt_exec::Status::Running) => 1,
        Some(ebt_exec::Status::Success) => 2,
        Some(ebt_exec::Status::Failure) => 3,
        Some(ebt_exec::Status::Skipped) => 4,
    }
}

impl ebt_api::RunObserver for Samples {
    fn row(&mut self, row: &Row<'_>) {
        self.record(row);
    }

    fn stop(&self) -> bool {
        self.stop.is_set()
    }
}

/// `values` as little-endian bytes, which numpy reads as `<f8` without a copy per value.
pub(crate) fn f64_bytes(values: &[f64]) -> Vec<u8> {
    values.iter().flat_map(|v| v.to_le_bytes()).collect()
}

/// `values` as little-endian bytes (`<u4`).
pub(crate) fn u32_bytes(values: &[u32]) -> Vec<u8> {
    values.iter().flat_map(|v| v.to_le_bytes()).collect()
}

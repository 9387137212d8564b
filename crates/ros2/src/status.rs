//! The tree's statuses as `diagnostic_msgs/msg/DiagnosticArray`, one status per
//! node in preorder, so `ros2 topic echo /diagnostics` and Foxglove show the tree.

use ebt_exec::Status;
use ebt_sim::Row;

use crate::msgs::{DiagnosticArray, DiagnosticStatus, Header, KeyValue, Time};

/// DiagnosticStatus levels.
const OK: u8 = 0;
const WARN: u8 = 1;
const ERROR: u8 = 2;

/// A failing node is a warning (a fallback may try the next child); the root's failure is an error.
fn level(s: Option<Status>, root: bool) -> u8 {
    match s {
        Some(Status::Failure | Status::Skipped) if root => ERROR,
        Some(Status::Failure) => WARN,
        _ => OK,
    }
}

/// The message for one tick's row, stamped `stamp`.
pub(crate) fn diagnostics(row: &Row<'_>, stamp: f64, frame: &str) -> DiagnosticArray {
    let tree = row.tree.tree();
    let status = tree
        .iter()
        .map(|(i, n)| {
            let s = row.tree.last_status(i);
            let mut values = vec![KeyValue {
                key: "t".into(),
                value: format!("{:.3}", row.t),
            }];
            if i == ebt_exec::NodeId::ROOT {
                values.push(KeyValue {
                    key: "active".into(),
                    value: row.active.into(),
                });
            }
            DiagnosticStatus {
                level: level(s, i == ebt_exec::NodeId::ROOT),
                name: format!("ebt: {}", n.path),
                message: Status::name(s).into(),
                hardware_id: "ebt".into(),
                values,
            }
        })
        .collect();
    DiagnosticArray {
        header: Header {
            stamp: Time::from_secs(stamp),
            frame_id: frame.into(),
        },
        status,
    }
}

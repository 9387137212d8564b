//! The controller's stiffness as the tree wants it: sent through
//! `set_parameters` when it changes, each call answered within a deadline or
//! the run stops (a controller whose `K` is not the MG's `k` would apply
//! another force than eq. 3's).

use std::time::{Duration, Instant};

use nalgebra::Vector3;

use crate::error::Ros2Error;
use crate::link::Link;

/// The stiffness sent, and the call awaiting its answer.
pub(crate) struct Stiffness {
    sent: Option<(Vector3<f64>, Vector3<f64>)>,
    /// The robot's own stiffness: what a hold restores.
    default: (Vector3<f64>, Vector3<f64>),
    /// When the oldest unanswered call went out.
    pending: Option<Instant>,
    deadline: Duration,
}

impl Stiffness {
    pub(crate) fn new(k: Vector3<f64>, kappa: Vector3<f64>, deadline: Duration) -> Stiffness {
        Stiffness {
            sent: None,
            default: (k, kappa),
            pending: None,
            deadline,
        }
    }

    /// Sends `(k, kappa)` if it is not what the controller was last sent. The first
    /// call also sets `hand_frame_control` to false: ebt's wrench is in the base frame.
    pub(crate) fn want(&mut self, link: &Link, k: &Vector3<f64>, kappa: &Vector3<f64>) {
        if self.sent == Some((*k, *kappa)) {
            return;
        }
        link.set_stiffness(k, kappa, self.sent.is_none());
        self.sent = Some((*k, *kappa));
        self.pending.get_or_insert_with(Instant::now);
    }

    /// The answers so far: a refusal, or no answer within the deadline, is an error.
    pub(crate) fn check(&mut self, link: &Link) -> Result<(), Ros2Error> {
        match link.stiffness_answer() {
            Some(Err(reason)) => return Err(Ros2Error::Refused { reason }),
            Some(Ok(())) => self.pending = None,
            None => {}
        }
        match self.pending {
            Some(since) if since.elapsed() > self.deadline => Err(Ros2Error::Unanswered {
                waited: self.deadline,
            }),
            _ => Ok(()),
        }
    }

    /// Sends the robot's own stiffness back (a hold), without waiting for the answer.
    pub(crate) fn restore(&mut self, link: &Link) {
        link.set_stiffness(&self.default.0, &self.default.1, false);
        self.sent = Some(self.default);
    }
}

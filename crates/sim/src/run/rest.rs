//! Ending a run early at a fixed point, as the time-out it would become.

use nalgebra::Vector3;

use super::clock::TIME_SLACK;

/// How long a run must hold still before it may end early (s).
const REST_WINDOW: f64 = 1.0;
/// How far the end effector may drift over that window and still be at rest (m): a
/// margin over how far the solver's soft contacts still move a held part (under 0.1 um
/// over 20 s with Coulomb friction on the piston world's deck; rapier's default
/// friction model crept 10 um/s, `runtime/rapier/mod.rs`).
const REST_DRIFT: f64 = 1e-5;

/// Since when the run has held still: the tick's time, the contributions alive, where
/// the end effector was.
#[derive(Default)]
pub(super) struct Rest {
    since: Option<(f64, String, Vector3<f64>)>,
}

impl Rest {
    /// Takes the tick at `t`: `holds` says nothing can change with time alone (see
    /// [`run`](crate::run)), `alive` is what contributes, `x` the end effector's
    /// position. Returns since when the run has been still if that has lasted the
    /// window and the time limit is still ahead.
    pub(super) fn observe(
        &mut self,
        holds: bool,
        t: f64,
        alive: &str,
        x: &Vector3<f64>,
        max_time: f64,
    ) -> Option<f64> {
        match &self.since {
            Some((since, was, at)) if holds && was == alive && (x - at).norm() < REST_DRIFT => {
                // Still, and staying so: the drift so far, were it to go on at its mean
                // rate until the time limit, would stay under REST_DRIFT. A piston
                // creeping down a chamfer at 1 um/s for 45 s more can still slip in.
                let held = t - since;
                let drift = (x - at).norm();
                let ahead = drift + drift / held.max(TIME_SLACK) * (max_time - t).max(0.0);
                let still = held >= REST_WINDOW - TIME_SLACK && ahead < REST_DRIFT;
                (still && t < max_time - TIME_SLACK).then_some(*since)
            }
            _ if holds => {
                self.since = Some((t, alive.to_owned(), *x));
                None
            }
            _ => {
                self.since = None;
                None
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The ticks of a run at 20 Hz whose end effector is at `z(t)`, until it ends early.
    fn ends_at(z: impl Fn(f64) -> f64, max_time: f64) -> Option<f64> {
        let mut rest = Rest::default();
        (0..(max_time * 20.0) as usize).find_map(|k| {
            let t = k as f64 * 0.05;
            rest.observe(true, t, "push", &Vector3::new(0.0, 0.0, z(t)), max_time)
        })
    }

    #[test]
    fn a_still_run_ends_after_the_window() {
        assert_eq!(ends_at(|_| 0.42, 60.0), Some(0.0));
    }

    #[test]
    fn a_creep_that_would_add_up_before_the_time_limit_is_not_rest() {
        // 1 um/s: 60 um more by the limit. Only in its last 10 s, when it cannot add
        // up to 10 um any more, may the run end there.
        let since = ends_at(|t| 0.42 - 1e-6 * t, 60.0);
        assert!(since.is_none_or(|s| s >= 50.0 - 0.05 - 1e-9), "{since:?}");
        // The same creep with 2 s left ends: it cannot add up to 10 um any more.
        assert!(ends_at(|t| 0.42 - 1e-6 * t, 3.0).is_some());
    }
}

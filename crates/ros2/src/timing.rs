//! How punctually targets went out: each control period's latency from its
//! deadline to the publish's return, and the periods whose publish came late.

use std::time::Duration;

/// Latencies of a run's publishes.
#[derive(Clone, Debug, Default)]
pub struct Timing {
    latencies: Vec<Duration>,
    /// Publishes that went out after their period had ended.
    pub missed: u64,
}

impl Timing {
    pub(crate) fn record(&mut self, latency: Duration, period: Duration) {
        if latency > period {
            self.missed += 1;
        }
        self.latencies.push(latency);
    }

    /// Publishes counted.
    pub fn count(&self) -> usize {
        self.latencies.len()
    }

    /// The latency below which a fraction `q` (0 to 1) of the publishes went out.
    pub fn quantile(&self, q: f64) -> Option<Duration> {
        let mut v = self.latencies.clone();
        v.sort_unstable();
        let last = v.len().checked_sub(1)?;
        Some(v[((last as f64) * q.clamp(0.0, 1.0)).round() as usize])
    }
}

//! How punctually targets went out: each control period's latency from its
//! start to the publish's return, and the periods whose publish came late. A
//! histogram of whole microseconds keeps an hour at 1 kHz in constant memory.

use std::time::Duration;

/// Latencies below this are counted to the microsecond; longer ones in one bin.
const BINS: usize = 100_000;

/// Latencies of a run's publishes.
#[derive(Clone, Debug)]
pub struct Timing {
    /// `counts[i]`: publishes that took `i` us (the last bin: `BINS - 1` us or more).
    counts: Vec<u64>,
    total: u64,
    missed: u64,
}

impl Default for Timing {
    fn default() -> Timing {
        Timing {
            counts: vec![0; BINS],
            total: 0,
            missed: 0,
        }
    }
}

impl Timing {
    pub(crate) fn record(&mut self, latency: Duration, period: Duration) {
        if latency > period {
            self.missed += 1;
        }
        let us = usize::try_from(latency.as_micros()).unwrap_or(usize::MAX);
        self.counts[us.min(BINS - 1)] += 1;
        self.total += 1;
    }

    /// Publishes that went out after their period had ended.
    pub fn late(&self) -> u64 {
        self.missed
    }

    /// Publishes counted.
    pub fn count(&self) -> u64 {
        self.total
    }

    /// The latency (to the microsecond) below which a fraction `q` (0 to 1) of the
    /// publishes went out.
    pub fn quantile(&self, q: f64) -> Option<Duration> {
        let last = self.total.checked_sub(1)?;
        let rank = ((last as f64) * q.clamp(0.0, 1.0)).round() as u64;
        let mut seen = 0;
        for (us, &n) in self.counts.iter().enumerate() {
            seen += n;
            if seen > rank {
                return Some(Duration::from_micros(us as u64));
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_count_whole_microseconds_and_late_publishes() {
        let mut t = Timing::default();
        let period = Duration::from_millis(1);
        for us in 1..=100 {
            t.record(Duration::from_micros(us * 20), period);
        }
        assert_eq!(t.count(), 100);
        assert_eq!(t.late(), 50, "above 1 ms: 1020 to 2000 us");
        assert_eq!(t.quantile(0.5), Some(Duration::from_micros(1020)));
        assert_eq!(t.quantile(1.0), Some(Duration::from_micros(2000)));
        assert_eq!(Timing::default().quantile(0.5), None);
    }
}

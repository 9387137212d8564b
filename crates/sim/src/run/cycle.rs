//! One period's watch for a run repeating itself: since when every tick has done
//! what the tick a period before it did, and every body, sampled once a period, has
//! stayed where it was and is drifting too slowly to get anywhere before the limit.

use ebt_exec::Memory;
use nalgebra::Isometry3;

use super::clock::TIME_SLACK;

/// How long a run must hold a cycle before it may end early (s).
const REST_WINDOW: f64 = 1.0;
/// How far a body may drift, sampled once a period, and still be at rest (m): a
/// margin over how far the solver's soft contacts still move a held part (under
/// 0.1 um over 20 s with Coulomb friction on the piston world's deck; rapier's
/// default friction model crept 10 um/s, `runtime/rapier/mod.rs`). It bounds both
/// the drift over the window and that drift continued at its mean rate to the limit.
pub(super) const REST_DRIFT: f64 = 1e-5;
/// How far a body may turn, sampled once a period, likewise (rad): what a body at
/// the runtimes' rest spin (1e-4 rad/s) turns in 1 s.
const REST_TURN: f64 = 1e-4;
/// How close to a whole number of turns an excitation must make over a period.
const WHOLE_TURNS: f64 = 1e-9;

/// One tick as the run saw it.
pub(super) struct Tick<'a> {
    /// No clock running (`Wait`, `Timeout`, a settle time) and no scripted event to
    /// come: nothing that changes with time alone other than the excitations.
    pub(super) unclocked: bool,
    /// Each excitation in force, in turns a tick (its frequency times the tick's
    /// period): a cycle must take each through a whole number of turns.
    pub(super) turns: &'a [f64],
    /// Every body slower than the runtime's rest speed and spin (`Runtime::at_rest`).
    pub(super) at_rest: bool,
    /// The tick's index and time.
    pub(super) index: u64,
    pub(super) t: f64,
    /// The index and time of the tick at which the time limit passes.
    pub(super) last: u64,
    pub(super) limit: f64,
    /// The tree's memory after the tick.
    pub(super) memory: &'a Memory,
    /// The end effector's pose, then every body's true pose (a fixed order).
    pub(super) poses: &'a [Isometry3<f64>],
}

impl Tick<'_> {
    /// Whether nothing time-dependent tells this tick from the one `period` ticks on.
    fn repeats_every(&self, period: usize) -> bool {
        self.unclocked
            && self.turns.iter().all(|f| {
                let n = f * period as f64;
                (n - n.round()).abs() < WHOLE_TURNS
            })
    }
}

/// A cycle of `period` ticks the run may be holding.
pub(super) struct Cycle {
    period: usize,
    /// The window's first tick, with its time.
    start: Option<(u64, f64)>,
    /// The poses at each point of the cycle, from the window's first period: the
    /// first `filled` entries (the rest is room kept from earlier windows).
    at: Vec<Vec<Isometry3<f64>>>,
    filled: usize,
    /// Ticks in a row whose drift, continued to the limit, stayed within the margins.
    settled: usize,
}

impl Cycle {
    pub(super) fn new(period: usize) -> Cycle {
        Cycle {
            period,
            start: None,
            at: Vec::with_capacity(period),
            filled: 0,
            settled: 0,
        }
    }

    pub(super) fn period(&self) -> usize {
        self.period
    }

    /// Takes a tick, with the memory of the tick a period before it (none before the
    /// run had that many ticks); returns since when the cycle has held, if it has
    /// held for the window and its drift, continued, stays within the margins.
    pub(super) fn observe(&mut self, tick: &Tick<'_>, earlier: Option<&Memory>) -> Option<f64> {
        // A fixed point is a body at rest; a longer cycle moves within its period.
        if !tick.repeats_every(self.period) || (self.period == 1 && !tick.at_rest) {
            self.start = None;
            return None;
        }
        let Some((first, since)) = self.start else {
            self.restart(tick);
            return None;
        };
        let phase = ((tick.index - first) % self.period as u64) as usize;
        if self.filled < self.period {
            // Still in the window's first period: each tick is a point of the cycle.
            self.keep(tick.poses);
            return None;
        }
        let repeats = earlier.is_some_and(|m| tick.memory.same_course(m));
        // How long ago this point of the cycle was first sampled, and how long is left.
        let held = tick.t - (since + phase as f64 * (tick.t - since) / (tick.index - first) as f64);
        let left = (tick.limit - tick.t).max(0.0);
        // The window, and every point of the cycle compared at least once.
        let window = tick.t - since >= REST_WINDOW - TIME_SLACK
            && tick.index - first >= 2 * self.period as u64 - 1;
        match drift(&self.at[phase], tick.poses, held, left) {
            Drift::Settled if repeats => {
                // Every point of the cycle must pass at its latest comparison: a
                // period of settled ticks in a row.
                self.settled += 1;
                (window && self.settled >= self.period).then_some(since)
            }
            // A drift that would add up before the limit: within the window, wait for
            // it to slow; past it, start again, so that a cycle still converging is
            // judged by its latest second.
            Drift::Slow if repeats && !window => {
                self.settled = 0;
                None
            }
            _ => {
                self.restart(tick);
                None
            }
        }
    }

    /// A new window from this tick.
    fn restart(&mut self, tick: &Tick<'_>) {
        self.start = Some((tick.index, tick.t));
        self.filled = 0;
        self.settled = 0;
        self.keep(tick.poses);
    }

    /// Keeps `poses` as the next point of the cycle.
    fn keep(&mut self, poses: &[Isometry3<f64>]) {
        match self.at.get_mut(self.filled) {
            Some(room) => {
                room.clear();
                room.extend_from_slice(poses);
            }
            None => self.at.push(poses.to_vec()),
        }
        self.filled += 1;
    }
}

/// How the bodies moved since a point of the cycle was first sampled.
enum Drift {
    /// Within the margins, and continued at its mean rate for the time left, still.
    Settled,
    /// Within the margins so far, but not if continued to the limit.
    Slow,
    /// Beyond the margins: not this cycle.
    Moved,
}

/// How every pose moved from `was` to `now`, `held` seconds apart with `left` to go.
fn drift(was: &[Isometry3<f64>], now: &[Isometry3<f64>], held: f64, left: f64) -> Drift {
    if was.len() != now.len() {
        return Drift::Moved;
    }
    // A drift `d` over `held` seconds, continued: `d (1 + left / held)`.
    let ahead = 1.0 + left / held.max(TIME_SLACK);
    let mut settled = true;
    for (a, b) in was.iter().zip(now) {
        let moved = (b.translation.vector - a.translation.vector).norm();
        let turned = a.rotation.angle_to(&b.rotation);
        if moved >= REST_DRIFT || turned >= REST_TURN {
            return Drift::Moved;
        }
        settled &= moved * ahead < REST_DRIFT && turned * ahead < REST_TURN;
    }
    if settled { Drift::Settled } else { Drift::Slow }
}

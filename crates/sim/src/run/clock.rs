//! The run's clock: the tree ticks every `steps` controller steps of `dt` seconds.

use ebt_world::Robot;

/// A run's time is a sum of controller steps, compared with its limit with the
/// executor's slack (a nanosecond: far below a step, far above the rounding).
pub(super) use ebt_exec::TIME_SLACK;

/// Controller steps and ticks.
#[derive(Clone, Copy, Debug)]
pub(super) struct Clock {
    /// Controller steps per tick.
    pub(super) steps: u64,
    /// One controller step (s).
    pub(super) dt: f64,
}

impl Clock {
    /// The robot's rates: its controller's step, and a tick every whole number of them.
    pub(super) fn of(robot: &Robot) -> Clock {
        let steps = (robot.controller_rate / robot.tick_rate).round().max(1.0) as u64;
        Clock {
            steps,
            dt: 1.0 / robot.controller_rate,
        }
    }

    /// One tick (s).
    pub(super) fn tick_period(self) -> f64 {
        self.steps as f64 * self.dt
    }

    /// The time at controller step `step`.
    pub(super) fn time(self, step: u64) -> f64 {
        step as f64 * self.dt
    }

    /// The index and time of the tick at which a run at tick `now` reaches
    /// `max_time`, computed as the loop computes its ticks' times.
    pub(super) fn last_tick(self, now: u64, max_time: f64) -> (u64, f64) {
        let (steps, dt) = (self.steps, self.dt);
        let at = |n: u64| (n * steps) as f64 * dt;
        let first = ((max_time - TIME_SLACK) / (steps as f64 * dt))
            .ceil()
            .max(0.0) as u64;
        let mut n = now.max(first);
        while n > now && at(n - 1) >= max_time - TIME_SLACK {
            n -= 1;
        }
        while at(n) < max_time - TIME_SLACK {
            n += 1;
        }
        (n, at(n))
    }
}

//! Targets that never jump: each control period's step of the target pose is
//! bounded by the speed and acceleration limits in force, and slows so that it
//! could stop where it is asked to go.

use nalgebra::{UnitQuaternion, Vector3};

/// Bounds one vector's motion: the last value sent and its rate.
#[derive(Clone, Copy, Debug)]
struct Bounded {
    at: Vector3<f64>,
    rate: Vector3<f64>,
}

impl Bounded {
    /// Moves toward `want` by one period `dt`: at most `speed`, the rate changing by at
    /// most `accel dt`, and no faster than a stop at `accel` over the distance left allows.
    fn toward(&mut self, want: Vector3<f64>, speed: f64, accel: f64, dt: f64) -> Vector3<f64> {
        let gap = want - self.at;
        let d = gap.norm();
        // The speed from which steps slowing by `accel dt` each stop within `d`:
        // v^2 / 2a + v dt / 2 = d (the continuous sqrt(2 a d) would overshoot).
        let h = accel * dt / 2.0;
        let stoppable = (2.0 * accel * d + h * h).sqrt() - h;
        let cap = speed.min(stoppable).min(d / dt);
        let wish = if d > 0.0 { gap * (cap / d) } else { gap };
        let change = wish - self.rate;
        let most = accel * dt;
        let rate = if change.norm() > most {
            self.rate + change * (most / change.norm())
        } else {
            wish
        };
        let rate = if rate.norm() > speed {
            rate * (speed / rate.norm())
        } else {
            rate
        };
        self.rate = rate;
        self.at += rate * dt;
        self.at
    }
}

/// The target pose's limiter, started at the measured pose.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Limiter {
    position: Bounded,
    attitude: UnitQuaternion<f64>,
    spin: Bounded,
}

/// The limits one period obeys: `v_max`, `a_max`, `omega_max`, `alpha_max` in force.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Limits {
    pub(crate) v_max: f64,
    pub(crate) a_max: f64,
    pub(crate) omega_max: f64,
    pub(crate) alpha_max: f64,
}

impl Limiter {
    /// A limiter whose last target is `position`, `attitude`, at rest.
    pub(crate) fn at(position: Vector3<f64>, attitude: UnitQuaternion<f64>) -> Limiter {
        Limiter {
            position: Bounded {
                at: position,
                rate: Vector3::zeros(),
            },
            attitude,
            spin: Bounded {
                at: Vector3::zeros(),
                rate: Vector3::zeros(),
            },
        }
    }

    /// The next target pose toward `(position, attitude)` within `limits` over `dt`.
    pub(crate) fn step(
        &mut self,
        position: Vector3<f64>,
        attitude: UnitQuaternion<f64>,
        limits: &Limits,
        dt: f64,
    ) -> (Vector3<f64>, UnitQuaternion<f64>) {
        let p = self
            .position
            .toward(position, limits.v_max, limits.a_max, dt);
        // The rotation left to make, as a vector from the last target attitude.
        let left = (attitude * self.attitude.inverse()).scaled_axis();
        self.spin.at = Vector3::zeros();
        let turn = self
            .spin
            .toward(left, limits.omega_max, limits.alpha_max, dt);
        self.attitude = UnitQuaternion::from_scaled_axis(turn) * self.attitude;
        (p, self.attitude)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const LIMITS: Limits = Limits {
        v_max: 0.05,
        a_max: 100.0,
        omega_max: 1.5,
        alpha_max: 20.0,
    };

    #[test]
    fn a_jump_becomes_a_ramp_within_the_limits_that_ends_at_the_goal() {
        let dt = 0.01;
        let q = UnitQuaternion::identity();
        let mut l = Limiter::at(Vector3::zeros(), q);
        let goal = Vector3::new(0.2, 0.0, 0.0);
        let (mut last, mut rate) = (Vector3::zeros(), Vector3::zeros());
        for _ in 0..600 {
            let (p, _) = l.step(goal, q, &LIMITS, dt);
            let v: Vector3<f64> = (p - last) / dt;
            assert!(v.norm() <= LIMITS.v_max + 1e-12, "speed {}", v.norm());
            assert!(
                (v - rate).norm() <= LIMITS.a_max * dt + 1e-9,
                "acceleration"
            );
            assert!(p.x <= goal.x + 1e-12, "overshoot {}", p.x);
            (last, rate) = (p, v);
        }
        assert!((last - goal).norm() < 1e-9, "ends at {last}");
    }

    #[test]
    fn a_binding_acceleration_limit_ramps_up_and_brakes_without_overshoot() {
        // a dt = 0.02 m/s, a fifth of v_max: both bounds bind on a 5 cm move.
        let limits = Limits {
            v_max: 0.1,
            a_max: 2.0,
            ..LIMITS
        };
        let dt = 0.01;
        let q = UnitQuaternion::identity();
        let mut l = Limiter::at(Vector3::zeros(), q);
        let goal = Vector3::new(0.05, 0.0, 0.0);
        let (mut last, mut rate, mut fastest) = (Vector3::zeros(), Vector3::zeros(), 0.0_f64);
        for _ in 0..200 {
            let (p, _) = l.step(goal, q, &limits, dt);
            let v: Vector3<f64> = (p - last) / dt;
            assert!(v.norm() <= limits.v_max + 1e-12);
            assert!(
                (v - rate).norm() <= limits.a_max * dt + 1e-9,
                "{}",
                (v - rate).norm()
            );
            assert!(p.x <= goal.x + 1e-12, "overshoot {:.3e} m", p.x - goal.x);
            fastest = fastest.max(v.norm());
            (last, rate) = (p, v);
        }
        assert!((fastest - limits.v_max).abs() < 1e-9, "reached {fastest}");
        assert!((last - goal).norm() < 1e-9, "ends at {last}");
    }

    #[test]
    fn a_turn_is_bounded_by_the_angular_limit() {
        let dt = 0.01;
        let mut l = Limiter::at(Vector3::zeros(), UnitQuaternion::identity());
        let goal = UnitQuaternion::from_euler_angles(0.0, 0.0, 1.0);
        let mut last = UnitQuaternion::identity();
        for _ in 0..300 {
            let (_, q) = l.step(Vector3::zeros(), goal, &LIMITS, dt);
            assert!(q.angle_to(&last) <= LIMITS.omega_max * dt + 1e-12);
            last = q;
        }
        assert!(last.angle_to(&goal) < 1e-9);
    }

    #[test]
    fn a_small_step_within_one_period_passes_unchanged() {
        let mut l = Limiter::at(Vector3::zeros(), UnitQuaternion::identity());
        let want = Vector3::new(0.0004, 0.0, 0.0);
        let (p, _) = l.step(want, UnitQuaternion::identity(), &LIMITS, 0.01);
        assert_eq!(p, want);
    }
}

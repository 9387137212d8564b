//! Property tests: Allen's algebra over any two intervals, and the motion
//! generator's limits over random configurations.

use ebt_lang::allen::{ALL, Allen};
use ebt_motion::{self, Config, EeState, Oscillation};
use ebt_world::Robot;
use nalgebra::{UnitQuaternion, Vector3};
use proptest::prelude::*;

/// Allen's definitions, one predicate each, with exact comparisons.
fn defined(r: Allen, x: (f64, f64), y: (f64, f64)) -> bool {
    let ((x0, x1), (y0, y1)) = (x, y);
    match r {
        Allen::Precedes => x1 < y0,
        Allen::PrecededBy => y1 < x0,
        Allen::Meets => x1 == y0,
        Allen::MetBy => y1 == x0,
        Allen::Overlaps => x0 < y0 && y0 < x1 && x1 < y1,
        Allen::OverlappedBy => y0 < x0 && x0 < y1 && y1 < x1,
        Allen::Starts => x0 == y0 && x1 < y1,
        Allen::StartedBy => x0 == y0 && x1 > y1,
        Allen::During => y0 < x0 && x1 < y1,
        Allen::Contains => x0 < y0 && y1 < x1,
        Allen::Finishes => x1 == y1 && x0 > y0,
        Allen::FinishedBy => x1 == y1 && x0 < y0,
        Allen::Equals => x0 == y0 && x1 == y1,
    }
}

/// Interval endpoints on a coarse grid, so that ties (meets, starts, ...) are common.
fn interval() -> impl Strategy<Value = (f64, f64)> {
    (0i32..20, 1i32..10).prop_map(|(a, len)| (a as f64 * 0.01, (a + len) as f64 * 0.01))
}

proptest! {
    #[test]
    fn exactly_one_relation_holds(x in interval(), y in interval()) {
        let holding: Vec<Allen> = ALL.iter().copied().filter(|&r| defined(r, x, y)).collect();
        prop_assert_eq!(holding.len(), 1, "{:?} {:?}: {:?}", x, y, holding);
        // With a tolerance far below the grid, the decision procedure agrees.
        prop_assert_eq!(Allen::between(x, y, 1e-9), holding[0]);
    }

    #[test]
    fn the_inverse_holds_with_the_arguments_swapped(x in interval(), y in interval(), tol in 0.0f64..0.02) {
        let r = Allen::between(x, y, tol);
        prop_assert_eq!(Allen::between(y, x, tol), r.inverse());
        prop_assert_eq!(r.inverse().inverse(), r);
    }

    #[test]
    fn speed_and_acceleration_stay_within_the_limits(
        k in prop::array::uniform3(0.0f64..5000.0),
        goal in prop::array::uniform3(-0.5f64..0.5),
        amp in 0.0f64..200.0,
        freq in 0.0f64..5.0,
        c in -150.0f64..150.0,
        v_max in 0.05f64..1.0,
        a_max in 1.0f64..200.0,
    ) {
        let robot = Robot::default().impedance();
        let mut cfg = Config::defaults(&robot, Vector3::zeros(), UnitQuaternion::identity());
        cfg.k = Vector3::from(k);
        cfg.x_g = Vector3::from(goal);
        cfg.c_f = Vector3::new(c, -c / 2.0, c / 3.0);
        cfg.force_osc.push(Oscillation { axis: 0, amplitude: amp, frequency: freq, phase: 0.0 });
        cfg.force_osc.push(Oscillation { axis: 1, amplitude: amp, frequency: freq, phase: std::f64::consts::FRAC_PI_2 });
        cfg.v_max = v_max;
        cfg.a_max = a_max;
        let mut s = EeState { x: Vector3::zeros(), v: Vector3::zeros(), q: UnitQuaternion::identity(), w: Vector3::zeros() };
        let dt = 1e-3;
        for n in 0..3000 {
            let before = s.v;
            let cmd = ebt_motion::command(&cfg, &robot, &s, n as f64 * dt);
            ebt_motion::integrate(&mut s, &cmd, &robot, &Vector3::zeros(), &Vector3::zeros(), dt);
            prop_assert!(s.v.norm() <= v_max * (1.0 + 1e-9), "speed {} over {}", s.v.norm(), v_max);
            let accel = (s.v - before).norm() / dt;
            prop_assert!(accel <= a_max * (1.0 + 1e-9), "acceleration {} over {}", accel, a_max);
        }
    }
}

//! The motion generator's configuration as a compliance controller's set-points:
//! eq. 3-5 evaluated at the measured pose, sent as a target pose and a target
//! wrench that the controller's own spring `K (x_t - x)` turns back into `F_c`.
//!
//! With the controller's stiffness set to the MG's `k` (the parameters), a
//! target at `x + s (x_g + x_off - x)` and a wrench `s F_e + F_w` make the
//! controller apply `s (-k (x - x_g - x_off) + F_e) + F_w`, which is eq. 3's
//! saturated `F_c` with `s = min(1, F_max / |F_c|)`: the paper's "module
//! converting the desired wrench into position errors". An axis with `k_i = 0`
//! gets the measured position as its target, so its spring pulls nowhere even
//! before the controller has taken the new stiffness.

use nalgebra::{UnitQuaternion, Vector3};

use ebt_motion::{Config, EeState, Impedance, feedforward};

/// What the controller is sent for one control period.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Target {
    /// `target_frame`'s position (m), in the robot's base frame.
    pub(crate) position: Vector3<f64>,
    /// `target_frame`'s orientation.
    pub(crate) attitude: UnitQuaternion<f64>,
    /// `target_wrench`'s force (N): the saturated feed-forward plus the weight compensation.
    pub(crate) force: Vector3<f64>,
    /// `target_wrench`'s torque (N m).
    pub(crate) torque: Vector3<f64>,
}

impl Target {
    /// Where the robot is, with no wrench: the hold ebt commands when it stops.
    pub(crate) fn hold(ee: &EeState) -> Target {
        Target {
            position: ee.x,
            attitude: ee.q,
            force: Vector3::zeros(),
            torque: Vector3::zeros(),
        }
    }
}

/// `min(1, max / |v|)`: the factor eq. 3 scales a command by.
fn scale(v: &Vector3<f64>, max: f64) -> f64 {
    let n = v.norm();
    if n > max { max / n } else { 1.0 }
}

/// The set-points that make the controller apply eq. 3-5 at the measured `ee`, time `t`.
pub(crate) fn target(cfg: &Config, robot: &Impedance, ee: &EeState, t: f64) -> Target {
    let (_, f_max) = cfg.damping(robot);
    let (_, t_max) = cfg.angular_damping(robot);
    let (f_e, t_e) = feedforward(cfg, t);
    let to_goal = cfg.x_g + cfg.x_off - ee.x;
    let s = scale(&(cfg.k.component_mul(&to_goal) + f_e), f_max);
    let position = Vector3::from_fn(|i, _| {
        if cfg.k[i] > 0.0 {
            ee.x[i] + s * to_goal[i]
        } else {
            ee.x[i]
        }
    });
    // The attitude error as a rotation vector, as `ebt_motion::command` takes it.
    let err = (cfg.q_g * cfg.q_off * ee.q.inverse()).scaled_axis();
    let s_r = scale(&(cfg.kappa.component_mul(&err) + t_e), t_max);
    let turn = Vector3::from_fn(|i, _| {
        if cfg.kappa[i] > 0.0 {
            s_r * err[i]
        } else {
            0.0
        }
    });
    Target {
        position,
        attitude: UnitQuaternion::from_scaled_axis(turn) * ee.q,
        force: f_e * s + cfg.f_w,
        torque: t_e * s_r,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ebt_motion::{Oscillation, command};

    fn robot() -> Impedance {
        Impedance {
            mass: 2.0,
            inertia: 0.05,
            v_max: 0.05,
            a_max: 100.0,
            omega_max: 1.5,
            alpha_max: 20.0,
            stiffness: Vector3::new(1000.0, 1000.0, 1000.0),
            angular_stiffness: Vector3::new(300.0, 300.0, 300.0),
        }
    }

    fn at(x: Vector3<f64>) -> EeState {
        EeState {
            x,
            v: Vector3::zeros(),
            q: UnitQuaternion::from_euler_angles(0.0, 0.1, 0.0),
            w: Vector3::zeros(),
        }
    }

    /// The controller's law `K (x_t - x) + W` at the measured pose gives eq. 3-5's command.
    fn applied(cfg: &Config, target: &Target, ee: &EeState) -> Vector3<f64> {
        cfg.k.component_mul(&(target.position - ee.x)) + target.force
    }

    #[test]
    fn the_controller_applies_the_commanded_force_saturated_or_not() {
        let r = robot();
        let ee = at(Vector3::new(0.01, -0.02, 0.3));
        for (goal, c_z) in [(0.0101, 0.0), (0.2, 0.0), (0.0101, -80.0), (0.5, -80.0)] {
            let mut cfg = Config::defaults(&r, ee.x, ee.q);
            cfg.x_g.x = goal;
            cfg.k.z = 0.0;
            cfg.c_f.z = c_z;
            cfg.force_osc.push(Oscillation {
                axis: 1,
                amplitude: 10.0,
                frequency: 2.0,
                phase: 0.0,
            });
            let t = 0.13;
            let want = command(&cfg, &r, &ee, t).force;
            let got = applied(&cfg, &target(&cfg, &r, &ee, t), &ee);
            assert!(
                (want - got).norm() < 1e-9,
                "goal {goal}, c_z {c_z}: {want} vs {got}"
            );
        }
    }

    #[test]
    fn the_controller_applies_the_commanded_torque() {
        let r = robot();
        let ee = at(Vector3::new(0.0, 0.0, 0.3));
        // A small turn (unsaturated) and a large one (saturated at T_max = I alpha_max / 2).
        for yaw in [0.01, 1.0] {
            let mut cfg = Config::defaults(&r, ee.x, ee.q);
            cfg.q_g = UnitQuaternion::from_euler_angles(0.0, 0.0, yaw) * ee.q;
            cfg.c_t.z = 0.2;
            let want = command(&cfg, &r, &ee, 0.0).torque;
            let t = target(&cfg, &r, &ee, 0.0);
            let spring = cfg
                .kappa
                .component_mul(&(t.attitude * ee.q.inverse()).scaled_axis());
            let got = spring + t.torque;
            assert!((want - got).norm() < 1e-9, "yaw {yaw}: {want} vs {got}");
        }
    }

    #[test]
    fn an_axis_without_stiffness_is_targeted_where_it_is() {
        let r = robot();
        let ee = at(Vector3::new(0.0, 0.0, 0.3));
        let mut cfg = Config::defaults(&r, Vector3::new(0.0, 0.0, 0.1), ee.q);
        cfg.k.z = 0.0;
        let t = target(&cfg, &r, &ee, 0.0);
        assert_eq!(t.position.z, ee.x.z);
    }

    #[test]
    fn the_hold_has_no_wrench() {
        let ee = at(Vector3::new(0.1, 0.2, 0.3));
        let h = Target::hold(&ee);
        assert_eq!(
            (h.position, h.force, h.torque),
            (ee.x, Vector3::zeros(), Vector3::zeros())
        );
    }
}

//! The impedance motion generator, equations (1)-(5) of the paper, translation and rotation.
//!
//! `command` turns the configuration in force and the end effector's state into
//! the wrench the controller applies; a runtime integrates
//! `m dv/dt + b v = F_cmd + F_d` (and its rotational twin) with the damping `b`
//! the command carries, so that the same command drives free space and contact.

use nalgebra::{UnitQuaternion, Vector3};

use ebt_lang::params::MgParam;

use crate::Impedance;

/// A sinusoidal excitation on one axis: `A sin(2 pi f t + phi)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Oscillation {
    /// The axis: 0, 1, 2 for x, y, z.
    pub axis: usize,
    /// Amplitude (N or N m).
    pub amplitude: f64,
    /// Frequency (Hz).
    pub frequency: f64,
    /// Phase (rad).
    pub phase: f64,
}

/// The Table I values in force for one tick: defaults plus the superposed contributions.
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    /// Goal position (m).
    pub x_g: Vector3<f64>,
    /// Goal attitude.
    pub q_g: UnitQuaternion<f64>,
    /// Offset over the goal position (m).
    pub x_off: Vector3<f64>,
    /// Offset over the goal attitude.
    pub q_off: UnitQuaternion<f64>,
    /// Translational stiffness (N/m).
    pub k: Vector3<f64>,
    /// Rotational stiffness (N m/rad).
    pub kappa: Vector3<f64>,
    /// Weight compensation (N).
    pub f_w: Vector3<f64>,
    /// Force excitations of every contribution: they sum.
    pub force_osc: Vec<Oscillation>,
    /// The torque excitation's terms; they sum.
    pub torque_osc: Vec<Oscillation>,
    /// Constant force (N).
    pub c_f: Vector3<f64>,
    /// Constant torque (N m).
    pub c_t: Vector3<f64>,
    /// Speed limit (m/s).
    pub v_max: f64,
    /// Angular speed limit (rad/s).
    pub omega_max: f64,
    /// Acceleration limit (m/s^2).
    pub a_max: f64,
    /// Angular acceleration limit (rad/s^2).
    pub alpha_max: f64,
    /// Stop at the goal: MotionCtrl succeeds once settled.
    pub stop: bool,
}

impl Config {
    /// The defaults: hold `pose`, the robot's stiffnesses and limits, no excitation.
    pub fn defaults(robot: &Impedance, x: Vector3<f64>, q: UnitQuaternion<f64>) -> Config {
        Config {
            x_g: x,
            q_g: q,
            x_off: Vector3::zeros(),
            q_off: UnitQuaternion::identity(),
            k: robot.stiffness,
            kappa: robot.angular_stiffness,
            f_w: Vector3::zeros(),
            force_osc: Vec::with_capacity(8),
            torque_osc: Vec::with_capacity(8),
            c_f: Vector3::zeros(),
            c_t: Vector3::zeros(),
            v_max: robot.v_max,
            omega_max: robot.omega_max,
            a_max: robot.a_max,
            alpha_max: robot.alpha_max,
            stop: false,
        }
    }

    /// Resets to `base` without giving up the excitation lists' capacity (no allocation per tick).
    pub fn reset_to(&mut self, base: &Config) {
        let mut f = std::mem::take(&mut self.force_osc);
        let mut t = std::mem::take(&mut self.torque_osc);
        f.clear();
        t.clear();
        f.extend_from_slice(&base.force_osc);
        t.extend_from_slice(&base.torque_osc);
        *self = Config {
            force_osc: f,
            torque_osc: t,
            ..Config {
                force_osc: Vec::new(),
                torque_osc: Vec::new(),
                ..*base
            }
        };
    }

    /// Sets one scalar of Table I (a component when `axis` is given); later calls win.
    pub fn set(&mut self, param: MgParam, axis: Option<usize>, value: f64) {
        let vec = |v: &mut Vector3<f64>| match axis {
            Some(a) => v[a] = value,
            None => *v = Vector3::repeat(value),
        };
        match param {
            MgParam::GoalPosition => vec(&mut self.x_g),
            MgParam::Offset => vec(&mut self.x_off),
            MgParam::Stiffness => vec(&mut self.k),
            MgParam::AngularStiffness => vec(&mut self.kappa),
            MgParam::WeightCompensation => vec(&mut self.f_w),
            MgParam::ForceConstant => vec(&mut self.c_f),
            MgParam::TorqueConstant => vec(&mut self.c_t),
            MgParam::MaxVelocity => self.v_max = value,
            MgParam::MaxAngularVelocity => self.omega_max = value,
            MgParam::MaxAcceleration => self.a_max = value,
            MgParam::MaxAngularAcceleration => self.alpha_max = value,
            MgParam::Stop => self.stop = value != 0.0,
            // Attitudes and excitations are set whole by their own methods.
            MgParam::GoalAttitude
            | MgParam::AttitudeOffset
            | MgParam::ForceAmplitude
            | MgParam::ForceFrequency
            | MgParam::ForcePhase
            | MgParam::TorqueAmplitude
            | MgParam::TorqueFrequency
            | MgParam::TorquePhase => {}
        }
    }

    /// The derived damping and force limit: `b = m a_max / (2 v_max)`, `F_max = m a_max / 2`.
    pub fn damping(&self, robot: &Impedance) -> (f64, f64) {
        (
            robot.mass * self.a_max / (2.0 * self.v_max),
            robot.mass * self.a_max / 2.0,
        )
    }

    /// The rotational damping and torque limit the angular limits imply: (beta, T_max).
    pub fn angular_damping(&self, robot: &Impedance) -> (f64, f64) {
        (
            robot.inertia * self.alpha_max / (2.0 * self.omega_max),
            robot.inertia * self.alpha_max / 2.0,
        )
    }
}

/// The end effector's state as the runtime reports it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EeState {
    /// Position (m).
    pub x: Vector3<f64>,
    /// Velocity (m/s).
    pub v: Vector3<f64>,
    /// Attitude.
    pub q: UnitQuaternion<f64>,
    /// Angular velocity (rad/s).
    pub w: Vector3<f64>,
}

/// What the controller applies for one step: a wrench, and the damping the runtime integrates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Command {
    /// `F_c` saturated to `F_max`, plus the weight compensation `F_w`.
    pub force: Vector3<f64>,
    /// The commanded torque (N m).
    pub torque: Vector3<f64>,
    /// `b`, applied as `-b v` by the runtime.
    pub damping: f64,
    /// The rotational damping it used (N m s/rad).
    pub angular_damping: f64,
}

fn excitation(osc: &[Oscillation], c: &Vector3<f64>, t: f64) -> Vector3<f64> {
    let mut f = *c;
    for o in osc {
        f[o.axis] += o.amplitude * (std::f64::consts::TAU * o.frequency * t + o.phase).sin();
    }
    f
}

/// `F_e` and its rotational twin at time `t` (eq. 5): every excitation's
/// sinusoid plus the constants, before saturation. What a robot bridge sends
/// as the controller's feed-forward wrench.
pub fn feedforward(cfg: &Config, t: f64) -> (Vector3<f64>, Vector3<f64>) {
    (
        excitation(&cfg.force_osc, &cfg.c_f, t),
        excitation(&cfg.torque_osc, &cfg.c_t, t),
    )
}

fn saturate(f: Vector3<f64>, max: f64) -> Vector3<f64> {
    let n = f.norm();
    if n > max { f * (max / n) } else { f }
}

/// Equations (3)-(5) and their rotational twins, at time `t`.
pub fn command(cfg: &Config, robot: &Impedance, s: &EeState, t: f64) -> Command {
    let (b, f_max) = cfg.damping(robot);
    let (b_rot, t_max) = cfg.angular_damping(robot);
    let goal = cfg.x_g + cfg.x_off;
    let (f_e, t_e) = feedforward(cfg, t);
    let f_c = -cfg.k.component_mul(&(s.x - goal)) + f_e;
    // Attitude error as the rotation vector from the current to the goal attitude.
    let q_goal = cfg.q_g * cfg.q_off;
    let err = (q_goal * s.q.inverse()).scaled_axis();
    let t_c = cfg.kappa.component_mul(&err) + t_e;
    Command {
        force: saturate(f_c, f_max) + cfg.f_w,
        torque: saturate(t_c, t_max),
        damping: b,
        angular_damping: b_rot,
    }
}

/// One step of the dynamics in free space plus a disturbance: semi-implicit Euler with
/// implicit damping, which keeps `|v| <= v_max` and `|dv/dt| <= a_max` exactly when the
/// commanded force is within `F_max`.
pub fn integrate(
    s: &mut EeState,
    cmd: &Command,
    robot: &Impedance,
    f_d: &Vector3<f64>,
    t_d: &Vector3<f64>,
    dt: f64,
) {
    s.v = (s.v + (cmd.force + f_d) * (dt / robot.mass)) / (1.0 + dt * cmd.damping / robot.mass);
    s.x += s.v * dt;
    s.w = (s.w + (cmd.torque + t_d) * (dt / robot.inertia))
        / (1.0 + dt * cmd.angular_damping / robot.inertia);
    s.q = UnitQuaternion::from_scaled_axis(s.w * dt) * s.q;
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The paper's piston insertion (the world's default robot).
    fn robot() -> Impedance {
        Impedance {
            mass: 2.0,
            inertia: 0.05,
            v_max: 0.6,
            a_max: 100.0,
            omega_max: 1.5,
            alpha_max: 20.0,
            stiffness: Vector3::new(1000.0, 1000.0, 1000.0),
            angular_stiffness: Vector3::new(0.5, 0.5, 0.5),
        }
    }

    fn rest() -> EeState {
        EeState {
            x: Vector3::zeros(),
            v: Vector3::zeros(),
            q: UnitQuaternion::identity(),
            w: Vector3::zeros(),
        }
    }

    /// m x'' + b x' + k x = k x_g from rest, over-damped: the closed form.
    fn analytic(m: f64, b: f64, k: f64, xg: f64, t: f64) -> f64 {
        let disc = (b * b - 4.0 * m * k).sqrt();
        let (r1, r2) = ((-b + disc) / (2.0 * m), (-b - disc) / (2.0 * m));
        xg * (1.0 + (r2 * (r1 * t).exp() - r1 * (r2 * t).exp()) / (r1 - r2))
    }

    #[test]
    fn step_response_matches_the_closed_form_while_unsaturated() {
        let r = robot();
        let mut cfg = Config::defaults(&r, Vector3::zeros(), UnitQuaternion::identity());
        cfg.k = Vector3::new(100.0, 400.0, 900.0);
        cfg.x_g = Vector3::new(0.05, -0.02, 0.01);
        let (b, f_max) = cfg.damping(&r);
        assert!(
            cfg.k.component_mul(&cfg.x_g).norm() < f_max,
            "the step must stay unsaturated"
        );
        let dt = 1e-4;
        let mut s = rest();
        let mut worst: f64 = 0.0;
        for n in 1..=20_000 {
            let t = (n - 1) as f64 * dt;
            let cmd = command(&cfg, &r, &s, t);
            integrate(&mut s, &cmd, &r, &Vector3::zeros(), &Vector3::zeros(), dt);
            let t = n as f64 * dt;
            for a in 0..3 {
                let want = analytic(r.mass, b, cfg.k[a], cfg.x_g[a], t);
                worst = worst.max((s.x[a] - want).abs() / cfg.x_g[a].abs());
            }
        }
        assert!(worst < 2e-3, "relative error {worst}");
    }

    #[test]
    fn derived_damping_and_force_limit() {
        let r = robot();
        let cfg = Config::defaults(&r, Vector3::zeros(), UnitQuaternion::identity());
        let (b, f_max) = cfg.damping(&r);
        assert!((f_max - r.mass * r.a_max / 2.0).abs() < 1e-12);
        assert!((b * r.v_max - f_max).abs() < 1e-9, "b v_max = F_max");
    }

    #[test]
    fn attitude_converges_to_the_goal() {
        let r = robot();
        let mut cfg = Config::defaults(&r, Vector3::zeros(), UnitQuaternion::identity());
        cfg.q_g = UnitQuaternion::from_euler_angles(0.0, 0.0, 0.3);
        let mut s = rest();
        for n in 0..20_000 {
            let cmd = command(&cfg, &r, &s, n as f64 * 1e-3);
            integrate(&mut s, &cmd, &r, &Vector3::zeros(), &Vector3::zeros(), 1e-3);
        }
        assert!(s.q.angle_to(&cfg.q_g) < 1e-3, "{}", s.q.angle_to(&cfg.q_g));
    }
}

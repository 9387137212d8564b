//! The robot: the motion generator's limits and gains, the rates and the run's bounds.

use nalgebra::Vector3;

/// The robot and the motion generator's settings.
#[derive(Clone, Debug, PartialEq)]
pub struct Robot {
    /// Apparent end-effector mass m (kg).
    pub mass: f64,
    /// Apparent rotational inertia (kg m^2), the rotational m.
    pub inertia: f64,
    /// Speed limit (m/s).
    pub v_max: f64,
    /// Acceleration limit (m/s^2).
    pub a_max: f64,
    /// Angular speed limit (rad/s).
    pub omega_max: f64,
    /// Angular acceleration limit (rad/s^2).
    pub alpha_max: f64,
    /// Default linear stiffness per axis (N/m).
    pub stiffness: Vector3<f64>,
    /// Default angular stiffness per axis (N m/rad).
    pub angular_stiffness: Vector3<f64>,
    /// Ticks of the tree per second (the paper: 20 Hz).
    pub tick_rate: f64,
    /// Steps of the motion controller per second (a whole multiple of the tick rate).
    pub controller_rate: f64,
    /// The contact runtime's solver substeps per controller step (rapier's
    /// `num_solver_iterations`).
    pub substeps: usize,
    /// Below this speed the end effector has settled...
    pub settle_speed: f64,
    /// ...once it has stayed below it this long (s).
    pub settle_time: f64,
    /// Simulated seconds after which a run times out.
    pub max_time: f64,
    /// Allen endpoints closer than this are equal (m).
    pub tolerance: f64,
    /// How the contributions' constant force and torque combine.
    pub constants: ConstantRule,
    /// The standard deviation (N) of the zero-mean Gaussian noise added to each
    /// axis of the sensed force, drawn anew every tick; 0: an exact sensor.
    pub force_noise: f64,
    /// The seed the noise draws from (the run's seed and the key's name).
    pub noise_seed: u64,
}

/// How the constant components `c_F` and `c_T` of several contributions combine.
/// Everything else a contribution sets overrides in tick order, and oscillation
/// terms always sum.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ConstantRule {
    /// The later contribution's value wins (a retreat's `c_F.z: 0 N` cancels a push).
    #[default]
    Override,
    /// The values sum, as the paper's eq. 5 writes the excitation.
    Sum,
}

impl Robot {
    /// What the motion generator reads of this robot: its mass, inertia,
    /// default stiffnesses and limits.
    pub fn impedance(&self) -> ebt_motion::Impedance {
        ebt_motion::Impedance {
            mass: self.mass,
            inertia: self.inertia,
            v_max: self.v_max,
            a_max: self.a_max,
            omega_max: self.omega_max,
            alpha_max: self.alpha_max,
            stiffness: self.stiffness,
            angular_stiffness: self.angular_stiffness,
        }
    }
}

impl Default for Robot {
    /// Settings of the paper's piston insertion (docs/world.md justifies them).
    fn default() -> Robot {
        Robot {
            mass: 2.0,
            inertia: 0.05,
            v_max: 0.6,
            a_max: 100.0,
            omega_max: 1.5,
            alpha_max: 20.0,
            stiffness: Vector3::new(1000.0, 1000.0, 1000.0),
            angular_stiffness: Vector3::new(0.5, 0.5, 0.5),
            tick_rate: 20.0,
            controller_rate: 1000.0,
            substeps: 4,
            settle_speed: 0.005,
            settle_time: 0.2,
            max_time: 60.0,
            tolerance: 0.001,
            constants: ConstantRule::Override,
            force_noise: 0.0,
            noise_seed: 0,
        }
    }
}

//! The impedance motion generator (paper eq. 1-5): a configuration of Table I's
//! parameters, the wrench it commands in a state, and its integration in free space.
//!
//! | what | items |
//! |---|---|
//! | the robot | [`Impedance`] (mass, inertia, default stiffnesses and limits), which a world's robot produces |
//! | configuration | [`Config`] (k, kappa, x_g, x_off, oscillations, constants, limits), [`Oscillation`] |
//! | the law | [`command`]: state and time → [`Command`] (wrench, damping, saturation); [`feedforward`]: `F_e` alone (a robot bridge's feed-forward wrench) |
//! | free space | [`integrate`]: one step of m dv/dt = F - b v on an [`EeState`] |

mod generator;
mod impedance;

pub use generator::{Command, Config, EeState, Oscillation, command, feedforward, integrate};
pub use impedance::Impedance;

//! `ebt run --runtime ros2`: the same skill driving a robot's Cartesian
//! compliance controller (FZI's `cartesian_controllers`) over ROS 2, in pure
//! Rust over DDS (`ros2-client`): no ROS installation to build, run or test.
//!
//! | what | items |
//! |---|---|
//! | the runtime | [`Ros2::connect`] → a [`Ros2`] (an `ebt_sim::Runtime`) and its [`Bridge`] (lost robot, statuses, [`Timing`]) |
//! | settings | [`Options`], [`PoseSource`], [`Middleware`] |
//! | failures | [`Ros2Error`] |

mod error;
mod feedback;
mod limiter;
mod link;
mod mapping;
mod msgs;
mod options;
mod runtime;
mod status;
mod stiffness;
mod timing;

pub use error::Ros2Error;
pub use options::{Middleware, Options, PoseSource};
pub use runtime::{Bridge, Ros2};
pub use timing::Timing;

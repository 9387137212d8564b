//! Why the robot could not be driven.

use std::fmt;
use std::time::Duration;

/// A failure of the bridge, each with what ebt did about the robot.
#[derive(Debug, Clone, PartialEq)]
pub enum Ros2Error {
    /// A topic or node name ROS 2 does not accept.
    Name {
        /// The name.
        name: String,
        /// ROS 2's objection.
        why: String,
    },
    /// The DDS layer refused an operation.
    Dds {
        /// What was being done.
        what: &'static str,
        /// The middleware's error.
        why: String,
    },
    /// Nothing answered at start: no pose or no wrench within the connect time-out.
    NoRobot {
        /// How long ebt waited.
        waited: Duration,
        /// The topics that stayed silent.
        silent: Vec<String>,
    },
    /// The robot went silent during the run; ebt commanded a hold.
    Lost {
        /// When, in the run's time (s).
        at: f64,
        /// How long nothing had been heard.
        silent_for: Duration,
        /// What went silent.
        what: String,
    },
    /// The caller stopped the wait for the robot (SIGINT, SIGTERM).
    Interrupted,
    /// The controller refused a stiffness (or `hand_frame_control`); ebt commanded a hold.
    Refused {
        /// The controller's reason.
        reason: String,
    },
    /// The controller did not answer a `set_parameters` call in time; ebt commanded a hold.
    Unanswered {
        /// How long ebt waited.
        waited: Duration,
    },
    /// A rate that is not a whole multiple of the world's tick rate, or not positive.
    Rate {
        /// The rate asked for (Hz).
        rate: f64,
        /// The world's tick rate (Hz).
        tick_rate: f64,
    },
}

impl fmt::Display for Ros2Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Ros2Error::Name { name, why } => write!(f, "`{name}` is not a ROS 2 name: {why}"),
            Ros2Error::Dds { what, why } => write!(f, "DDS could not {what}: {why}"),
            Ros2Error::NoRobot { waited, silent } => write!(
                f,
                "no robot answered within {:.1} s: nothing heard on {}",
                waited.as_secs_f64(),
                silent.join(", ")
            ),
            Ros2Error::Lost {
                at,
                silent_for,
                what,
            } => write!(
                f,
                "the robot went silent at {at:.3} s ({what}: nothing for {} ms); \
                 commanded a hold at the last measured pose with zero wrench",
                silent_for.as_millis()
            ),
            Ros2Error::Interrupted => f.write_str("stopped while waiting for the robot"),
            Ros2Error::Refused { reason } => write!(
                f,
                "the controller refused the stiffness: {reason}; commanded a hold"
            ),
            Ros2Error::Unanswered { waited } => write!(
                f,
                "the controller did not answer set_parameters within {:.1} s (is --rmw its \
                 middleware?); commanded a hold",
                waited.as_secs_f64()
            ),
            Ros2Error::Rate { rate, tick_rate } => write!(
                f,
                "--rate {rate} Hz: the control rate is a whole multiple of the world's \
                 tick rate ({tick_rate} Hz)"
            ),
        }
    }
}

impl Ros2Error {
    /// A usage error (a bad rate or name), not the robot's doing.
    pub fn is_usage(&self) -> bool {
        matches!(self, Ros2Error::Rate { .. } | Ros2Error::Name { .. })
    }
}

impl std::error::Error for Ros2Error {}

//! How ebt reaches the robot: the controller's namespace, the DDS domain, the
//! control rate, the frames, the clock and the time-outs.

use std::time::Duration;

/// Where the end effector's pose comes from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PoseSource {
    /// The controller's `current_pose` (geometry_msgs/msg/PoseStamped) in its namespace.
    CurrentPose,
    /// `/tf` (tf2_msgs/msg/TFMessage): the transform from `parent` to `child`, as one
    /// message carries it (a chain of frames is not composed).
    Tf {
        /// The base frame.
        parent: String,
        /// The end effector's frame.
        child: String,
    },
}

/// Which service mapping the controller's ROS 2 middleware uses for parameter calls.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Middleware {
    /// eProsima Fast DDS (`rmw_fastrtps_cpp`, the default of ROS 2 Jazzy).
    #[default]
    FastDds,
    /// Eclipse Cyclone DDS (`rmw_cyclonedds_cpp`).
    CycloneDds,
}

/// The bridge's settings, each with the default a user of FZI's
/// `cartesian_controllers` expects.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// The controller's node: its topics and parameters live under it.
    pub namespace: String,
    /// The DDS domain (`ROS_DOMAIN_ID`).
    pub domain_id: u16,
    /// Target messages per second; a whole multiple of the world's tick rate.
    pub rate: f64,
    /// Pace the run by `/clock` (rosgraph_msgs/msg/Clock) instead of the wall clock.
    pub use_sim_time: bool,
    /// The frame targets are given in (the controller's `robot_base_link`).
    pub frame: String,
    /// Where the pose comes from.
    pub pose: PoseSource,
    /// The middleware the controller runs on (for its parameter service).
    pub middleware: Middleware,
    /// How long the robot's pose and wrench may be silent during a run before ebt holds.
    pub feedback_timeout: Duration,
    /// How long ebt waits at start for the first pose and wrench.
    pub connect_timeout: Duration,
}

impl Default for Options {
    fn default() -> Options {
        Options {
            namespace: "/cartesian_compliance_controller".into(),
            domain_id: 0,
            rate: 100.0,
            use_sim_time: false,
            frame: "base_link".into(),
            pose: PoseSource::CurrentPose,
            middleware: Middleware::FastDds,
            feedback_timeout: Duration::from_millis(100),
            connect_timeout: Duration::from_secs(5),
        }
    }
}

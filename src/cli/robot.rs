//! `ebt run --runtime ros2`'s flags: how the bridge reaches the robot, and the
//! signals that make it hold.

use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Duration;

use ebt_ros2::{Middleware, Options, PoseSource};

/// The bridge's settings (used only with `--runtime ros2`).
#[derive(clap::Args, Debug, Clone)]
pub(crate) struct RobotArgs {
    /// The controller's node, whose topics (`target_frame`, `target_wrench`,
    /// `ft_sensor_wrench`, `current_pose`) and `set_parameters` service ebt uses.
    #[arg(
        long,
        value_name = "NS",
        default_value = "/cartesian_compliance_controller",
        help_heading = "ROS 2 (--runtime ros2)"
    )]
    namespace: String,
    /// The DDS domain, 0 to 232 (default: `ROS_DOMAIN_ID`, else 0).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u16).range(0..=232), help_heading = "ROS 2 (--runtime ros2)")]
    domain_id: Option<u16>,
    /// Target messages per second (`100Hz`, `1kHz`, or a bare number of Hz): a whole
    /// multiple of the world's tick rate.
    #[arg(long, value_name = "RATE", default_value = "100Hz", value_parser = hertz, help_heading = "ROS 2 (--runtime ros2)")]
    rate: f64,
    /// Pace the run by `/clock` (a simulator's time) instead of the wall clock.
    #[arg(long, help_heading = "ROS 2 (--runtime ros2)")]
    use_sim_time: bool,
    /// The frame targets are given in: the controller's `robot_base_link`.
    #[arg(
        long,
        value_name = "FRAME",
        default_value = "base_link",
        help_heading = "ROS 2 (--runtime ros2)"
    )]
    frame: String,
    /// Read the end effector's pose from `/tf` (the transform BASE -> EE as one
    /// message carries it) instead of the controller's `current_pose`.
    #[arg(long, value_name = "BASE:EE", value_parser = frames, help_heading = "ROS 2 (--runtime ros2)")]
    tf: Option<(String, String)>,
    /// The controller's middleware, for its parameter service's wire format.
    #[arg(long, value_enum, default_value_t = Rmw::Fastdds, help_heading = "ROS 2 (--runtime ros2)")]
    rmw: Rmw,
    /// How long the pose and the wrench may be silent before ebt holds and stops.
    #[arg(long, value_name = "TIME", default_value = "100ms", value_parser = timeout, help_heading = "ROS 2 (--runtime ros2)")]
    feedback_timeout: Duration,
    /// How long ebt waits at start for the robot's first pose and wrench.
    #[arg(long, value_name = "TIME", default_value = "5s", value_parser = timeout, help_heading = "ROS 2 (--runtime ros2)")]
    connect_timeout: Duration,
}

/// ROS 2 middlewares.
#[derive(clap::ValueEnum, Clone, Copy, Debug)]
enum Rmw {
    /// `rmw_fastrtps_cpp` (ROS 2 Jazzy's default).
    Fastdds,
    /// `rmw_cyclonedds_cpp`.
    Cyclonedds,
}

impl RobotArgs {
    /// The bridge's settings; the domain from `ROS_DOMAIN_ID` when not given (read
    /// only here, so that a stray value never breaks a simulated run).
    pub(crate) fn options(&self) -> Result<Options, String> {
        let domain_id = match (self.domain_id, std::env::var("ROS_DOMAIN_ID")) {
            (Some(d), _) => d,
            (None, Ok(v)) if !v.trim().is_empty() => match v.trim().parse::<u16>() {
                Ok(d) if d <= 232 => d,
                _ => {
                    return Err(format!(
                        "ROS_DOMAIN_ID={v}: a DDS domain is 0 to 232; or give --domain-id"
                    ));
                }
            },
            _ => 0,
        };
        Ok(self.settings(domain_id))
    }

    fn settings(&self, domain_id: u16) -> Options {
        Options {
            namespace: self.namespace.clone(),
            domain_id,
            rate: self.rate,
            use_sim_time: self.use_sim_time,
            frame: self.frame.clone(),
            pose: match &self.tf {
                Some((parent, child)) => PoseSource::Tf {
                    parent: parent.clone(),
                    child: child.clone(),
                },
                None => PoseSource::CurrentPose,
            },
            middleware: match self.rmw {
                Rmw::Fastdds => Middleware::FastDds,
                Rmw::Cyclonedds => Middleware::CycloneDds,
            },
            feedback_timeout: self.feedback_timeout,
            connect_timeout: self.connect_timeout,
        }
    }

    /// The bridge flags given on a simulated run, where they would do nothing.
    pub(crate) fn given(&self) -> Option<&'static str> {
        let d = Options::default();
        let o = self.settings(0);
        [
            (self.domain_id.is_some(), "--domain-id"),
            (o.namespace != d.namespace, "--namespace"),
            (o.rate != d.rate, "--rate"),
            (o.use_sim_time, "--use-sim-time"),
            (o.frame != d.frame, "--frame"),
            (o.pose != d.pose, "--tf"),
            (o.middleware != d.middleware, "--rmw"),
            (
                o.feedback_timeout != d.feedback_timeout,
                "--feedback-timeout",
            ),
            (o.connect_timeout != d.connect_timeout, "--connect-timeout"),
        ]
        .into_iter()
        .find_map(|(set, flag)| set.then_some(flag))
    }
}

fn hertz(text: &str) -> Result<f64, String> {
    let (f, dim) = ebt_world::parse_quantity(text).map_err(|e| e.to_string())?;
    if dim.is_some_and(|d| d != ebt_lang::units::Dim::FREQUENCY) {
        return Err(format!(
            "`{text}` is not a rate; write `100Hz`, `1kHz` or a number of Hz"
        ));
    }
    if !(f.is_finite() && f > 0.0) {
        return Err(format!("a rate is a positive number of Hz, not {text}"));
    }
    Ok(f)
}

/// A time-out: a time above zero and at most a day.
fn timeout(text: &str) -> Result<Duration, String> {
    let t = super::seconds(text)?;
    match Duration::try_from_secs_f64(t) {
        Ok(d) if t > 0.0 && t <= 86_400.0 => Ok(d),
        _ => Err(format!(
            "a time-out is above 0 and at most a day, not {text}"
        )),
    }
}

fn frames(text: &str) -> Result<(String, String), String> {
    match text.split_once(':') {
        Some((a, b)) if !a.is_empty() && !b.is_empty() => Ok((a.into(), b.into())),
        _ => Err(format!(
            "`{text}`: write the two frames as BASE:EE, e.g. `base_link:tool0`"
        )),
    }
}

/// The signal (SIGINT or SIGTERM) that asked the run to stop, once one has.
#[derive(Clone)]
pub(crate) struct Signals(Arc<AtomicUsize>);

impl Signals {
    /// Listens for SIGINT, SIGTERM and SIGHUP (a closed terminal) from now on: they
    /// stop the run with a hold, not the process.
    pub(crate) fn listen() -> std::io::Result<Signals> {
        let got = Arc::new(AtomicUsize::new(0));
        use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
        for sig in [SIGINT, SIGTERM, SIGHUP] {
            let got = Arc::clone(&got);
            // Safety of the handler: it only stores into an atomic.
            signal_hook::flag::register_usize(sig, got, sig as usize)?;
        }
        Ok(Signals(got))
    }

    /// The signal heard, if any.
    pub(crate) fn heard(&self) -> Option<i32> {
        match self.0.load(Ordering::Relaxed) {
            0 => None,
            s => i32::try_from(s).ok(),
        }
    }
}

/// The signal's name, for the message.
pub(crate) fn signal_name(sig: i32) -> &'static str {
    match sig {
        signal_hook::consts::SIGINT => "SIGINT (Ctrl-C)",
        signal_hook::consts::SIGTERM => "SIGTERM",
        signal_hook::consts::SIGHUP => "SIGHUP",
        _ => "a signal",
    }
}

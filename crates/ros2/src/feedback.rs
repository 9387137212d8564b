//! What the robot last said (its pose, its wrench, its clock), how long it has
//! been silent, and the end effector's state made from it.

use std::time::{Duration, Instant};

use nalgebra::{UnitQuaternion, Vector3};

use ebt_motion::EeState;

use crate::error::Ros2Error;
use crate::options::{Options, PoseSource};

/// A value the robot reported, with its stamp and when it was heard.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Heard<T> {
    pub(crate) value: T,
    pub(crate) stamp: f64,
    pub(crate) at: Instant,
}

/// The latest of each thing the robot says.
#[derive(Clone, Debug, Default)]
pub(crate) struct Feedback {
    pub(crate) pose: Option<Heard<(Vector3<f64>, UnitQuaternion<f64>)>>,
    /// The wrench on the end effector, in the base frame.
    pub(crate) wrench: Option<Heard<(Vector3<f64>, Vector3<f64>)>>,
    pub(crate) clock: Option<Heard<f64>>,
}

impl Feedback {
    /// How long the robot has been silent: the longest of its pose's, its wrench's
    /// and, with sim time, its clock's silences, and which one it is.
    pub(crate) fn silence(&self, sim_time: bool) -> (Duration, &'static str) {
        let age = |at: Option<Instant>| at.map_or(Duration::MAX, |a| a.elapsed());
        let mut worst = (age(self.pose.map(|h| h.at)), "the pose");
        for (a, what) in [
            (age(self.wrench.map(|h| h.at)), "ft_sensor_wrench"),
            (
                if sim_time {
                    age(self.clock.map(|h| h.at))
                } else {
                    Duration::ZERO
                },
                "/clock",
            ),
        ] {
            if a > worst.0 {
                worst = (a, what);
            }
        }
        worst
    }

    /// What stayed silent at start.
    pub(crate) fn no_robot(&self, opts: &Options) -> Ros2Error {
        let ns = opts.namespace.trim_end_matches('/');
        let mut silent = Vec::new();
        if self.pose.is_none() {
            silent.push(match &opts.pose {
                PoseSource::CurrentPose => format!("{ns}/current_pose"),
                PoseSource::Tf { parent, child } => format!("/tf ({parent} -> {child})"),
            });
        }
        if self.wrench.is_none() {
            silent.push(format!("{ns}/ft_sensor_wrench"));
        }
        if opts.use_sim_time && self.clock.is_none() {
            silent.push("/clock".into());
        }
        Ros2Error::NoRobot {
            waited: opts.connect_timeout,
            silent,
        }
    }
}

/// The end effector's state from its poses: the latest, and the velocity from the
/// last two, over their stamps, or over their arrival when the stamps do not advance.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Motion {
    ee: EeState,
    last: Option<Heard<(Vector3<f64>, UnitQuaternion<f64>)>>,
}

impl Motion {
    pub(crate) fn from(fb: &Feedback) -> Motion {
        let (x, q) = fb
            .pose
            .map_or((Vector3::zeros(), UnitQuaternion::identity()), |p| p.value);
        Motion {
            ee: EeState {
                x,
                v: Vector3::zeros(),
                q,
                w: Vector3::zeros(),
            },
            last: fb.pose,
        }
    }

    pub(crate) fn ee(&self) -> EeState {
        self.ee
    }

    /// Takes a new pose, if one came.
    pub(crate) fn absorb(&mut self, fb: &Feedback) {
        let Some(p) = fb.pose else { return };
        let Some(last) = self.last else {
            self.last = Some(p);
            return;
        };
        if p.at == last.at {
            return;
        }
        let by_stamp = p.stamp - last.stamp;
        let dt = if by_stamp > 1e-6 {
            by_stamp
        } else {
            (p.at - last.at).as_secs_f64()
        };
        let (x, q) = p.value;
        if dt > 1e-6 {
            self.ee.v = (x - last.value.0) / dt;
            self.ee.w = (q * last.value.1.inverse()).scaled_axis() / dt;
        }
        self.ee.x = x;
        self.ee.q = q;
        self.last = Some(p);
    }
}

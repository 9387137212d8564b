//! The robot as a runtime: each controller step publishes the set-points of the
//! configuration in force, waits for the period's end on the wall clock (or
//! `/clock`) and returns what the robot last reported. When the robot goes
//! silent, the run stops, or the runtime is dropped, it commands a hold.

use std::cell::RefCell;
use std::rc::Rc;
use std::time::{Duration, Instant};

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

use ebt_motion::{Command, Config, EeState, Impedance};
use ebt_sim::{Row, Runtime, Sensing};
use ebt_world::World;

use crate::error::Ros2Error;
use crate::limiter::{Limiter, Limits};
use crate::link::{Feedback, Link};
use crate::mapping::{self, Target};
use crate::options::Options;
use crate::status::diagnostics;
use crate::timing::Timing;

/// What the run's caller shares with the runtime: the link, and how it went.
struct Shared {
    link: Link,
    opts: Options,
    lost: RefCell<Option<Ros2Error>>,
    /// The controller's last answer to a stiffness call: accepted or not.
    stiffness: RefCell<Option<bool>>,
    timing: RefCell<Timing>,
    /// The run's time zero: the wall clock's instant, and the ROS time stamps count
    /// from (`/clock`'s with sim time, else the system time's).
    zero: (Instant, f64),
}

/// The caller's side of a [`Ros2`] runtime: whether the robot was lost, the
/// statuses to publish, the publishes' timing.
#[derive(Clone)]
pub struct Bridge {
    shared: Rc<Shared>,
}

impl Bridge {
    /// Why the robot stopped answering, once it has: the run should stop.
    pub fn lost(&self) -> Option<Ros2Error> {
        self.shared.lost.borrow().clone()
    }

    /// Publishes a tick's node statuses on `/diagnostics`.
    pub fn publish_status(&self, row: &Row<'_>) {
        let s = &self.shared;
        let stamp = s.zero.1 + row.t;
        s.link.diagnose(diagnostics(row, stamp, &s.opts.frame));
    }

    /// Whether the controller accepted the last stiffness it was sent (none: no answer yet).
    pub fn stiffness_accepted(&self) -> Option<bool> {
        *self.shared.stiffness.borrow()
    }

    /// How punctually the targets went out.
    pub fn timing(&self) -> Timing {
        self.shared.timing.borrow().clone()
    }
}

/// The ROS 2 runtime: drives a Cartesian compliance controller.
pub struct Ros2 {
    shared: Rc<Shared>,
    robot: Impedance,
    default_stiffness: (Vector3<f64>, Vector3<f64>),
    cfg: Option<Config>,
    sent_stiffness: Option<(Vector3<f64>, Vector3<f64>)>,
    limiter: Limiter,
    feedback: Feedback,
    ee: EeState,
    /// The pose before the last, for the velocity: position, attitude, its stamp.
    previous: Option<(Vector3<f64>, UnitQuaternion<f64>, f64)>,
    steps: u64,
    period: Duration,
    held: bool,
}

impl Ros2 {
    /// Joins the domain and waits for the robot's first pose and wrench (and `/clock`
    /// with sim time) within the connect time-out; the world's robot gives the
    /// motion generator's mass, limits and default stiffnesses.
    pub fn connect(world: &World, opts: &Options) -> Result<(Ros2, Bridge), Ros2Error> {
        let tick = world.robot.tick_rate;
        let ratio = opts.rate / tick;
        if !(opts.rate.is_finite() && ratio >= 1.0 && (ratio - ratio.round()).abs() < 1e-9) {
            return Err(Ros2Error::Rate {
                rate: opts.rate,
                tick_rate: tick,
            });
        }
        let link = Link::open(opts)?;
        let mut feedback = Feedback::default();
        let began = Instant::now();
        loop {
            link.poll(&mut feedback);
            let clock_ok = !opts.use_sim_time || feedback.clock.is_some();
            if feedback.pose.is_some() && feedback.wrench.is_some() && clock_ok {
                break;
            }
            if began.elapsed() >= opts.connect_timeout {
                return Err(no_robot(opts, &feedback));
            }
            std::thread::sleep(Duration::from_millis(5));
        }
        let robot = world.robot.impedance();
        let pose = feedback.pose.expect("heard above").value;
        let ee = EeState {
            x: pose.0,
            v: Vector3::zeros(),
            q: pose.1,
            w: Vector3::zeros(),
        };
        let shared = Rc::new(Shared {
            link,
            opts: opts.clone(),
            lost: RefCell::new(None),
            stiffness: RefCell::new(None),
            timing: RefCell::new(Timing::default()),
            zero: (Instant::now(), feedback.clock.unwrap_or_else(epoch_now)),
        });
        let bridge = Bridge {
            shared: Rc::clone(&shared),
        };
        let mut ros2 = Ros2 {
            shared,
            robot,
            default_stiffness: (robot.stiffness, robot.angular_stiffness),
            cfg: None,
            sent_stiffness: None,
            limiter: Limiter::at(ee.x, ee.q),
            feedback,
            ee,
            previous: None,
            steps: 0,
            period: Duration::from_secs_f64(1.0 / opts.rate),
            held: false,
        };
        ros2.absorb();
        Ok((ros2, bridge))
    }

    /// The run's time now: the wall clock's, or `/clock`'s, since the start.
    fn now(&self) -> f64 {
        let s = &self.shared;
        match (s.opts.use_sim_time, self.feedback.clock) {
            (true, Some(c)) => c - s.zero.1,
            _ => s.zero.0.elapsed().as_secs_f64(),
        }
    }

    /// The measured state from the latest feedback; the velocity from the last two poses.
    fn absorb(&mut self) {
        if let Some(p) = self.feedback.pose {
            let (x, q) = p.value;
            if let Some((x0, q0, s0)) = self.previous {
                let dt = p.stamp - s0;
                if dt > 1e-6 {
                    self.ee.v = (x - x0) / dt;
                    self.ee.w = (q * q0.inverse()).scaled_axis() / dt;
                }
            }
            if self.previous.is_none_or(|(_, _, s0)| p.stamp > s0) {
                self.previous = Some((x, q, p.stamp));
            }
            self.ee.x = x;
            self.ee.q = q;
        }
    }

    /// How long the robot has been silent (the older of its pose and its wrench).
    fn silence(&self) -> (Duration, &'static str) {
        let fb = &self.feedback;
        let pose = fb.pose.map_or(Duration::MAX, |h| h.at.elapsed());
        let wrench = fb.wrench.map_or(Duration::MAX, |h| h.at.elapsed());
        if pose >= wrench {
            (pose, "the pose")
        } else {
            (wrench, "ft_sensor_wrench")
        }
    }

    /// Commands the hold: the measured pose, zero wrench, the robot's own stiffness.
    fn hold(&mut self) {
        let target = Target::hold(&self.ee);
        let link = &self.shared.link;
        let _ = link.send(&target, self.stamp(self.now()));
        link.set_stiffness(&self.default_stiffness.0, &self.default_stiffness.1);
        self.limiter.reset(self.ee.x, self.ee.q);
        self.held = true;
    }

    /// The ROS time of the run's time `t`: a period's target is stamped with its start.
    fn stamp(&self, t: f64) -> f64 {
        self.shared.zero.1 + t
    }

    /// The set-points of the configuration in force at the measured state, bounded.
    fn next_target(&mut self, t: f64, dt: f64) -> Target {
        let Some(cfg) = &self.cfg else {
            return Target::hold(&self.ee);
        };
        let want = mapping::target(cfg, &self.robot, &self.ee, t);
        let limits = Limits {
            v_max: cfg.v_max,
            a_max: cfg.a_max,
            omega_max: cfg.omega_max,
            alpha_max: cfg.alpha_max,
        };
        let (position, attitude) = self.limiter.step(want.position, want.attitude, &limits, dt);
        Target {
            position,
            attitude,
            ..want
        }
    }

    /// Polls until the run's time reaches `end`, or the robot has gone silent.
    fn wait_until(&mut self, end: f64) {
        loop {
            self.shared.link.poll(&mut self.feedback);
            self.absorb();
            if let Some(ok) = self.shared.link.stiffness_answer() {
                *self.shared.stiffness.borrow_mut() = Some(ok);
            }
            let (silent, what) = self.silence();
            if silent > self.shared.opts.feedback_timeout {
                let at = self.now();
                self.hold();
                *self.shared.lost.borrow_mut() = Some(Ros2Error::Lost {
                    at,
                    silent_for: silent,
                    what: what.into(),
                });
                return;
            }
            let left = end - self.now();
            if left <= 0.0 {
                return;
            }
            // Sleep in slices short enough to hear the robot; spin the last 150 us.
            let slice = if left > 1.2e-3 { 1e-3 } else { left - 150e-6 };
            if slice > 0.0 {
                std::thread::sleep(Duration::from_secs_f64(slice));
            } else {
                std::thread::yield_now();
            }
        }
    }
}

impl Runtime for Ros2 {
    fn start(&self) -> EeState {
        self.ee
    }

    fn configure(&mut self, cfg: &Config) {
        let stiffness = (cfg.k, cfg.kappa);
        if self.sent_stiffness != Some(stiffness) && !self.held {
            self.shared.link.set_stiffness(&cfg.k, &cfg.kappa);
            self.sent_stiffness = Some(stiffness);
        }
        match &mut self.cfg {
            Some(c) => c.clone_from(cfg),
            None => self.cfg = Some(cfg.clone()),
        }
    }

    fn step(
        &mut self,
        _cmd: &Command,
        _f_d: &Vector3<f64>,
        _t_d: &Vector3<f64>,
        dt: f64,
    ) -> Sensing {
        let t = self.steps as f64 * dt;
        if !self.held {
            let target = self.next_target(t, dt);
            let sent = self.shared.link.send(&target, self.stamp(t));
            let late = Duration::from_secs_f64((self.now() - t).max(0.0));
            self.shared.timing.borrow_mut().record(late, self.period);
            if let Err(e) = sent {
                self.hold();
                *self.shared.lost.borrow_mut() = Some(e);
            }
        }
        self.wait_until(t + dt);
        self.steps += 1;
        let (force, torque) = self
            .feedback
            .wrench
            .map_or_else(Default::default, |h| h.value);
        Sensing::new(self.ee, force, torque)
    }

    fn at_rest(&self) -> bool {
        false
    }

    fn pose_of(&self, _object: usize) -> Option<Isometry3<f64>> {
        Some(Isometry3::from_parts(
            Translation3::from(self.ee.x),
            self.ee.q,
        ))
    }
}

impl Drop for Ros2 {
    /// Whatever ended the run, the robot is left holding where it is, with no wrench.
    fn drop(&mut self) {
        self.shared.link.poll(&mut self.feedback);
        self.absorb();
        for _ in 0..3 {
            self.hold();
            std::thread::sleep(Duration::from_millis(10));
        }
    }
}

/// Seconds since the Unix epoch: ROS's wall-clock time.
fn epoch_now() -> f64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0.0, |d| d.as_secs_f64())
}

fn no_robot(opts: &Options, fb: &Feedback) -> Ros2Error {
    let ns = opts.namespace.trim_end_matches('/');
    let mut silent = Vec::new();
    if fb.pose.is_none() {
        silent.push(match &opts.pose {
            crate::options::PoseSource::CurrentPose => format!("{ns}/current_pose"),
            crate::options::PoseSource::Tf { parent, child } => {
                format!("/tf ({parent} -> {child})")
            }
        });
    }
    if fb.wrench.is_none() {
        silent.push(format!("{ns}/ft_sensor_wrench"));
    }
    if opts.use_sim_time && fb.clock.is_none() {
        silent.push("/clock".into());
    }
    Ros2Error::NoRobot {
        waited: opts.connect_timeout,
        silent,
    }
}

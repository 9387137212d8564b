//! The robot as a runtime: each controller step publishes the set-points of the
//! configuration in force, waits for the period's end on the wall clock (or
//! `/clock`) and returns what the robot last reported. When the robot goes
//! silent or refuses a stiffness, the caller stops, or the runtime is dropped,
//! it commands a hold.

use std::cell::RefCell;
use std::rc::Rc;
use std::time::{Duration, Instant};

use nalgebra::{Isometry3, Translation3, Vector3};

use ebt_motion::{Command, Config, EeState, Impedance};
use ebt_sim::{Row, Runtime, Sensing};
use ebt_world::World;

use crate::error::Ros2Error;
use crate::feedback::{Feedback, Motion};
use crate::limiter::{Limiter, Limits};
use crate::link::Link;
use crate::mapping::{self, Target};
use crate::options::Options;
use crate::status::diagnostics;
use crate::stiffness::Stiffness;
use crate::timing::Timing;

/// What the run's caller shares with the runtime: the link, and how it went.
struct Shared {
    link: Link,
    opts: Options,
    lost: RefCell<Option<Ros2Error>>,
    timing: RefCell<Timing>,
    /// The ROS time stamps count from: `/clock`'s at the first step with sim
    /// time, else the system time's.
    stamp_zero: RefCell<f64>,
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
        let stamp = *s.stamp_zero.borrow() + row.t;
        s.link.diagnose(diagnostics(row, stamp, &s.opts.frame));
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
    cfg: Option<Config>,
    stiffness: Stiffness,
    limiter: Limiter,
    feedback: Feedback,
    motion: Motion,
    /// Each object with a body: its pose in the end effector's frame for what it
    /// carries (`true`), else the world's belief (the robot senses nothing else).
    bodies: Vec<Option<(bool, Isometry3<f64>)>>,
    steps: u64,
    /// The wall-clock instant of the first step: the run's time zero.
    zero: Option<Instant>,
    /// The run's time of the last target sent.
    last_sent: Option<f64>,
    period: Duration,
    held: bool,
}

impl Ros2 {
    /// Joins the domain and waits for the robot's first pose and wrench (and `/clock`
    /// with sim time) within the connect time-out, or until `stop` says so; the
    /// world's robot gives the motion generator's mass, limits and default stiffnesses.
    pub fn connect(
        world: &World,
        opts: &Options,
        stop: &dyn Fn() -> bool,
    ) -> Result<(Ros2, Bridge), Ros2Error> {
        let tick = world.robot.tick_rate;
        let ratio = opts.rate / tick;
        if !(opts.rate.is_finite() && ratio >= 1.0 && (ratio - ratio.round()).abs() < 1e-9) {
            return Err(Ros2Error::Rate {
                rate: opts.rate,
                tick_rate: tick,
            });
        }
        let link = Link::open(opts)?;
        let feedback = first_feedback(&link, opts, stop)?;
        let robot = world.robot.impedance();
        let motion = Motion::from(&feedback);
        let ee = motion.ee();
        let shared = Rc::new(Shared {
            link,
            opts: opts.clone(),
            lost: RefCell::new(None),
            timing: RefCell::new(Timing::default()),
            stamp_zero: RefCell::new(0.0),
        });
        let bridge = Bridge {
            shared: Rc::clone(&shared),
        };
        let ros2 = Ros2 {
            stiffness: Stiffness::new(
                robot.stiffness,
                robot.angular_stiffness,
                opts.connect_timeout,
            ),
            bodies: bodies(world),
            shared,
            robot,
            cfg: None,
            limiter: Limiter::at(ee.x, ee.q),
            feedback,
            motion,
            steps: 0,
            zero: None,
            last_sent: None,
            period: Duration::from_secs_f64(1.0 / opts.rate),
            held: false,
        };
        Ok((ros2, bridge))
    }

    /// The run's time now: the wall clock's, or `/clock`'s, since the first step.
    fn now(&self) -> f64 {
        let s = &self.shared;
        match (s.opts.use_sim_time, self.feedback.clock) {
            (true, Some(c)) => c.value - *s.stamp_zero.borrow(),
            _ => self.zero.map_or(0.0, |z| z.elapsed().as_secs_f64()),
        }
    }

    /// Starts the run's clock at the first step: setup before it is not the run's time.
    fn start_clock(&mut self) {
        if self.zero.is_none() {
            self.zero = Some(Instant::now());
            let zero = match (self.shared.opts.use_sim_time, self.feedback.clock) {
                (true, Some(c)) => c.value,
                _ => epoch_now(),
            };
            *self.shared.stamp_zero.borrow_mut() = zero;
        }
    }

    /// The ROS time now (`/clock`'s with sim time).
    fn stamp_now(&self) -> f64 {
        *self.shared.stamp_zero.borrow() + self.now()
    }

    /// Commands the hold (once): the measured pose, zero wrench, the robot's own stiffness.
    fn hold(&mut self) {
        if self.held {
            return;
        }
        let ee = self.motion.ee();
        let link = &self.shared.link;
        let _ = link.send(&Target::hold(&ee), self.stamp_now());
        self.stiffness.restore(link);
        self.held = true;
    }

    /// Holds, and records why the run must stop (the first reason only).
    fn stop_with(&mut self, why: Ros2Error) {
        self.hold();
        self.shared.lost.borrow_mut().get_or_insert(why);
    }

    /// The set-points of the configuration in force at the measured state, bounded
    /// over `dt` seconds of wall-clock time.
    fn next_target(&mut self, t: f64, dt: f64) -> Target {
        let ee = self.motion.ee();
        let Some(cfg) = &self.cfg else {
            return Target::hold(&ee);
        };
        let want = mapping::target(cfg, &self.robot, &ee, t);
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

    /// Polls until the run's time reaches `end`, or the robot has gone silent or
    /// refused a stiffness.
    fn wait_until(&mut self, end: f64) {
        loop {
            self.shared.link.poll(&mut self.feedback);
            self.motion.absorb(&self.feedback);
            if let Err(e) = self.stiffness.check(&self.shared.link) {
                return self.stop_with(e);
            }
            let (silent, what) = self.feedback.silence(self.shared.opts.use_sim_time);
            if silent > self.shared.opts.feedback_timeout {
                let at = self.now();
                return self.stop_with(Ros2Error::Lost {
                    at,
                    silent_for: silent,
                    what: what.into(),
                });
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

    /// Sends this period's target; a period that starts late moves the target by
    /// no more than the wall-clock time since the last one allows.
    fn publish(&mut self, t: f64, dt: f64) {
        let now = self.now();
        let span = self.last_sent.map_or(dt, |s| (now - s).clamp(0.0, dt));
        let target = self.next_target(t, span);
        let stamp = *self.shared.stamp_zero.borrow() + t;
        let sent = self.shared.link.send(&target, stamp);
        self.last_sent = Some(now);
        let late = Duration::from_secs_f64((self.now() - t).max(0.0));
        self.shared.timing.borrow_mut().record(late, self.period);
        if let Err(e) = sent {
            self.stop_with(e);
        }
    }
}

impl Runtime for Ros2 {
    fn start(&self) -> EeState {
        self.motion.ee()
    }

    fn configure(&mut self, cfg: &Config) {
        if !self.held {
            self.stiffness.want(&self.shared.link, &cfg.k, &cfg.kappa);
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
        self.start_clock();
        let t = self.steps as f64 * dt;
        if !self.held {
            self.publish(t, dt);
        }
        if !self.held {
            self.wait_until(t + dt);
        }
        self.steps += 1;
        let (force, torque) = self
            .feedback
            .wrench
            .map_or_else(Default::default, |h| h.value);
        Sensing::new(self.motion.ee(), force, torque)
    }

    fn at_rest(&self) -> bool {
        false
    }

    fn pose_of(&self, object: usize) -> Option<Isometry3<f64>> {
        let (carried, pose) = (*self.bodies.get(object)?)?;
        let ee = self.motion.ee();
        Some(if carried {
            Isometry3::from_parts(Translation3::from(ee.x), ee.q) * pose
        } else {
            pose
        })
    }
}

impl Drop for Ros2 {
    /// Whatever ended the run, the robot is left holding where it is, with no wrench.
    fn drop(&mut self) {
        self.shared.link.poll(&mut self.feedback);
        self.motion.absorb(&self.feedback);
        self.hold();
        // Best effort twice more: a command topic keeps only the last message.
        let ee = self.motion.ee();
        for _ in 0..2 {
            std::thread::sleep(Duration::from_millis(10));
            let _ = self.shared.link.send(&Target::hold(&ee), self.stamp_now());
        }
    }
}

/// Waits for the first pose and wrench (and `/clock` with sim time) within the
/// connect time-out; `stop` ends the wait early.
fn first_feedback(
    link: &Link,
    opts: &Options,
    stop: &dyn Fn() -> bool,
) -> Result<Feedback, Ros2Error> {
    let mut fb = Feedback::default();
    let began = Instant::now();
    loop {
        link.poll(&mut fb);
        let clock_ok = !opts.use_sim_time || fb.clock.is_some();
        if fb.pose.is_some() && fb.wrench.is_some() && clock_ok {
            return Ok(fb);
        }
        if stop() {
            return Err(Ros2Error::Interrupted);
        }
        if began.elapsed() >= opts.connect_timeout {
            return Err(fb.no_robot(opts));
        }
        std::thread::sleep(Duration::from_millis(5));
    }
}

/// Each object's pose as the robot's side knows it: the believed poses, those the
/// end effector carries in its frame.
fn bodies(world: &World) -> Vec<Option<(bool, Isometry3<f64>)>> {
    let mut poses = Vec::new();
    world.poses(None, &mut poses);
    let ee = world.ee.map_or_else(Isometry3::identity, |e| poses[e]);
    (world.objects.iter().enumerate())
        .map(|(i, o)| {
            let is_ee = Some(i) == world.ee;
            (o.body.is_some() || is_ee).then(|| match world.carried(i) || is_ee {
                true => (true, ee.inverse() * poses[i]),
                false => (false, poses[i]),
            })
        })
        .collect()
}

/// Seconds since the Unix epoch: ROS's wall-clock time.
pub(crate) fn epoch_now() -> f64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0.0, |d| d.as_secs_f64())
}

//! A run: the tree ticked at the tick rate, the superposed configuration driving
//! the motion generator at the controller rate, a runtime moving the end effector.
//!
//! The loop is a state machine every runtime shares: [`Run::setup`], then
//! [`Phase::Tick`] → [`Phase::Sample`] → [`Phase::Judge`] → [`Phase::Step`] → tick
//! again, until the judge gives a [`Phase::Finish`]. A runtime only implements
//! [`Runtime`]; it adds no branch here.

mod clock;
mod cycle;
mod noise;
mod outcome;
mod rest;
mod row;

pub use outcome::{Outcome, Report};
pub use row::Row;

use nalgebra::{Isometry3, Translation3, Vector3};

use crate::runtime::Runtime;
use clock::{Clock, TIME_SLACK};
use cycle::Tick;
use ebt_exec::{Cause, Executor, NodeId, Status, TickInput};
use ebt_lang::sensed::{self, Sensed};
use ebt_motion::{self, Config, EeState, Impedance};
use ebt_world::{ScriptKind, State, Verdict, World};
use rest::Rest;

/// Runs the tree until it succeeds, fails, or `max_time` passes; `trace` sees every tick.
///
/// With `early_end`, a run that has reached a fixed point, or a cycle of up to
/// `MAX_PERIOD` ticks, ends there as the time-out it would become: for `REST_WINDOW`
/// and two periods nothing that changes with time alone but excitations turning a
/// whole number of times a period (no running `Wait` or `Timeout`, no settle clock,
/// no scripted event to come), every tick leaving the tree's memory as the tick a
/// period before did (`Memory::same_course`), and every body, sampled once a period,
/// within `REST_DRIFT` and `REST_TURN` of where it was, also when that drift is
/// continued to the limit; a fixed point also has every body at rest
/// (`Runtime::at_rest`). The tick-to-tick map of the tree and the bodies is then, to
/// within those margins, at a fixed point of its `p`-th power, so every later tick
/// would return what the tick a period before it did; the run ends at a tick at the same point of the cycle as the
/// limit's (docs/cli.md, "Ending at rest").
pub fn run(
    exec: &mut Executor,
    world: &World,
    runtime: &mut dyn Runtime,
    max_time: f64,
    early_end: bool,
    trace: &mut dyn FnMut(&Row),
) -> Report {
    let never = || false;
    match run_until(exec, world, runtime, max_time, early_end, trace, &never) {
        Ok(report) => report,
        Err(Stopped { report }) => *report,
    }
}

/// A run its caller stopped before it ended (Ctrl-C in Python, a robot's stop).
#[derive(Debug)]
pub struct Stopped {
    /// The run as far as it went: the time-out it would be, at the tick it stopped
    /// (boxed: a report is large, and a stop is rare).
    pub report: Box<Report>,
}

/// [`run`], asking `stop` before every tick: when it says yes, the run ends there,
/// as [`Stopped`]. A caller on another thread stops a long run within one tick.
pub fn run_until(
    exec: &mut Executor,
    world: &World,
    runtime: &mut dyn Runtime,
    max_time: f64,
    early_end: bool,
    trace: &mut dyn FnMut(&Row),
    stop: &dyn Fn() -> bool,
) -> Result<Report, Stopped> {
    let mut run = Run::setup(exec, world, runtime, max_time, early_end);
    let mut phase = Phase::Tick;
    loop {
        phase = match phase {
            Phase::Tick if stop() => {
                return Err(Stopped {
                    report: Box::new(run.stopped()),
                });
            }
            Phase::Tick => Phase::Sample(run.tick()),
            Phase::Sample(status) => {
                trace(&run.row());
                Phase::Judge(status)
            }
            Phase::Judge(status) => match run.judge(status) {
                Some(report) => Phase::Finish(Box::new(report)),
                None => Phase::Step,
            },
            Phase::Step => {
                run.step_physics();
                Phase::Tick
            }
            Phase::Finish(report) => return Ok(*report),
        };
    }
}

/// Where a run is in its loop.
enum Phase {
    /// Sense, tick the tree, merge its contributions into the MG's configuration.
    Tick,
    /// Hand the tick's row to the trace, with what the root returned.
    Sample(Status),
    /// Decide from the root's status, the rest detector and the clock whether it ends.
    Judge(Status),
    /// Advance the runtime by one tick's controller steps.
    Step,
    /// It ended (boxed: a report is much larger than the other phases).
    Finish(Box<Report>),
}

/// A sensed value the world's script forces over `[at, until)`, resolved once.
struct ForcedValue {
    at: f64,
    until: f64,
    object: usize,
    what: Sensed,
    value: f64,
}

/// A disturbance wrench the world's script applies over `[at, until)`.
struct Disturbance {
    at: f64,
    until: f64,
    force: Vector3<f64>,
    torque: Vector3<f64>,
}

/// One run's state between phases.
struct Run<'r, 'rt> {
    exec: &'r mut Executor,
    world: &'r World,
    runtime: &'r mut (dyn Runtime + 'rt),
    max_time: f64,
    early_end: bool,
    clock: Clock,
    /// What the motion generator reads of the robot.
    impedance: Impedance,
    forced: Vec<ForcedValue>,
    disturbances: Vec<Disturbance>,
    ee: EeState,
    /// What the tree reads: believed poses, the sensed wrench, forced values.
    state: State,
    /// The configuration with no contribution alive, at the start pose.
    base: Config,
    cfg: Config,
    force: Vector3<f64>,
    torque: Vector3<f64>,
    max_force: f64,
    /// The paths of the contributions in force, joined by `;`.
    paths: String,
    /// Controller steps taken.
    step: u64,
    rest: Rest,
    /// The poses the rest detector compares, filled each tick.
    poses: Vec<Isometry3<f64>>,
    /// The excitations in force, in turns a tick, filled each tick.
    turns: Vec<f64>,
}

impl<'r, 'rt> Run<'r, 'rt> {
    /// The start: the runtime's first state, the belief placed at it, the script resolved.
    fn setup(
        exec: &'r mut Executor,
        world: &'r World,
        runtime: &'r mut (dyn Runtime + 'rt),
        max_time: f64,
        early_end: bool,
    ) -> Self {
        let ee = runtime.start();
        let mut state = State::new(world);
        state.move_ee(world, pose(&ee));
        let impedance = world.robot.impedance();
        let base = Config::defaults(&impedance, ee.x, ee.q);
        let (forced, disturbances) = resolve_script(world);
        Run {
            exec,
            world,
            runtime,
            max_time,
            early_end,
            clock: Clock::of(&world.robot),
            impedance,
            forced,
            disturbances,
            ee,
            state,
            cfg: base.clone(),
            base,
            force: Vector3::zeros(),
            torque: Vector3::zeros(),
            max_force: 0.0,
            paths: String::new(),
            step: 0,
            rest: Rest::default(),
            poses: Vec::new(),
            turns: Vec::new(),
        }
    }

    /// The current tick's time.
    fn now(&self) -> f64 {
        self.clock.time(self.step)
    }

    /// Senses, ticks the tree and merges what is alive into the configuration.
    fn tick(&mut self) -> Status {
        let t = self.now();
        let robot = &self.world.robot;
        let index = self.step / self.clock.steps;
        self.state.force =
            self.force + noise::force_noise(robot.noise_seed, index, robot.force_noise);
        self.state.torque = self.torque;
        self.state.velocity = self.ee.v;
        self.state.forced.clear();
        for f in &self.forced {
            if f.at <= t && t < f.until {
                self.state.forced.push((f.object, f.what, f.value));
            }
        }
        let ctx = TickInput {
            world: self.world,
            state: &self.state,
            ee: &self.ee,
            t,
            tick_period: self.clock.tick_period(),
            settle_speed: robot.settle_speed,
            settle_time: robot.settle_time,
        };
        let status = self.exec.tick(&ctx);
        self.exec.merge(&self.base, &ctx, &mut self.cfg);
        self.exec.active_paths(&mut self.paths);
        self.runtime.configure(&self.cfg);
        status
    }

    /// The tick's row for the trace.
    fn row(&self) -> Row<'_> {
        Row {
            t: self.now(),
            ee: &self.ee,
            force: &self.force,
            torque: &self.torque,
            active: &self.paths,
            tree: self.exec,
            config: &self.cfg,
            world: self.world,
            state: &self.state,
            runtime: &*self.runtime,
        }
    }

    /// The report if the run ends at this tick: the root returned, it came to rest,
    /// or its time is up.
    fn judge(&mut self, status: Status) -> Option<Report> {
        let t = self.now();
        match status {
            Status::Success => return Some(self.succeeded(t)),
            Status::Failure => {
                let cause = self.exec.cause(self.world, &self.state);
                let reason = "the root skill failed".into();
                return Some(self.end(t, Outcome::Failure, reason, self.verdict(), cause));
            }
            Status::Skipped => {
                let cause = self.exec.cause(self.world, &self.state);
                let reason = "the root skill's pre-conditions do not hold".into();
                return Some(self.end(t, Outcome::Failure, reason, self.verdict(), cause));
            }
            Status::Running => {}
        }
        if self.early_end
            && let Some(since) = self.still_since(t)
        {
            return Some(self.ended_at_rest(since));
        }
        (t >= self.max_time - TIME_SLACK).then(|| self.timed_out(t))
    }

    /// The root succeeded: a success if the goal, where there is one, is met.
    fn succeeded(&self, t: f64) -> Report {
        let verdict = self.verdict();
        match (verdict, &self.world.goal) {
            (Some(v), Some(g)) if !v.met => {
                let (depth, radial) = g.bounds();
                let cause = Cause::goal_unmet(
                    self.exec.tree().path(NodeId::ROOT),
                    (v.depth, depth),
                    (v.radial, radial),
                );
                let reason = format!(
                    "the root skill succeeded, but the goal is not met: {v} \
                     (the referee allows {:.2} mm and {:.2} mm)",
                    depth * 1e3,
                    radial * 1e3
                );
                self.end(t, Outcome::Failure, reason, verdict, Some(cause))
            }
            _ => {
                let reason = "the root skill succeeded".into();
                self.end(t, Outcome::Success, reason, verdict, None)
            }
        }
    }

    /// Since when the run has held a fixed point, or a cycle of up to `MAX_PERIOD`
    /// ticks, long enough to end early, if it has.
    fn still_since(&mut self, t: f64) -> Option<f64> {
        // A noisy sensor is a time-dependent input: the map of a period is not the same twice.
        let unclocked = !self.exec.clocked()
            && self.world.script.iter().all(|e| e.until <= t)
            && self.world.robot.force_noise == 0.0;
        let tick_period = self.clock.tick_period();
        self.turns.clear();
        let excitations = self.cfg.force_osc.iter().chain(&self.cfg.torque_osc);
        self.turns
            .extend(excitations.map(|o| o.frequency * tick_period));
        self.poses.clear();
        self.poses.push(pose(&self.ee));
        let bodies = (0..self.world.objects.len()).filter_map(|k| self.runtime.pose_of(k));
        self.poses.extend(bodies);
        let index = self.step / self.clock.steps;
        let (last, limit) = self.clock.last_tick(index, self.max_time);
        let tick = Tick {
            unclocked,
            turns: &self.turns,
            at_rest: self.runtime.at_rest(),
            index,
            t,
            last,
            limit,
            memory: self.exec.memory(),
            poses: &self.poses,
        };
        self.rest.observe(&tick)
    }

    /// The time-out the run at rest since `since` would become, without simulating it.
    fn ended_at_rest(&self, since: f64) -> Report {
        let now = self.step / self.clock.steps;
        let (ticks, at) = self.clock.last_tick(now, self.max_time);
        let mut r = self.timed_out(self.now());
        r.ticks += ticks - now;
        r.sim_time = at;
        r.at_rest_from = Some(since);
        r
    }

    /// The time limit passed at `t`: what it interrupted.
    fn timed_out(&self, t: f64) -> Report {
        let cause = self.exec.interrupted();
        let what = format!("the time limit of {} s passed", self.max_time);
        self.end(t, Outcome::Timeout, what, self.verdict(), cause)
    }

    /// The caller stopped the run at this tick: a time-out at `now`, said so.
    fn stopped(&self) -> Report {
        let cause = self.exec.interrupted();
        let what = format!("stopped by the caller at {:.3} s", self.now());
        self.end(self.now(), Outcome::Timeout, what, self.verdict(), cause)
    }

    /// The referee's verdict on the true poses: read only once the run ends.
    fn verdict(&self) -> Option<Verdict> {
        let world = self.world;
        world.goal.as_ref().map(|g| g.judge(world, &pose(&self.ee)))
    }

    /// The report of a run ending at `t`.
    fn end(
        &self,
        t: f64,
        outcome: Outcome,
        reason: String,
        goal: Option<Verdict>,
        cause: Option<Cause>,
    ) -> Report {
        let touched = self.runtime.touched();
        Report {
            outcome,
            reason,
            sim_time: t,
            ticks: self.exec.tick_count(),
            final_position: self.ee.x,
            max_force: self.max_force,
            goal,
            contacts: (self.world.monitors.iter().enumerate())
                .map(|(k, m)| (m.name.clone(), touched.get(k).copied().flatten()))
                .collect(),
            cause,
            at_rest_from: None,
        }
    }

    /// One tick's controller steps: the MG's command under the scripted disturbance.
    fn step_physics(&mut self) {
        for _ in 0..self.clock.steps {
            let t = self.now();
            let (mut f_d, mut t_d) = (Vector3::zeros(), Vector3::zeros());
            for d in &self.disturbances {
                if d.at <= t && t < d.until {
                    f_d += d.force;
                    t_d += d.torque;
                }
            }
            let cmd = ebt_motion::command(&self.cfg, &self.impedance, &self.ee, t);
            let s = self.runtime.step(&cmd, &f_d, &t_d, self.clock.dt);
            self.ee = s.ee;
            self.force = s.force;
            self.torque = s.torque;
            self.max_force = self.max_force.max(self.force.norm());
            self.step += 1;
        }
        self.state.move_ee(self.world, pose(&self.ee));
    }
}

/// The script's forced values and disturbances, in the script's order.
fn resolve_script(world: &World) -> (Vec<ForcedValue>, Vec<Disturbance>) {
    let (mut forced, mut disturbances) = (Vec::new(), Vec::new());
    for e in &world.script {
        let (at, until) = (e.at, e.until);
        match &e.what {
            ScriptKind::Sensed {
                object,
                property,
                value,
            } => forced.extend(sensed::parse(property).map(|what| ForcedValue {
                at,
                until,
                object: *object,
                what,
                value: *value,
            })),
            ScriptKind::Disturbance { force, torque } => disturbances.push(Disturbance {
                at,
                until,
                force: *force,
                torque: *torque,
            }),
        }
    }
    (forced, disturbances)
}

fn pose(ee: &EeState) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::from(ee.x), ee.q)
}

//! A run: the tree ticked at the tick rate, the superposed configuration driving
//! the motion generator at the controller rate, a runtime moving the end effector.

use nalgebra::{Isometry3, Translation3, Vector3};
use serde::{Deserialize, Serialize};

use crate::runtime::Runtime;
use ebt_exec::{Cause, Executor, Status, TickInput};
use ebt_lang::sensed;
use ebt_motion::{self, Config, EeState};
use ebt_world::{ScriptKind, State, Verdict, World};

/// How a run ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Outcome {
    /// The root succeeded within the time limit and the goal, if any, was met.
    Success,
    /// The root failed, or succeeded without meeting the goal.
    Failure,
    /// The time limit passed first.
    Timeout,
}

impl Outcome {
    /// `success`, `failure` or `timeout`.
    pub fn name(self) -> &'static str {
        match self {
            Outcome::Success => "success",
            Outcome::Failure => "failure",
            Outcome::Timeout => "timeout",
        }
    }
}

/// What a run ended with.
#[derive(Clone, Debug)]
pub struct Report {
    /// How it ended.
    pub outcome: Outcome,
    /// Why, in words: which status the root returned, or the time limit; the same
    /// for every run that ended the same way (sweeps count them).
    pub reason: String,
    /// Simulated seconds.
    pub sim_time: f64,
    /// Ticks of the tree.
    pub ticks: u64,
    /// The end effector's final position (m).
    pub final_position: Vector3<f64>,
    /// The largest sensed force norm over every controller step (N).
    pub max_force: f64,
    /// Where the world has a goal: the referee's verdict at the end.
    pub goal: Option<Verdict>,
    /// Each contact monitor of the world, and when its pair first touched.
    pub contacts: Vec<(String, Option<f64>)>,
    /// Which node decided a failure and why, or what a time-out interrupted; none
    /// for a success.
    pub cause: Option<Cause>,
    /// When the run came to the fixed point it then held until its time-out, if it
    /// ended early there instead of simulating the rest (see [`run`]).
    pub at_rest_from: Option<f64>,
}

impl Report {
    /// The reason with its cause: the node that decided and the condition that was
    /// false with what it compared, or what a time-out interrupted.
    pub fn explanation(&self) -> String {
        match &self.cause {
            Some(c) if self.outcome == Outcome::Timeout => format!("{}; {c}", self.reason),
            Some(c) if c.condition.as_deref() != Some("goal") => format!("{}: {c}", self.reason),
            _ => self.reason.clone(),
        }
    }
}

/// How long a run must hold still before it may end early (s).
const REST_WINDOW: f64 = 1.0;
/// How far the end effector may drift over that window and still be at rest (m): a
/// margin over how far the solver's soft contacts still move a held part (under 0.1 um
/// over 20 s with Coulomb friction on the piston world's deck; rapier's default
/// friction model crept 10 um/s, `rapier.rs`).
const REST_DRIFT: f64 = 1e-5;

/// One row of the trace: the state at a tick, and the contributions in force after it.
pub struct Row<'a> {
    /// Simulated time (s).
    pub t: f64,
    /// The end effector's state.
    pub ee: &'a EeState,
    /// The sensed force on it (N).
    pub force: &'a Vector3<f64>,
    /// The sensed torque on it (N m).
    pub torque: &'a Vector3<f64>,
    /// The paths of the contributions in force, joined by `;`.
    pub active: &'a str,
    /// The tree after the tick: each node's path and what it returned
    /// ([`Executor::last_status`]).
    pub tree: &'a Executor,
    /// The motion generator's configuration in force after the tick.
    pub config: &'a Config,
    /// The world the run is in.
    pub world: &'a World,
    /// The believed poses and sensed values the tick read.
    pub state: &'a State,
    /// The runtime, for the true poses of the bodies ([`Runtime::pose_of`]).
    pub runtime: &'a dyn Runtime,
}

/// Runs the tree until it succeeds, fails, or `max_time` passes; `trace` sees every tick.
///
/// With `early_end`, a run that has reached a fixed point ends there as the time-out
/// it would become: for `REST_WINDOW` every body at rest (`Runtime::at_rest`), the
/// end effector within `REST_DRIFT` of where it was, the same contributions alive,
/// and nothing that changes with time alone (no excitation, no running `Wait` or
/// `Timeout`, no settle clock, no scripted event to come). Its inputs then stay as
/// they are, so every later tick would return what this one did.
pub fn run(
    exec: &mut Executor,
    world: &World,
    runtime: &mut dyn Runtime,
    max_time: f64,
    early_end: bool,
    trace: &mut dyn FnMut(&Row),
) -> Report {
    let robot = &world.robot;
    let steps = (robot.controller_rate / robot.tick_rate).round().max(1.0) as u64;
    let dt = 1.0 / robot.controller_rate;
    let tick_period = steps as f64 * dt;
    let mut ee = runtime.start();
    let mut state = State::new(world);
    state.move_ee(world, pose(&ee));
    let base = Config::defaults(&robot.impedance(), ee.x, ee.q);
    let mut cfg = base.clone();
    let (mut force, mut torque) = (Vector3::zeros(), Vector3::zeros());
    let mut max_force: f64 = 0.0;
    let mut paths = String::new();
    let mut step: u64 = 0;
    // Since when the run has held still: the tick's time, what was alive, where the EE was.
    let mut still: Option<(f64, String, Vector3<f64>)> = None;
    loop {
        let t = step as f64 * dt;
        state.force = force;
        state.torque = torque;
        state.velocity = ee.v;
        state.forced.clear();
        for e in &world.script {
            if let ScriptKind::Sensed {
                object,
                property,
                value,
            } = &e.what
                && e.at <= t
                && t < e.until
                && let Some(what) = sensed::parse(property)
            {
                state.forced.push((*object, what, *value));
            }
        }
        let ctx = TickInput {
            world,
            state: &state,
            ee: &ee,
            t,
            tick_period,
            settle_speed: robot.settle_speed,
            settle_time: robot.settle_time,
        };
        let status = exec.tick(&ctx);
        exec.merge(&base, &ctx, &mut cfg);
        exec.active_paths(&mut paths);
        trace(&Row {
            t,
            ee: &ee,
            force: &force,
            torque: &torque,
            active: &paths,
            tree: exec,
            config: &cfg,
            world,
            state: &state,
            runtime: &*runtime,
        });
        // The referee reads the true poses: only once the run ends.
        let judge = || world.goal.as_ref().map(|g| g.judge(world, &pose(&ee)));
        let end = |outcome, reason: String, verdict, cause| Report {
            outcome,
            reason,
            sim_time: t,
            ticks: exec.tick_count,
            final_position: ee.x,
            max_force,
            goal: verdict,
            contacts: world
                .monitors
                .iter()
                .enumerate()
                .map(|(k, m)| (m.name.clone(), runtime.touched().get(k).copied().flatten()))
                .collect(),
            cause,
            at_rest_from: None,
        };

        match status {
            Status::Success => {
                let verdict = judge();
                return match (verdict, &world.goal) {
                    (Some(v), Some(g)) if !v.met => {
                        let (depth, radial) = g.bounds();
                        let cause = Cause::goal_unmet(
                            &exec.nodes[0].path,
                            (v.depth, depth),
                            (v.radial, radial),
                        );
                        end(
                            Outcome::Failure,
                            format!(
                                "the root skill succeeded, but the goal is not met: {v} \
                                 (the referee allows {:.2} mm and {:.2} mm)",
                                depth * 1e3,
                                radial * 1e3
                            ),
                            verdict,
                            Some(cause),
                        )
                    }
                    _ => end(
                        Outcome::Success,
                        "the root skill succeeded".into(),
                        verdict,
                        None,
                    ),
                };
            }
            Status::Failure => {
                let cause = exec.cause(world, &state);
                return end(
                    Outcome::Failure,
                    "the root skill failed".into(),
                    judge(),
                    cause,
                );
            }
            Status::Skipped => {
                let cause = exec.cause(world, &state);
                let reason = "the root skill's pre-conditions do not hold".into();
                return end(Outcome::Failure, reason, judge(), cause);
            }
            Status::Running => {}
        }
        if early_end {
            let holds = !exec.clocked()
                && cfg.force_osc.is_empty()
                && cfg.torque_osc.is_empty()
                && world.script.iter().all(|e| e.until <= t)
                && runtime.at_rest();
            match &still {
                Some((since, alive, x))
                    if holds && *alive == paths && (ee.x - x).norm() < REST_DRIFT =>
                {
                    if t - since >= REST_WINDOW - 1e-9 && t < max_time - 1e-9 {
                        let since = *since;
                        let (ticks, at) = last_tick(step / steps, steps, dt, max_time);
                        let cause = exec.interrupted();
                        let what = format!("the time limit of {max_time} s passed");
                        let mut r = end(Outcome::Timeout, what, judge(), cause);
                        r.ticks += ticks - step / steps;
                        r.sim_time = at;
                        r.at_rest_from = Some(since);
                        return r;
                    }
                }
                _ if holds => still = Some((t, paths.clone(), ee.x)),
                _ => still = None,
            }
        }
        if t >= max_time - 1e-9 {
            let cause = exec.interrupted();
            let what = format!("the time limit of {max_time} s passed");
            return end(Outcome::Timeout, what, judge(), cause);
        }
        for _ in 0..steps {
            let t = step as f64 * dt;
            let (mut f_d, mut t_d) = (Vector3::zeros(), Vector3::zeros());
            for e in &world.script {
                if let ScriptKind::Disturbance { force, torque } = &e.what
                    && e.at <= t
                    && t < e.until
                {
                    f_d += force;
                    t_d += torque;
                }
            }
            let cmd = ebt_motion::command(&cfg, &robot.impedance(), &ee, t);
            let s = runtime.step(&cmd, &f_d, &t_d, dt);
            ee = s.ee;
            force = s.force;
            torque = s.torque;
            max_force = max_force.max(force.norm());
            step += 1;
        }
        state.move_ee(world, pose(&ee));
    }
}

/// The index and time of the tick at which a run ticking every `steps` controller
/// steps of `dt` from tick `now` on reaches `max_time`, computed as the loop does.
fn last_tick(now: u64, steps: u64, dt: f64, max_time: f64) -> (u64, f64) {
    let at = |n: u64| (n * steps) as f64 * dt;
    let mut n = now.max(((max_time - 1e-9) / (steps as f64 * dt)).ceil().max(0.0) as u64);
    while n > now && at(n - 1) >= max_time - 1e-9 {
        n -= 1;
    }
    while at(n) < max_time - 1e-9 {
        n += 1;
    }
    (n, at(n))
}

fn pose(ee: &EeState) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::from(ee.x), ee.q)
}

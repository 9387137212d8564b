//! One set of contributions described: merged configuration, overlaps, verdicts.

use std::collections::HashMap;

use ebt_exec::{Executor, NodeId, NodeKind};
use ebt_motion::{Config, EeState};
use ebt_world::World;
use serde::Serialize;

use crate::safety;

/// One combination, described: its members, merged configuration, overlaps and verdicts.
pub struct Combination {
    /// The members' paths, in tick order.
    pub active: Vec<String>,
    /// The configuration the motion generator would run with these in force.
    pub config: MergedConfig,
    /// Parameters set by more than one member.
    pub overlaps: Vec<Overlap>,
    /// What is unsafe about the configuration (empty: safe).
    pub violations: Vec<safety::Violation>,
}

/// The merged configuration of a combination, in SI units, as tools read it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MergedConfig {
    /// Goal position (m).
    pub x_g: [f64; 3],
    /// Goal offset (m).
    pub x_off: [f64; 3],
    /// Translational stiffness (N/m).
    pub k: [f64; 3],
    /// Rotational stiffness (N m/rad).
    pub kappa: [f64; 3],
    /// Force weights.
    #[serde(rename = "F_w")]
    pub f_w: [f64; 3],
    /// Constant force (N).
    #[serde(rename = "c_F")]
    pub c_f: [f64; 3],
    /// Constant torque (N m).
    #[serde(rename = "c_T")]
    pub c_t: [f64; 3],
    /// The force excitation's terms.
    pub force_oscillations: Vec<OscillationReport>,
    /// The torque excitation's terms.
    pub torque_oscillations: Vec<OscillationReport>,
    /// Speed limit (m/s).
    pub v_max: f64,
    /// Acceleration limit (m/s^2).
    pub a_max: f64,
    /// Angular speed limit (rad/s).
    pub omega_max: f64,
    /// Angular acceleration limit (rad/s^2).
    pub alpha_max: f64,
    /// Derived damping (N s/m).
    pub b: f64,
    /// Derived force limit (N).
    #[serde(rename = "F_max")]
    pub f_max: f64,
    /// The motion generator is told to stop.
    pub stop: bool,
}

/// One term of an excitation.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct OscillationReport {
    /// `x`, `y` or `z`.
    pub axis: &'static str,
    /// Amplitude (N).
    pub amplitude: f64,
    /// Frequency (Hz).
    pub frequency: f64,
    /// Phase (rad).
    pub phase: f64,
}

/// A parameter that two or more members of a combination set.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Overlap {
    /// The parameter and axis, `k.z`.
    pub parameter: String,
    /// The members that set it, in tick order.
    pub set_by: Vec<String>,
    /// The member whose value is in force (none where the terms sum).
    pub winner: Option<String>,
    /// How the values combine.
    pub rule: &'static str,
}

/// Describes the set `members` (node ids in tick order).
pub fn describe(
    ex: &Executor,
    world: &World,
    deltas: &HashMap<NodeId, safety::Delta>,
    members: &[NodeId],
) -> Combination {
    let robot = world.robot.impedance();
    let cfg = merged(ex, world, members);
    let (b, f_max) = cfg.damping(&robot);
    let violations = safety::check(&safety::merge(members, deltas), &world.robot);
    Combination {
        active: members
            .iter()
            .map(|&m| ex.tree().path(m).to_string())
            .collect(),
        config: MergedConfig::of(&cfg, b, f_max),
        overlaps: overlaps(ex, members),
        violations,
    }
}

/// The configuration the motion generator would run with `members` in force, from
/// the world's defaults at the end effector's start, in the first tick.
fn merged(ex: &Executor, world: &World, members: &[NodeId]) -> Config {
    let state = ebt_world::State::new(world);
    let start = world
        .ee
        .map(|e| state.poses[e])
        .unwrap_or_else(nalgebra::Isometry3::identity);
    let ee = EeState {
        x: start.translation.vector,
        v: nalgebra::Vector3::zeros(),
        q: start.rotation,
        w: nalgebra::Vector3::zeros(),
    };
    let ctx = ebt_exec::TickInput {
        world,
        state: &state,
        ee: &ee,
        t: 0.0,
        tick_period: 1.0 / world.robot.tick_rate,
        settle_speed: world.robot.settle_speed,
        settle_time: world.robot.settle_time,
    };
    let base = Config::defaults(&world.robot.impedance(), ee.x, ee.q);
    let mut cfg = base.clone();
    ex.merge_of(members, &base, &ctx, &mut cfg);
    cfg
}

impl MergedConfig {
    /// A merged configuration as tools read it, with its derived damping `b` and force limit.
    fn of(cfg: &Config, b: f64, f_max: f64) -> MergedConfig {
        let v3 = |v: &nalgebra::Vector3<f64>| [v.x, v.y, v.z];
        let terms = |osc: &[ebt_motion::Oscillation]| {
            osc.iter()
                .map(|o| OscillationReport {
                    axis: ["x", "y", "z"][o.axis],
                    amplitude: o.amplitude,
                    frequency: o.frequency,
                    phase: o.phase,
                })
                .collect()
        };
        MergedConfig {
            x_g: v3(&cfg.x_g),
            x_off: v3(&cfg.x_off),
            k: v3(&cfg.k),
            kappa: v3(&cfg.kappa),
            f_w: v3(&cfg.f_w),
            c_f: v3(&cfg.c_f),
            c_t: v3(&cfg.c_t),
            force_oscillations: terms(&cfg.force_osc),
            torque_oscillations: terms(&cfg.torque_osc),
            v_max: cfg.v_max,
            a_max: cfg.a_max,
            omega_max: cfg.omega_max,
            alpha_max: cfg.alpha_max,
            b,
            f_max,
            stop: cfg.stop,
        }
    }
}

/// The parameters (per axis) that two or more of `members` set, with who wins.
fn overlaps(ex: &Executor, members: &[NodeId]) -> Vec<Overlap> {
    // The oscillation parameters, whose members' terms sum instead.
    let summed = |p: &str| {
        ["A_F", "f_F", "phi_F", "A_T", "f_T", "phi_T"]
            .iter()
            .any(|o| p.starts_with(&format!("{o}.")))
    };
    setters(ex, members)
        .into_iter()
        .filter(|(_, who)| who.len() > 1)
        .map(|(p, who)| {
            let sums = summed(&p);
            Overlap {
                rule: if sums {
                    "summed: each member's oscillation is a term of its own"
                } else {
                    "the later in tick order wins"
                },
                winner: if sums { None } else { who.last().cloned() },
                parameter: p,
                set_by: who,
            }
        })
        .collect()
}

/// Each parameter (per axis, `k.z`) that some of `members` set, with their paths in
/// tick order; parameters in the order first set.
fn setters(ex: &Executor, members: &[NodeId]) -> Vec<(String, Vec<String>)> {
    use ebt_lang::params;
    let mut setters: Vec<(String, Vec<String>)> = Vec::new();
    for &m in members {
        let NodeKind::Config(settings) = &ex.tree().node(m).kind else {
            continue;
        };
        let path = ex.tree().path(m);
        for s in settings {
            let name = params::info(s.param).name;
            let axes: Vec<String> = match s.axis {
                Some(a) => vec![format!("{name}.{}", ["x", "y", "z"][a as usize])],
                None if params::info(s.param).shape == params::ParamShape::PerAxis => {
                    ["x", "y", "z"]
                        .iter()
                        .map(|a| format!("{name}.{a}"))
                        .collect()
                }
                None => vec![name.to_string()],
            };
            for a in axes {
                match setters.iter_mut().find(|(n, _)| *n == a) {
                    Some((_, who)) => who.push(path.to_string()),
                    None => setters.push((a, vec![path.to_string()])),
                }
            }
        }
    }
    setters
}

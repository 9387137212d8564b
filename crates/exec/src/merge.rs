//! The cooperative merge: the contributions in force superposed over a base configuration.

use ebt_lang::params::MgParam;
use ebt_motion::{Config, Oscillation};
use ebt_world::ConstantRule;

use crate::blackboard::BlackboardValue;
use crate::executor::{Executor, TickInput};
use crate::node_id::NodeId;
use crate::tree::{NodeKind, ResolvedSetting};

impl Executor {
    /// The superposed configuration of the alive contributions over `base`, in tick
    /// order: a parameter set twice takes the later value (constant wrenches included,
    /// so a retreat can cancel a push, unless the world's `robot.constants` is `sum`:
    /// then they add, as eq. 5 writes them); each contribution's oscillation is a term
    /// of its own, and the terms sum.
    pub fn merge(&mut self, base: &Config, ctx: &TickInput, out: &mut Config) {
        merge_members(self, &self.memory.active, base, ctx, out);
        self.memory.stopping = out.stop;
    }

    /// The configuration [`merge`](Executor::merge) would give if `members` (in tick
    /// order) were the contributions in force, with the blackboard as it is now.
    pub fn merge_of(&self, members: &[NodeId], base: &Config, ctx: &TickInput, out: &mut Config) {
        merge_members(self, members, base, ctx, out);
    }
}

/// `members`' settings applied over `base`, one contribution after another.
fn merge_members(
    ex: &Executor,
    members: &[NodeId],
    base: &Config,
    ctx: &TickInput,
    out: &mut Config,
) {
    out.reset_to(base);
    for &n in members {
        let NodeKind::Config(settings) = &ex.tree.node(n).kind else {
            continue;
        };
        let mut excitation = Excitation::default();
        for s in settings {
            apply(s, &ex.memory.blackboard, ctx, out, &mut excitation);
        }
        excitation.add_terms(out);
    }
}

/// One contribution's excitation, per axis: amplitude, frequency, phase.
#[derive(Default)]
struct Excitation {
    force: [(f64, f64, f64); 3],
    torque: [(f64, f64, f64); 3],
}

impl Excitation {
    /// Its axes with an amplitude, as terms of the configuration's oscillations.
    fn add_terms(&self, out: &mut Config) {
        let terms = |axes: &[(f64, f64, f64); 3], into: &mut Vec<Oscillation>| {
            for (axis, &(amplitude, frequency, phase)) in axes.iter().enumerate() {
                if amplitude != 0.0 {
                    into.push(Oscillation {
                        axis,
                        amplitude,
                        frequency,
                        phase,
                    });
                }
            }
        };
        terms(&self.force, &mut out.force_osc);
        terms(&self.torque, &mut out.torque_osc);
    }
}

/// Applies one setting of a contribution: a goal or an attitude, a part of its
/// excitation, a constant wrench added (the `sum` rule) or any other parameter set.
fn apply(
    s: &ResolvedSetting,
    bb: &[BlackboardValue],
    ctx: &TickInput,
    out: &mut Config,
    exc: &mut Excitation,
) {
    // Calls `f` with each axis the setting writes and its value there.
    let each = |f: &mut dyn FnMut(usize, f64)| {
        if let Some(x) = s.value.num(bb) {
            match s.axis {
                Some(a) => f(a as usize, x),
                None => (0..3).for_each(|a| f(a, x)),
            }
        } else if let Some(v) = s.value.vec3(bb) {
            (0..3).for_each(|a| f(a, v[a]));
        }
    };
    match s.param {
        MgParam::GoalPosition if let (None, Some(o)) = (s.axis, s.value.object(bb)) => {
            out.x_g = ctx.state.poses[o].translation.vector;
        }
        MgParam::GoalAttitude => match s.value.object(bb) {
            Some(o) => out.q_g = ctx.state.poses[o].rotation,
            None => {
                if let Some(v) = s.value.vec3(bb) {
                    out.q_g = nalgebra::UnitQuaternion::from_euler_angles(v.x, v.y, v.z);
                }
            }
        },
        MgParam::AttitudeOffset => {
            if let Some(v) = s.value.vec3(bb) {
                out.q_off = nalgebra::UnitQuaternion::from_euler_angles(v.x, v.y, v.z);
            }
        }
        MgParam::ForceAmplitude => each(&mut |a, x| exc.force[a].0 = x),
        MgParam::ForceFrequency => each(&mut |a, x| exc.force[a].1 = x),
        MgParam::ForcePhase => each(&mut |a, x| exc.force[a].2 = x),
        MgParam::TorqueAmplitude => each(&mut |a, x| exc.torque[a].0 = x),
        MgParam::TorqueFrequency => each(&mut |a, x| exc.torque[a].1 = x),
        MgParam::TorquePhase => each(&mut |a, x| exc.torque[a].2 = x),
        p @ (MgParam::ForceConstant | MgParam::TorqueConstant)
            if ctx.world.robot.constants == ConstantRule::Sum =>
        {
            let c = if p == MgParam::ForceConstant {
                &mut out.c_f
            } else {
                &mut out.c_t
            };
            each(&mut |a, x| c[a] += x);
        }
        p => {
            // A scalar limit or the stop flag has no axis.
            let scalar = matches!(
                p,
                MgParam::MaxVelocity
                    | MgParam::MaxAngularVelocity
                    | MgParam::MaxAcceleration
                    | MgParam::MaxAngularAcceleration
                    | MgParam::Stop
            );
            each(&mut |a, x| out.set(p, if scalar { None } else { Some(a) }, x));
        }
    }
}

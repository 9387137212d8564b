//! A loaded, valid world: its objects, robot, script, joints, goal and monitors, and
//! the scene graph's queries (poses, ancestry, candidates).

use nalgebra::Isometry3;

use super::goal::Goal;
use super::joint::Joint;
use super::monitor::Monitor;
use super::object::{Edge, Object};
use super::robot::Robot;
use super::script::ScriptEvent;

/// A loaded, valid world.
#[derive(Clone, Debug)]
pub struct World {
    /// The objects, in file order.
    pub objects: Vec<Object>,
    /// The robot and its motion generator's limits.
    pub robot: Robot,
    /// The object the motion generator drives; its subtree moves with it. A world
    /// without one serves static analysis; every runtime refuses it.
    pub ee: Option<usize>,
    /// Where the file writes its `robot:` block (its start without one), for a
    /// runtime's refusal of the robot's keys; none for a world built in code.
    pub robot_span: Option<ebt_lang::Span>,
    /// The script: disturbances and sensed values over time, applied under every runtime.
    pub script: Vec<ScriptEvent>,
    /// Named values for the physics (`misalignment`, ...).
    pub(crate) values: Vec<(String, f64)>,
    /// Joints between bodies.
    pub joints: Vec<Joint>,
    /// The referee of a run, if the world has one.
    pub goal: Option<Goal>,
    /// Contact monitors: pairs whose first touch a run reports.
    pub monitors: Vec<Monitor>,
    /// Values of skills' ConfigMotion settings replaced from the command line
    /// (`--set skill.push.c_F.z=-60N`), for experiments over a skill's literal.
    pub skill_settings: Vec<crate::SkillSetting>,
    /// Objects ordered parents first.
    order: Vec<usize>,
}

impl World {
    /// A world of these objects; the scene graph's order and the value table are derived.
    pub fn new(
        objects: Vec<Object>,
        robot: Robot,
        ee: Option<usize>,
        script: Vec<ScriptEvent>,
        values: Vec<(String, f64)>,
    ) -> World {
        let mut order = Vec::with_capacity(objects.len());
        let mut placed = vec![false; objects.len()];
        // Parents first; the loader has refused cycles, the bound guards the loop anyway.
        for _ in 0..=objects.len() {
            for (i, o) in objects.iter().enumerate() {
                if !placed[i] && o.parent.is_none_or(|p| placed[p]) {
                    placed[i] = true;
                    order.push(i);
                }
            }
        }
        World {
            objects,
            robot,
            ee,
            robot_span: None,
            script,
            values,
            joints: Vec::new(),
            goal: None,
            monitors: Vec::new(),
            skill_settings: Vec::new(),
            order,
        }
    }

    /// The object with this name, by index.
    pub fn find(&self, name: &str) -> Option<usize> {
        self.objects.iter().position(|o| o.name == name)
    }

    /// The value with this name (`values` and drawn `random` ones), in SI.
    pub fn value(&self, name: &str) -> Option<f64> {
        self.values.iter().find(|(k, _)| k == name).map(|(_, v)| *v)
    }

    /// Objects a skill parameter of type `ty` (and label) can ground in.
    pub fn candidates<'a>(
        &'a self,
        ty: &'a str,
        label: Option<&'a str>,
    ) -> impl Iterator<Item = usize> + 'a {
        self.objects
            .iter()
            .enumerate()
            .filter(move |(_, o)| o.ty == ty && label.is_none_or(|l| o.label == l || o.name == l))
            .map(|(i, _)| i)
    }

    /// Whether object `i` is the end effector or hangs below it: it moves with it.
    pub fn carried(&self, mut i: usize) -> bool {
        loop {
            if Some(i) == self.ee {
                return true;
            }
            match self.objects[i].parent {
                Some(p) => i = p,
                None => return false,
            }
        }
    }

    /// Whether `a` is an ancestor of `b` through edges of kind `edge` only.
    pub fn related(&self, a: usize, edge: Edge, b: usize) -> bool {
        let mut at = b;
        while let Some(p) = self.objects[at].parent {
            if self.objects[at].edge != edge {
                return false;
            }
            if p == a {
                return true;
            }
            at = p;
        }
        false
    }

    /// World-frame believed poses of every object, with the end effector at `ee_pose`.
    pub fn poses(&self, ee_pose: Option<Isometry3<f64>>, out: &mut Vec<Isometry3<f64>>) {
        out.clear();
        out.resize(self.objects.len(), Isometry3::identity());
        for &i in &self.order {
            let o = &self.objects[i];
            out[i] = match (Some(i) == self.ee, ee_pose) {
                (true, Some(p)) => p,
                _ => match o.parent {
                    Some(p) => out[p] * o.pose.iso(),
                    None => o.pose.iso(),
                },
            };
        }
    }

    /// True world-frame poses: each object's believed pose followed by its perception error.
    /// Only a physics runtime may call this.
    pub fn true_poses(&self) -> Vec<Isometry3<f64>> {
        let mut out = vec![Isometry3::identity(); self.objects.len()];
        for &i in &self.order {
            let o = &self.objects[i];
            let local = o.pose.iso() * o.error.iso();
            out[i] = match o.parent {
                Some(p) => out[p] * local,
                None => local,
            };
        }
        out
    }

    /// Topological order of objects, parents first.
    pub fn order(&self) -> &[usize] {
        &self.order
    }
}

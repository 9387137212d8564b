//! The world file's YAML schema, as serde reads it: every value keeps where it was written.

use super::*;

/// A number as written: SI, or a string with a unit.
#[derive(Deserialize, Debug, Clone)]
#[serde(untagged)]
pub(super) enum RawNum {
    Num(f64),
    Text(String),
}

pub(super) type Num = Spanned<RawNum>;
pub(super) type Vec3 = Spanned<Vec<RawNum>>;

#[derive(Deserialize, Debug, Default)]
#[serde(deny_unknown_fields)]
pub(super) struct WorldFile {
    #[serde(default)]
    pub(super) robot: RobotDef,
    #[serde(default)]
    pub(super) objects: IndexMap<String, Spanned<ObjectDef>>,
    #[serde(default)]
    pub(super) script: Vec<Spanned<EventDef>>,
    /// Named values the physics reads (e.g. `misalignment`), overridable with `--set`.
    #[serde(default)]
    pub(super) values: IndexMap<String, Num>,
    /// Values drawn from the run's seed: `name: { uniform: [lo, hi] }`.
    #[serde(default)]
    pub(super) random: IndexMap<String, Spanned<RandomDef>>,
    #[serde(default)]
    pub(super) joints: Vec<Spanned<JointDef>>,
    /// What success means physically: the end effector's true pose at a target's.
    pub(super) goal: Option<Spanned<GoalDef>>,
    /// Named pairs of bodies whose contact a run records (`rod_strike: [rod, block]`).
    #[serde(default)]
    pub(super) contacts: IndexMap<String, Spanned<Vec<Spanned<String>>>>,
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
pub(super) struct RandomDef {
    pub(super) uniform: Vec3,
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
pub(super) struct GoalDef {
    pub(super) target: Spanned<String>,
    pub(super) depth: Option<Num>,
    pub(super) radial: Option<Num>,
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
pub(super) struct JointDef {
    pub(super) kind: Spanned<String>,
    pub(super) parent: Spanned<String>,
    pub(super) child: Spanned<String>,
    pub(super) anchor: Option<Vec3>,
    pub(super) axis: Option<Vec3>,
    pub(super) friction: Option<Num>,
    pub(super) swing: Option<Num>,
    pub(super) phase: Option<Num>,
}

#[derive(Deserialize, Debug, Default)]
#[serde(deny_unknown_fields)]
pub(super) struct RobotDef {
    pub(super) ee: Option<Spanned<String>>,
    pub(super) mass: Option<Num>,
    pub(super) inertia: Option<Num>,
    pub(super) v_max: Option<Num>,
    pub(super) a_max: Option<Num>,
    pub(super) omega_max: Option<Num>,
    pub(super) alpha_max: Option<Num>,
    pub(super) stiffness: Option<Vec3>,
    pub(super) angular_stiffness: Option<Vec3>,
    pub(super) tick_rate: Option<Num>,
    pub(super) controller_rate: Option<Num>,
    pub(super) substeps: Option<Num>,
    pub(super) settle_speed: Option<Num>,
    pub(super) settle_time: Option<Num>,
    pub(super) max_time: Option<Num>,
    pub(super) tolerance: Option<Num>,
    pub(super) force_noise: Option<Num>,
    pub(super) constants: Option<Spanned<String>>,
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
pub(super) struct ObjectDef {
    pub(super) id: Spanned<i64>,
    #[serde(rename = "type")]
    pub(super) ty: String,
    pub(super) label: Option<String>,
    pub(super) parent: Option<Spanned<String>>,
    pub(super) relation: Option<Spanned<String>>,
    pub(super) position: Option<Vec3>,
    pub(super) orientation: Option<Vec3>,
    pub(super) size: Option<Vec3>,
    pub(super) body: Option<Spanned<BodyDef>>,
    #[serde(default)]
    pub(super) properties: IndexMap<String, Spanned<PropDef>>,
    pub(super) error: Option<ErrorDef>,
    /// An x-y offset of the pose in polar form, added to `position`: where the robot
    /// starts (believed and true alike), off the axis in a direction from the seed.
    pub(super) offset: Option<PolarDef>,
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
pub(super) struct PolarDef {
    pub(super) distance: Num,
    pub(super) direction: Option<Num>,
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
pub(super) struct ErrorDef {
    pub(super) position: Option<Vec3>,
    pub(super) orientation: Option<Vec3>,
    /// An x-y offset in polar form, added to `position`.
    pub(super) distance: Option<Num>,
    pub(super) direction: Option<Num>,
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
pub(super) struct BodyDef {
    pub(super) kind: Spanned<String>,
    pub(super) shape: Option<Spanned<String>>,
    pub(super) mass: Option<Num>,
    pub(super) friction: Option<Num>,
    pub(super) radius: Option<Num>,
    pub(super) height: Option<Num>,
    pub(super) chamfer: Option<Num>,
    pub(super) edge_radius: Option<Num>,
    pub(super) segments: Option<Num>,
    pub(super) surface: Option<Spanned<String>>,
}

#[derive(Deserialize, Debug, Clone)]
#[serde(untagged)]
pub(super) enum PropDef {
    Bool(bool),
    Num(f64),
    Text(String),
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
pub(super) struct EventDef {
    pub(super) at: Num,
    #[serde(rename = "for")]
    pub(super) duration: Option<Num>,
    pub(super) force: Option<Vec3>,
    pub(super) torque: Option<Vec3>,
    pub(super) object: Option<Spanned<String>>,
    pub(super) property: Option<String>,
    pub(super) value: Option<Num>,
}

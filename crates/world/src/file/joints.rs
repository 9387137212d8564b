//! Joints between bodies: revolute and spherical, pin friction, swing.

use super::*;

impl Validator<'_> {
    /// A joint between two objects with bodies; the child swings, so it must be dynamic.
    pub(super) fn joint(
        &mut self,
        j: &JointDef,
        index: &IndexMap<&str, usize>,
        objects: &[Object],
    ) -> Option<Joint> {
        let kind = self.joint_kind(j)?;
        let (parent, child) = self.joint_ends(j, index, objects)?;
        let anchor = self.vec3(&j.anchor, Dim::LENGTH, "joint.anchor", Vector3::zeros());
        let axis = self.joint_axis(j)?;
        let friction = j
            .friction
            .as_ref()
            .map_or(0.0, |f| self.num(f, Dim([2, 1, -1, -1]), "joint.friction"));
        let (swing, phase) = self.initial_swing(j);
        Some(Joint {
            kind,
            parent,
            child,
            anchor,
            axis: axis.normalize(),
            friction,
            swing,
            phase,
        })
    }

    /// `kind`: `revolute` or `spherical`.
    fn joint_kind(&mut self, j: &JointDef) -> Option<JointKind> {
        match j.kind.value.as_str() {
            "revolute" => Some(JointKind::Revolute),
            "spherical" => Some(JointKind::Spherical),
            other => {
                self.err(
                    &j.kind.referenced,
                    Code::BadJoint,
                    format!("`{other}` is not a joint kind"),
                    "write `revolute` or `spherical`",
                );
                None
            }
        }
    }

    /// `parent` and `child`: two objects with bodies (both checked), the child a
    /// dynamic one other than the parent.
    fn joint_ends(
        &mut self,
        j: &JointDef,
        index: &IndexMap<&str, usize>,
        objects: &[Object],
    ) -> Option<(usize, usize)> {
        let parent = self.joint_end(&j.parent, index, objects);
        let child = self.joint_end(&j.child, index, objects);
        let (parent, child) = (parent?, child?);
        if parent == child
            || objects[child]
                .body
                .as_ref()
                .is_some_and(|b| b.kind != BodyKind::Dynamic)
        {
            self.err(
                &j.child.referenced,
                Code::JointBody,
                format!(
                    "the joint's child `{}` must be a dynamic body other than its parent",
                    j.child.value
                ),
                "the child is the part that swings",
            );
            return None;
        }
        Some((parent, child))
    }

    /// One end of a joint: an object of the world that has a body.
    fn joint_end(
        &mut self,
        n: &Spanned<String>,
        index: &IndexMap<&str, usize>,
        objects: &[Object],
    ) -> Option<usize> {
        let i = self.object_index(n, index, "the joint", Code::JointBody)?;
        if objects[i].body.is_none() {
            self.err(
                &n.referenced,
                Code::JointBody,
                format!("`{}` has no body to join", n.value),
                "a joint connects two objects with a `body`",
            );
            return None;
        }
        Some(i)
    }

    /// `axis`: the hinge's direction, x unless given; not zero.
    fn joint_axis(&mut self, j: &JointDef) -> Option<Vector3<f64>> {
        let axis = self.vec3(&j.axis, Dim::NONE, "joint.axis", Vector3::x());
        if axis.norm() == 0.0 {
            self.err(
                &j.axis.as_ref().map_or(Location::UNKNOWN, |a| a.referenced),
                Code::JointAxis,
                "a joint's axis must not be zero".into(),
                "e.g. `axis: [1, 0, 0]`",
            );
            return None;
        }
        Some(axis)
    }

    /// `swing` and `phase`: the child's initial swing, at most a half turn.
    fn initial_swing(&mut self, j: &JointDef) -> (f64, f64) {
        let swing = j
            .swing
            .as_ref()
            .map_or(0.0, |a| self.num(a, Dim::ANGLE, "joint.swing"));
        let phase = j
            .phase
            .as_ref()
            .map_or(0.0, |a| self.num(a, Dim::ANGLE, "joint.phase"));
        if swing.abs() > std::f64::consts::PI
            && let Some(n) = &j.swing
        {
            self.err(
                &n.referenced,
                Code::BadJoint,
                format!("a swing of {swing:.3} rad is more than a half turn"),
                "a swing's amplitude is at most pi rad (180 deg)",
            );
        }
        (swing, phase)
    }
}

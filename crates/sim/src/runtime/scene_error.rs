//! Why a valid world cannot become a rapier scene.

use std::fmt;

/// A world the file validator accepted but the contact runtime cannot build.
#[derive(Debug, Clone, PartialEq)]
pub enum SceneError {
    /// The world names no end effector for the motion generator to drive.
    NoEndEffector,
    /// A rounded edge larger than the cylinder it rounds.
    EdgeDoesNotFit {
        /// The object.
        object: String,
        /// The edge radius (m).
        edge: f64,
        /// The cylinder's radius (m).
        radius: f64,
        /// The cylinder's height (m).
        height: f64,
    },
    /// A bore wider or deeper than its block.
    BoreDoesNotFit {
        /// The object.
        object: String,
        /// The bore's radius (m).
        radius: f64,
        /// Its chamfer (m).
        chamfer: f64,
        /// Its depth (m).
        depth: f64,
    },
    /// A wedge of a bore with no volume.
    DegenerateWedge {
        /// The object.
        object: String,
    },
    /// A part the end effector holds starts inside another body.
    StartsInside {
        /// The held part.
        part: String,
        /// The body it starts in.
        body: String,
    },
    /// A joint whose two objects do not both have bodies.
    JointNeedsBodies {
        /// The joint's parent object.
        parent: String,
        /// The joint's child object.
        child: String,
    },
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SceneError::NoEndEffector => f.write_str(
                "the world names no end effector: a run needs `robot.ee`, the object the motion generator drives",
            ),
            SceneError::EdgeDoesNotFit {
                object,
                edge,
                radius,
                height,
            } => write!(
                f,
                "`{object}`'s edge radius {edge} m does not fit its radius {radius} m and height {height} m"
            ),
            SceneError::BoreDoesNotFit {
                object,
                radius,
                chamfer,
                depth,
            } => write!(
                f,
                "`{object}`'s bore (radius {radius} m, chamfer {chamfer} m, depth {depth} m) does not fit its block"
            ),
            SceneError::DegenerateWedge { object } => {
                write!(f, "`{object}`'s bore wedge is degenerate")
            }
            SceneError::StartsInside { part, body } => write!(
                f,
                "`{part}` starts inside `{body}`: move the end effector's start (`robot.ee`'s position) clear of it"
            ),
            SceneError::JointNeedsBodies { parent, child } => {
                write!(
                    f,
                    "the joint between `{parent}` and `{child}` needs both bodies"
                )
            }
        }
    }
}

impl std::error::Error for SceneError {}

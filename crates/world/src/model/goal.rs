//! Success in physical terms, and the referee's reading of it.

/// Success in physical terms: the end effector's true pose at the target's true
/// pose, within `depth` along the target's z and `radial` across it (m).
#[derive(Clone, Debug, PartialEq)]
pub struct Goal {
    /// The object the end effector must reach, by index.
    pub target: usize,
    pub(crate) depth: f64,
    pub(crate) radial: f64,
}

/// The referee's reading of a goal: how far the end effector truly is from it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Verdict {
    /// Along the target's z, positive above it (m).
    pub depth: f64,
    /// Across the target's z axis (m).
    pub radial: f64,
    /// Whether both `depth` and `radial` are within the goal's bounds.
    pub met: bool,
}

impl std::fmt::Display for Verdict {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(
            f,
            "{:.2} mm {} the seat depth, {:.2} mm off the axis",
            self.depth.abs() * 1000.0,
            if self.depth >= 0.0 { "above" } else { "below" },
            self.radial * 1000.0
        )
    }
}

impl Goal {
    /// The most the end effector may be from the seat depth and off the axis (m).
    pub fn bounds(&self) -> (f64, f64) {
        (self.depth, self.radial)
    }
}

//! Contact monitors: pairs of bodies whose first touch a run reports.

/// A pair of bodies whose first contact a run records.
#[derive(Clone, Debug, PartialEq)]
pub struct Monitor {
    /// The monitor's name.
    pub name: String,
    /// One object of the pair, by index.
    pub a: usize,
    /// The other.
    pub b: usize,
}

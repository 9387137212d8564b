//! What the contact runtime simulates of an object: its kind, shape and material.

/// How a body moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BodyKind {
    /// It never moves (the block, the deck).
    Fixed,
    /// Contacts, gravity and joints move it (the rod).
    Dynamic,
}

/// A body's collision shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// A box of the object's size.
    Box,
    /// A sphere.
    Sphere,
    /// A cylinder standing on z.
    Cylinder,
    /// A capsule standing on z.
    Capsule,
    /// A block with a cylindrical hole.
    Bore,
}

/// What the contact runtime simulates of an object; objects without one are regions.
#[derive(Clone, Debug, PartialEq)]
pub struct Body {
    /// Fixed or dynamic.
    pub kind: BodyKind,
    /// Its shape.
    pub shape: Shape,
    /// Mass (kg).
    pub mass: f64,
    /// Friction coefficient.
    pub friction: f64,
    /// Radius of a sphere, cylinder or capsule (m); default: half the smaller of x and y.
    pub radius: Option<f64>,
    /// Height of a cylinder or capsule (m); default: the object's z size.
    pub height: Option<f64>,
    /// A bore's 45-degree chamfer at its rim (m).
    pub chamfer: Option<f64>,
    /// A cylinder's rounded edge (m): its border radius, within `radius`.
    pub edge_radius: Option<f64>,
    /// A bore's wedges around its hole (default 32).
    pub segments: Option<usize>,
}

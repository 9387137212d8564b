//! One object of the scene graph, how it hangs from its parent, its properties.

use nalgebra::Vector3;

use ebt_lang::Span;

use super::body::Body;
use super::pose::Pose;

/// The scene-graph edge from an object's parent to it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Edge {
    /// The parent contains the object (a bore in a block, a piston in a gripper).
    Contain,
    /// The object is a part of the parent (a gripper of a robot).
    HasA,
}

/// A value of a static property.
#[derive(Clone, Debug, PartialEq)]
pub enum PropValue {
    /// A number (SI).
    Num(f64),
    /// A flag.
    Bool(bool),
    /// A word.
    Text(String),
}

/// One object of the scene graph.
#[derive(Clone, Debug)]
pub struct Object {
    /// The key in the world file; `--set` and `parent:` use it.
    pub name: String,
    /// -1 for an abstract object, 0 and more for an instantiated one.
    pub id: i64,
    /// Its world type (`Cylinder`), which `isType` and grounding test.
    pub ty: String,
    /// Its label, which a parameter's `Type("label")` asks for.
    pub label: String,
    /// Its parent in the scene graph, by index.
    pub parent: Option<usize>,
    /// How it hangs from its parent.
    pub edge: Edge,
    /// Believed pose relative to the parent.
    pub pose: Pose,
    /// Perception error: the true pose is `pose` followed by `error`. Only physics reads it.
    pub error: Pose,
    /// Full extents of the object's cuboid, in its own frame.
    pub size: Vector3<f64>,
    /// Its physical body, for the contact runtime.
    pub body: Option<Body>,
    /// Its static properties.
    pub properties: Vec<(String, PropValue)>,
    /// Where the file declares it.
    pub span: Option<Span>,
}

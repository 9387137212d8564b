//! The blackboard: one slot per key, and the inputs primitives read from it.

/// A blackboard slot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BlackboardValue {
    /// No value yet.
    Unset,
    /// A number (SI).
    Num(f64),
    /// A 3-vector (SI).
    Vec3([f64; 3]),
    /// A flag.
    Bool(bool),
    /// A string, by its index in the executor's string table.
    Str(u32),
    /// A world object, by index.
    Object(usize),
}

/// A value a primitive reads: fixed, or a blackboard slot read at tick time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Input {
    /// A fixed number (SI).
    Num(f64),
    /// A fixed 3-vector (SI).
    Vec3([f64; 3]),
    /// A fixed flag.
    Bool(bool),
    /// The blackboard slot to read at tick time.
    Slot(u32),
}

impl Input {
    /// The number it stands for now (a flag is 0 or 1), if it is one.
    pub(crate) fn num(self, bb: &[BlackboardValue]) -> Option<f64> {
        match self {
            Input::Num(x) => Some(x),
            Input::Bool(b) => Some(if b { 1.0 } else { 0.0 }),
            Input::Slot(s) => match bb[s as usize] {
                BlackboardValue::Num(x) => Some(x),
                BlackboardValue::Bool(b) => Some(if b { 1.0 } else { 0.0 }),
                _ => None,
            },
            Input::Vec3(_) => None,
        }
    }

    /// The 3-vector it stands for now, if it is one.
    pub(crate) fn vec3(self, bb: &[BlackboardValue]) -> Option<nalgebra::Vector3<f64>> {
        match self {
            Input::Vec3(x) => Some(nalgebra::Vector3::from(x)),
            Input::Slot(s) => match bb[s as usize] {
                BlackboardValue::Vec3(x) => Some(nalgebra::Vector3::from(x)),
                _ => None,
            },
            _ => None,
        }
    }

    /// The world object its slot holds, if it names one.
    pub(crate) fn object(self, bb: &[BlackboardValue]) -> Option<usize> {
        match self {
            Input::Slot(s) => object_in(bb, s),
            _ => None,
        }
    }
}

/// The world object slot `s` holds, if it holds one.
pub(crate) fn object_in(bb: &[BlackboardValue], s: u32) -> Option<usize> {
    match bb.get(s as usize) {
        Some(BlackboardValue::Object(o)) => Some(*o),
        _ => None,
    }
}

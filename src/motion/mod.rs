//! The impedance motion generator of the paper's Sec. II and its parameters (Table I).

pub mod mg;
pub mod params;

//! The language's vocabulary: every name a skill file may use that is not
//! declared in it (units, Allen relations, sensed properties, the motion
//! generator's parameters).

pub mod allen;
pub(crate) mod builtins;
pub mod params;
pub mod sensed;
pub mod units;

//! The impedance motion generator (paper eq. 1-5): a configuration, the
//! command it gives in a state, and its integration in free space.

pub mod generator;

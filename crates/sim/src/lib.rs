//! What moves the end effector, and the runs that use it: the runtimes
//! (contact-free and rapier), one run's loop, and sweeps of many runs.

pub mod run;
pub mod runtime;
pub mod sweep;

//! What the tool shows of a program and of a run: tree drawings, traces and plots.

pub mod plot;
pub mod trace;
pub mod tree;

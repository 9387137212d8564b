//! What the tool shows of a program and of a run: tree drawings and traces.

pub mod trace;
pub mod tree;

//! What the tool shows of a program: tree drawings.

pub mod tree;

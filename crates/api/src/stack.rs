//! The thread a command runs on: deep trees are ticked, analysed and drawn
//! recursively, and 20,000 nested levels must not overflow a caller's stack.

/// The stack a command needs for the deepest tree it accepts: reserved, not
/// committed, so it costs nothing until used.
pub const STACK_BYTES: usize = 512 << 20;

/// A thread builder with [`STACK_BYTES`] of stack, named `ebt`: what the binary,
/// the Python bindings and any other caller run a command on.
pub fn big_stack() -> std::thread::Builder {
    std::thread::Builder::new()
        .name("ebt".into())
        .stack_size(STACK_BYTES)
}

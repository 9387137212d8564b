//! The built-in names of the language: primitives, condition forms and processors.

/// The registered primitives: skill files implement nothing else.
pub(crate) const BUILTINS: [&str; 3] = ["ConfigMotion", "MotionCtrl", "Wait"];
/// The condition forms a `pre` or `post` list may use.
pub(crate) const CONDITIONS: [&str; 5] = [
    "isType",
    "isGrounded",
    "hasProperty",
    "property",
    "relation",
];
/// The processors a compound skill may name (`->` and `?` are Serial and Selector).
pub(crate) const PROCESSORS: [&str; 12] = [
    "Serial",
    "Serial*",
    "Selector",
    "Selector*",
    "ParallelFf",
    "ParallelFs",
    "Parallel",
    "NoFail",
    "RetryOnFail",
    "Timeout",
    "->",
    "?",
];

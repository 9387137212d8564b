//! The skill language as text: loading files (and the files they `use`), parsing, the AST.
//!
//! This layer knows nothing of execution; it turns bytes into [`ast::File`]s
//! and syntax diagnostics.

pub mod ast;
mod brackets;
mod builder;
mod format;
mod grammar;
mod load;
mod parser;
mod pest_error;
mod reparse;
mod shift;
mod unclosed;

pub use brackets::{Brackets, brackets, opens as opens_bracket};
pub use format::{FormatError, Fragment, WIDTH, format, format_one_line};
pub use load::{Loaded, load, load_edited, load_limited, load_str, reload};
pub use reparse::Reparse;

//! The tree-sitter grammar against the reference parser (pest, through
//! `ebt_lang::load_str`): a tree-sitter ERROR or MISSING node exists if and
//! only if the loader reports a syntax diagnostic (`ebt::syntax`).
//!
//! - `files`: every skill file and documented example of the repository;
//! - `edits`: every one-character deletion and some insertions in real files;
//! - `generated`: random texts built from the language's tokens (proptest);
//! - `highlights`: the highlighting query on real files;
//! - `limits`: the one input on which the two cannot agree.

mod edits;
mod files;
mod generated;
mod highlights;
mod limits;
mod oracle;

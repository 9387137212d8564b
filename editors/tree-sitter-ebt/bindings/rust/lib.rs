//! The ebt skill language (`grammar/skill.pest`) for the [tree-sitter] parsing library.
//!
//! ```
//! let mut parser = tree_sitter::Parser::new();
//! parser
//!     .set_language(&tree_sitter_ebt::LANGUAGE.into())
//!     .expect("the grammar's ABI is supported by this tree-sitter");
//! let tree = parser
//!     .parse("skill hold { children { ConfigMotion(k.z: 0 N/m), MotionCtrl } }", None)
//!     .unwrap();
//! assert!(!tree.root_node().has_error());
//! ```
//!
//! [tree-sitter]: https://tree-sitter.github.io/

use tree_sitter_language::LanguageFn;

unsafe extern "C" {
    fn tree_sitter_ebt() -> *const ();
}

/// The tree-sitter [`LanguageFn`] of the skill language.
pub const LANGUAGE: LanguageFn = unsafe { LanguageFn::from_raw(tree_sitter_ebt) };

/// The content of `src/node-types.json`: every node kind and its fields.
pub const NODE_TYPES: &str = include_str!("../../src/node-types.json");

/// The syntax-highlighting query, `queries/highlights.scm`.
pub const HIGHLIGHTS_QUERY: &str = include_str!("../../queries/highlights.scm");

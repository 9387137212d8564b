//! The skill language: vocabulary, diagnostics, the pest parser and its AST,
//! and the checker that turns a file into a validated [`check::Program`].
//!
//! ```
//! let src = b"skill hold { children { ConfigMotion(k.z: 0 N/m), MotionCtrl } }";
//! let checked = ebt_lang::check::check_bytes("hold.skill", src, &Default::default());
//! assert!(checked.is_valid());
//! let root = checked.program.root.unwrap();
//! assert_eq!(checked.program.skill(root).name, "hold");
//! ```

pub mod check;
pub mod diag;
pub mod suggest;
pub mod syntax;
pub mod vocab;

pub use vocab::{allen, params, sensed, units};

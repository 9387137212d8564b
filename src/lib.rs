//! `ebt`: extended Behavior Trees that drive an impedance motion generator,
//! after Rovida et al., "Motion Generators Combined with Behavior Trees", IROS 2018.
//!
//! The flow is file → [`syntax`] (parse into an AST) → [`check`] (a validated
//! [`check::Program`]) → the executor and runtimes. The library returns
//! diagnostics and results; only [`cli`] prints.
//!
//! ```
//! let src = b"skill hold { children { ConfigMotion(k.z: 0 N/m), MotionCtrl } }";
//! let checked = ebt::check::check_bytes("hold.skill", src, &Default::default());
//! assert!(checked.is_valid());
//! let root = checked.program.root.unwrap();
//! assert_eq!(checked.program.skill(root).name, "hold");
//! ```

pub mod allen;
pub mod check;
pub mod cli;
pub mod diag;
pub mod enumerate;
pub mod exec;
pub mod motion;
pub mod random;
pub mod report;
pub mod runtime;
pub mod sensed;
pub mod sim;
pub mod sweep;
pub mod syntax;
pub mod units;
pub mod world;

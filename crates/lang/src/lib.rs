//! The skill language: its vocabulary, diagnostics, the pest parser and its
//! AST, and the checker that turns files into a validated [`Program`].
//!
//! ```
//! let src = b"skill hold { children { ConfigMotion(k.z: 0 N/m), MotionCtrl } }";
//! let checked = ebt_lang::check_bytes("hold.skill", src, &Default::default());
//! assert!(checked.is_valid());
//! let root = checked.program.root.unwrap();
//! assert_eq!(checked.program.skill(root).name, "hold");
//! ```
//!
//! | what | items |
//! |---|---|
//! | load and parse | [`load`], [`load_str`], [`Loaded`], the syntax tree [`ast`] |
//! | format | [`format()`] (`ebt fmt`), [`FormatError`]; [`format_one_line`] a condition or call as drawings show it |
//! | check | [`check()`], [`check_path`], [`check_bytes`] → [`Checked`] holding a [`Program`] |
//! | the checked program | [`Program`], [`Skill`], [`SkillBody`], [`Child`], [`Processor`], [`Condition`], [`Setting`], ... |
//! | diagnostics | [`Diagnostic`], [`Span`], [`SourceMap`], [`render_human`], [`DiagnosticReport`] |
//! | vocabulary | [`units`], [`allen`], [`sensed`], [`params`] (Table I), [`did_you_mean`] |

mod check;
mod code;
mod diag;
mod read;
mod suggest;
mod syntax;
mod vocab;

pub use check::program::{
    Binding, Builtin, BuiltinKind, Child, Cmp, CondKind, Condition, Literal, Operand, Param,
    ParamIdx, ParamType, Processor, Program, Relation, Setting, Skill, SkillBody, SkillId,
};
pub use check::{
    CheckReport, Checked, FileReport, Options, RefusalReport, check, check_bytes, check_edited,
    check_path,
};
pub use diag::{
    Code, Diagnostic, DiagnosticReport, FileId, Label, LabelReport, Place, Severity, SourceFile,
    SourceMap, Span, Style, render_human,
};
pub use read::{MAX_FILE_BYTES, ReadError, read_file};
pub use suggest::{closest, did_you_mean};
pub use syntax::{
    Brackets, FormatError, Fragment, Loaded, Reparse, WIDTH, ast, brackets, format,
    format_one_line, load, load_edited, load_limited, load_str, opens_bracket, reload,
};
pub use vocab::{allen, params, sensed, units};

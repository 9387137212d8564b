//! The pest parser generated from the grammar, `skill.pest` beside this file
//! (`grammar/skill.pest` at the repository's top is a link to it, for readers).
//!
//! Its own module, depending on no other, because the parser, the AST builder,
//! the error adapter and the formatter all name its [`Rule`]s.

/// The parser of `skill.pest`; `Rule` is its enum of rules.
#[derive(pest_derive::Parser)]
#[grammar = "syntax/skill.pest"]
pub(super) struct SkillParser;

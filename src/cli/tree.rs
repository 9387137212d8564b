//! `ebt tree FILE`: draw the tree (the paper's Fig. 6) as text or Graphviz, or
//! export it as BehaviorTree.CPP v4 XML.

use std::path::PathBuf;

use clap::ValueEnum;

use super::error::{Exit, Outcome};
use super::load::checked_root;

#[derive(clap::Args, Debug)]
pub(crate) struct TreeArgs {
    /// The skill file to draw.
    file: PathBuf,
    /// The root skill to draw from.
    #[arg(long, value_name = "NAME")]
    skill: Option<String>,
    /// Text for a terminal, Graphviz `dot`, or BehaviorTree.CPP v4 XML (`btcpp`).
    #[arg(long, value_enum, default_value_t = TreeFormat::Ascii)]
    format: TreeFormat,
    /// Levels below this depth are summarised (text format only).
    #[arg(long, value_name = "N", default_value_t = 64)]
    max_depth: usize,
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum TreeFormat {
    Ascii,
    Dot,
    Btcpp,
}

pub(crate) fn run(a: &TreeArgs, limit: u64) -> Outcome {
    let (checked, root) = checked_root(&a.file, &a.skill, limit)?;
    let text = match a.format {
        TreeFormat::Ascii => {
            ebt_report::tree_text(&checked.program, &checked.sources, root, a.max_depth)
        }
        TreeFormat::Dot => ebt_report::tree_dot(&checked.program, &checked.sources, root),
        TreeFormat::Btcpp => ebt_report::tree_btcpp(&checked.program, &checked.sources, root),
    };
    out!("{text}");
    Ok(Exit::Success)
}

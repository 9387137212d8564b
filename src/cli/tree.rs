//! `ebt tree FILE`: draw the tree (the paper's Fig. 6) as text or Graphviz, or
//! export it as BehaviorTree.CPP v4 XML.

use std::path::PathBuf;

use clap::ValueEnum;

use super::error::{Exit, Outcome};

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
    let text = ebt_api::tree(&ebt_api::TreeRequest {
        file: a.file.clone(),
        skill: a.skill.clone(),
        format: match a.format {
            TreeFormat::Ascii => ebt_api::TreeFormat::Ascii,
            TreeFormat::Dot => ebt_api::TreeFormat::Dot,
            TreeFormat::Btcpp => ebt_api::TreeFormat::Btcpp,
        },
        max_depth: a.max_depth,
        max_file_bytes: limit,
    })?;
    out!("{text}");
    Ok(Exit::Success)
}

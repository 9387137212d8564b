//! `ebt tree`: the tree of a skill file drawn (the paper's Fig. 6) or exported.

use std::path::PathBuf;

use crate::error::Error;
use crate::load::checked_root;

/// How the tree is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TreeFormat {
    /// Text for a terminal.
    Ascii,
    /// Graphviz `dot`.
    Dot,
    /// BehaviorTree.CPP v4 XML.
    Btcpp,
}

/// What to draw.
#[derive(Debug, Clone)]
pub struct TreeRequest {
    /// The skill file.
    pub file: PathBuf,
    /// The root skill to draw from, when the file has several candidates.
    pub skill: Option<String>,
    /// How it is drawn.
    pub format: TreeFormat,
    /// Levels below this depth are summarised (text only).
    pub max_depth: usize,
    /// The largest input file read, in bytes.
    pub max_file_bytes: u64,
}

/// The drawing of the tree under the file's root.
pub fn tree(request: &TreeRequest) -> Result<String, Error> {
    let (checked, root) = checked_root(&request.file, &request.skill, request.max_file_bytes)?;
    let (program, sources) = (&checked.program, &checked.sources);
    Ok(match request.format {
        TreeFormat::Ascii => ebt_report::tree_text(program, sources, root, request.max_depth),
        TreeFormat::Dot => ebt_report::tree_dot(program, sources, root),
        TreeFormat::Btcpp => ebt_report::tree_btcpp(program, sources, root),
    })
}

//! The two parsers' verdicts on one text, and what to print when they differ.

use std::cell::RefCell;

use ebt_lang::Code;
use tree_sitter::{Node, Parser};

thread_local! {
    static PARSER: RefCell<Parser> = RefCell::new({
        let mut parser = Parser::new();
        parser
            .set_language(&tree_sitter_ebt::LANGUAGE.into())
            .expect("the generated parser's ABI is supported by the tree-sitter crate");
        parser
    });
}

/// Whether the reference parser refuses `src` with a syntax error; `Err` when
/// the loader refuses the text before pest runs (brackets nested over 64
/// levels), so that pest gives no verdict on the grammar.
pub(crate) fn pest_rejects(src: &str) -> Result<bool, String> {
    let loaded = ebt_lang::load_str("t.skill", src.as_bytes());
    if let Some(d) = loaded.diags.iter().find(|d| d.code == Code::TooDeep) {
        return Err(format!("ebt::{}: {}", d.code, d.message));
    }
    Ok(loaded.diags.iter().any(|d| d.code == Code::Syntax))
}

/// Whether tree-sitter's tree of `src` holds an ERROR or a MISSING node.
pub(crate) fn tree_sitter_rejects(src: &str) -> bool {
    PARSER.with_borrow_mut(|p| {
        let tree = p
            .parse(src, None)
            .expect("a language is set and no timeout");
        tree.root_node().has_error()
    })
}

/// What the two parsers say about one text.
#[derive(Debug, PartialEq, Eq)]
pub(crate) enum Verdict {
    /// Both accept (`false`) or both refuse (`true`).
    Agree(bool),
    /// They differ; both parsers' views.
    Differ(String),
    /// The loader refused the text before pest ran.
    Unjudged(String),
}

/// Both parsers' verdicts on `src`.
pub(crate) fn verdict(src: &str) -> Verdict {
    let pest = match pest_rejects(src) {
        Ok(refused) => refused,
        Err(why) => return Verdict::Unjudged(why),
    };
    if pest == tree_sitter_rejects(src) {
        Verdict::Agree(pest)
    } else {
        Verdict::Differ(explain(src, pest))
    }
}

/// Both parsers' views of `src`, when they disagree.
fn explain(src: &str, pest: bool) -> String {
    let loaded = ebt_lang::load_str("t.skill", src.as_bytes());
    let syntax: Vec<String> = loaded
        .diags
        .iter()
        .filter(|d| d.code == Code::Syntax)
        .map(|d| d.message.clone())
        .collect();
    let (error, sexp) = PARSER.with_borrow_mut(|p| {
        let tree = p.parse(src, None).expect("a language is set");
        let root = tree.root_node();
        (first_error(root).map(describe), root.to_sexp())
    });
    format!(
        "pest {}, tree-sitter {}\n--- text ---\n{src}\n--- pest syntax errors: {syntax:?}\n\
         --- tree-sitter's first error: {error:?}\n--- tree: {sexp}",
        if pest { "refuses" } else { "accepts" },
        if pest { "accepts" } else { "refuses" },
    )
}

fn first_error(node: Node<'_>) -> Option<Node<'_>> {
    if node.is_error() || node.is_missing() {
        return Some(node);
    }
    let mut cursor = node.walk();
    let children: Vec<Node<'_>> = node.children(&mut cursor).collect();
    children.into_iter().find_map(first_error)
}

fn describe(node: Node<'_>) -> String {
    let kind = if node.is_missing() {
        format!("MISSING {}", node.kind())
    } else {
        node.kind().to_string()
    };
    format!("{kind} at bytes {:?}", node.byte_range())
}

/// Counts of the texts both parsers accept and refuse, and every disagreement.
#[derive(Default)]
pub(crate) struct Tally {
    pub(crate) accepted: usize,
    pub(crate) refused: usize,
    pub(crate) no_verdict: Vec<String>,
    pub(crate) disagreements: Vec<String>,
}

impl Tally {
    /// Compares the parsers on one text, named `what` in reports.
    pub(crate) fn check(&mut self, what: &str, src: &str) {
        // A disagreement is kept for `assert_agreement`.
        let _ = self.record(what, verdict(src));
    }

    /// Counts one verdict; `Err` with both parsers' views if they disagree.
    pub(crate) fn record(&mut self, what: &str, verdict: Verdict) -> Result<(), String> {
        match verdict {
            Verdict::Agree(true) => self.refused += 1,
            Verdict::Agree(false) => self.accepted += 1,
            Verdict::Differ(why) => {
                let report = format!("=== {what}: {why}");
                self.disagreements.push(report.clone());
                return Err(report);
            }
            Verdict::Unjudged(why) => self.no_verdict.push(format!("{what}: {why}")),
        }
        Ok(())
    }

    /// Panics with every disagreement, or if fewer than `min` texts were compared.
    pub(crate) fn assert_agreement(&self, min: usize) {
        assert!(
            self.disagreements.is_empty(),
            "the grammars disagree on {} of {} texts:\n{}",
            self.disagreements.len(),
            self.compared() + self.disagreements.len(),
            self.disagreements.join("\n")
        );
        assert!(
            self.compared() >= min,
            "only {} texts compared, expected at least {min}; without a verdict: {:?}",
            self.compared(),
            self.no_verdict
        );
    }

    /// The texts on which both parsers gave the same verdict.
    pub(crate) fn compared(&self) -> usize {
        self.accepted + self.refused
    }
}

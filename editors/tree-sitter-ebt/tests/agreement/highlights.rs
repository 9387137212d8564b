//! `queries/highlights.scm` compiles against the grammar, names what an editor
//! should see in skills/insert.skill, and never gives one node two names.

use std::collections::BTreeMap;

use tree_sitter::{Parser, Query, QueryCursor, StreamingIterator};

use crate::edits::DENSE;
use crate::files::skill_files;

/// Every highlighted text of `src` with the capture names it gets, by position.
fn highlights(src: &str) -> BTreeMap<(usize, usize), (String, Vec<String>)> {
    let language = tree_sitter_ebt::LANGUAGE.into();
    let query = Query::new(&language, tree_sitter_ebt::HIGHLIGHTS_QUERY)
        .unwrap_or_else(|e| panic!("queries/highlights.scm: {e}"));
    let mut parser = Parser::new();
    parser.set_language(&language).expect("a supported ABI");
    let tree = parser.parse(src, None).expect("a language is set");
    assert!(!tree.root_node().has_error(), "{src}");
    let mut cursor = QueryCursor::new();
    let mut captures = cursor.captures(&query, tree.root_node(), src.as_bytes());
    let mut out: BTreeMap<(usize, usize), (String, Vec<String>)> = BTreeMap::new();
    while let Some((m, i)) = captures.next() {
        let c = m.captures()[*i];
        let name = query.capture_names()[c.index as usize];
        if name.starts_with('_') {
            continue;
        }
        let range = c.node.byte_range();
        let entry = out
            .entry((range.start, range.end))
            .or_insert_with(|| (src[range].to_string(), Vec::new()));
        if !entry.1.iter().any(|n| n == name) {
            entry.1.push(name.to_string());
        }
    }
    out
}

/// The names `text` gets, wherever it occurs in `src`; panics if it never does.
fn names_of(h: &BTreeMap<(usize, usize), (String, Vec<String>)>, text: &str) -> Vec<String> {
    let mut names: Vec<String> = h
        .values()
        .filter(|(t, _)| t == text)
        .flat_map(|(_, n)| n.clone())
        .collect();
    names.sort();
    names.dedup();
    assert!(!names.is_empty(), "`{text}` is not highlighted");
    names
}

#[test]
fn insert_skill_is_highlighted_as_an_editor_should() {
    let files = skill_files("skills");
    let (_, src) = files
        .iter()
        .find(|(n, _)| n.ends_with("/insert.skill"))
        .expect("skills/insert.skill exists");
    let h = highlights(src);
    for (text, want) in [
        ("skill", "keyword"),
        ("params", "keyword"),
        ("insert_piston", "function"),
        ("Insert", "type"),
        ("Gripper", "type"),
        ("isGrounded", "function.builtin"),
        ("relation", "function.builtin"),
        ("dx", "constant.builtin"),
        ("dz", "constant.builtin"),
        ("ForceNorm", "property"),
        (">", "operator"),
        ("Serial*", "function.builtin"),
        ("Parallel", "function.builtin"),
        ("ConfigMotion", "function.builtin"),
        ("behaviours", "function"),
        ("x_g", "variable.parameter"),
        ("800", "number"),
        ("-80", "number"),
        ("N/m", "type.builtin"),
        ("deg", "type.builtin"),
        ("true", "constant.builtin"),
        ("{", "punctuation.bracket"),
        (":", "punctuation.delimiter"),
    ] {
        assert_eq!(names_of(&h, text), [want], "`{text}`");
    }
    let comments = h.values().filter(|(_, n)| n == &["comment"]).count();
    assert!(comments >= 10, "{comments} comments highlighted");
}

#[test]
fn no_node_gets_two_names() {
    let files = skill_files("skills");
    for (name, src) in files
        .iter()
        .map(|(n, s)| (n.as_str(), s.as_str()))
        .chain([("dense", DENSE)])
    {
        for ((start, end), (text, names)) in highlights(src) {
            assert_eq!(names.len(), 1, "{name} {start}..{end} `{text}`: {names:?}");
        }
    }
}

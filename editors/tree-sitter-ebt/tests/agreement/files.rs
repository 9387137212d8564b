//! Every skill text of the repository: `skills/`, the documented examples, the
//! diagnostic corpus and the fuzz regressions.

use std::path::{Path, PathBuf};

use crate::oracle::{Tally, Verdict, verdict};

/// The repository's root.
pub(crate) fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The `.skill` files of `dir` (relative to the root), sorted; panics if the
/// directory is missing or holds none.
pub(crate) fn skill_files(dir: &str) -> Vec<(String, String)> {
    let path = root().join(dir);
    let entries =
        std::fs::read_dir(&path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    let mut files: Vec<PathBuf> = entries
        .map(|e| e.expect("a directory entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "skill"))
        .collect();
    files.sort();
    assert!(!files.is_empty(), "{} holds no .skill file", path.display());
    files
        .into_iter()
        .map(|p| {
            let text = std::fs::read_to_string(&p)
                .unwrap_or_else(|e| panic!("cannot read {}: {e}", p.display()));
            (
                format!("{dir}/{}", p.file_name().unwrap().to_string_lossy()),
                text,
            )
        })
        .collect()
}

/// A fenced block of a Markdown file.
pub(crate) struct Block {
    pub(crate) info: String,
    pub(crate) body: String,
    pub(crate) place: String,
}

/// The fenced blocks of one Markdown file, found as tests/integration/docs.rs finds them.
fn blocks_of(path: &Path) -> Vec<Block> {
    let text = std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    let name = path.file_name().unwrap().to_string_lossy().into_owned();
    let mut out = Vec::new();
    let mut open: Option<Block> = None;
    for (i, line) in text.lines().enumerate() {
        if let Some(info) = line.strip_prefix("```") {
            match open.take() {
                Some(b) => out.push(b),
                None => {
                    open = Some(Block {
                        info: info.trim().to_string(),
                        body: String::new(),
                        place: format!("{name}:{}", i + 1),
                    });
                }
            }
        } else if let Some(b) = &mut open {
            b.body.push_str(line);
            b.body.push('\n');
        }
    }
    assert!(open.is_none(), "{name}: a code block is not closed");
    out
}

/// The ```skill and ```skill,invalid blocks of `docs/*.md` and `README.md`.
pub(crate) fn skill_blocks() -> Vec<Block> {
    let docs = root().join("docs");
    let mut paths: Vec<PathBuf> = std::fs::read_dir(&docs)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", docs.display()))
        .map(|e| e.expect("a directory entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    assert!(!paths.is_empty(), "{} holds no .md file", docs.display());
    paths.sort();
    paths.push(root().join("README.md"));
    let blocks: Vec<Block> = paths
        .iter()
        .flat_map(|p| blocks_of(p))
        .filter(|b| b.info == "skill" || b.info == "skill,invalid")
        .collect();
    assert!(
        !blocks.is_empty(),
        "no ```skill block in docs/ or README.md"
    );
    blocks
}

fn tally(files: &[(String, String)]) -> Tally {
    let mut tally = Tally::default();
    for (name, text) in files {
        tally.check(name, text);
    }
    tally
}

#[test]
fn the_shipped_skills_parse_in_both() {
    let files = skill_files("skills");
    let t = tally(&files);
    t.assert_agreement(files.len());
    assert_eq!(t.refused, 0, "a file of skills/ has a syntax error");
}

#[test]
fn the_documented_examples_get_one_verdict() {
    let blocks = skill_blocks();
    let mut t = Tally::default();
    for b in &blocks {
        t.check(&b.place, &b.body);
        // A valid example has no syntax error; an invalid one may have any error.
        if b.info == "skill" {
            assert_eq!(verdict(&b.body), Verdict::Agree(false), "{}", b.place);
        }
    }
    t.assert_agreement(blocks.len());
}

#[test]
fn the_diagnostic_corpus_gets_one_verdict() {
    let files = skill_files("tests/integration/corpus");
    let t = tally(&files);
    t.assert_agreement(files.len());
    // The corpus holds files with syntax errors and files with only semantic ones.
    assert!(
        t.refused >= 1 && t.accepted >= 1,
        "refused {}, accepted {}",
        t.refused,
        t.accepted
    );
    for (name, text) in &files {
        if name.contains("/syntax_") {
            assert_eq!(verdict(text), Verdict::Agree(true), "{name}");
        }
    }
}

#[test]
fn the_fuzz_regressions_get_one_verdict() {
    let files = skill_files("tests/integration/regressions");
    tally(&files).assert_agreement(files.len());
}

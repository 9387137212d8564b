//! Running the real binary.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The project's root: tests refer to `skills/` and `tests/integration/corpus/` from it.
pub(crate) fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The result of one run of `ebt`.
pub(crate) struct Run {
    pub code: i32,
    pub stdout: String,
    pub stderr: String,
}

/// Runs `ebt ARGS` in `dir`, without colour, and waits for it.
pub(crate) fn ebt_in(dir: &Path, args: &[&str]) -> Run {
    let out: Output = Command::new(env!("CARGO_BIN_EXE_ebt"))
        .args(args)
        .current_dir(dir)
        .env("NO_COLOR", "1")
        .output()
        .expect("the ebt binary runs");
    Run {
        code: out
            .status
            .code()
            .expect("ebt exits with a code, not a signal"),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

/// Runs `ebt ARGS` from the project's root.
pub(crate) fn ebt(args: &[&str]) -> Run {
    ebt_in(&root(), args)
}

/// Runs `ebt ARGS` (a `--format json` command) from the project's root: its exit
/// code and its JSON document. Invalid input (exit 2) fails the test.
pub(crate) fn ebt_json(args: &[&str]) -> (i32, serde_json::Value) {
    let r = ebt(args);
    assert_ne!(r.code, 2, "ebt {}: {}", args.join(" "), r.stderr);
    let doc = serde_json::from_str(&r.stdout)
        .unwrap_or_else(|e| panic!("ebt {}: {e}\n{}", args.join(" "), r.stdout));
    (r.code, doc)
}

/// A diagnostic's text as one line: the wrapping and miette's margins undone, so a
/// test can look for a phrase that a long path pushed over a line break.
pub(crate) fn unwrapped(text: &str) -> String {
    text.split_whitespace()
        .filter(|w| *w != "│")
        .collect::<Vec<_>>()
        .join(" ")
}

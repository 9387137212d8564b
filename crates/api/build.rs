//! The build's identity, `EBT_BUILD`: the package version and the git commit of the
//! checkout (`0.1.0 (abc123def456)`, `-dirty` when the work tree differs from it), so a
//! sweep's identity and `ebt --version` tell builds of one version number apart.
//! Without git (a `cargo package` tarball, no `git` installed) it is the version alone.

use std::path::{Path, PathBuf};
use std::process::Command;

fn main() {
    let version = std::env::var("CARGO_PKG_VERSION").unwrap_or_default();
    let dir = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").unwrap_or_default());
    let build = match commit(&dir) {
        Some(commit) => format!("{version} ({commit})"),
        None => version,
    };
    println!("cargo:rustc-env=EBT_BUILD={build}");
}

/// `git` in `dir`, its output trimmed, if it succeeds.
fn git(dir: &Path, args: &[&str]) -> Option<String> {
    let out = Command::new("git")
        .args(args)
        .current_dir(dir)
        .output()
        .ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_owned())
}

/// The short commit of the checkout `dir` is in, `-dirty` if its work tree differs;
/// with the files to watch for a new one printed for cargo.
fn commit(dir: &Path) -> Option<String> {
    // A packaged crate sits inside the checkout it was packaged from (target/package):
    // its sources are the tarball's, not that checkout's commit.
    if dir.join(".cargo_vcs_info.json").exists() {
        return None;
    }
    let head = git(dir, &["rev-parse", "--short=12", "HEAD"])?;
    // A commit, a checkout of another branch, a staged change: rebuild with the new name.
    let mut watched = vec![git(dir, &["rev-parse", "--git-path", "HEAD"])?];
    watched.extend(git(dir, &["rev-parse", "--git-path", "index"]));
    watched.extend(git(dir, &["rev-parse", "--git-path", "packed-refs"]));
    if let Some(branch) = git(dir, &["symbolic-ref", "-q", "HEAD"]) {
        watched.extend(git(dir, &["rev-parse", "--git-path", &branch]));
    }
    // An edit to the code makes the tree dirty: watch the sources, not the docs.
    if let Some(top) = git(dir, &["rev-parse", "--show-toplevel"]) {
        let top = PathBuf::from(top);
        watched.extend(
            ["crates", "src", "Cargo.toml", "Cargo.lock"]
                .map(|p| top.join(p).display().to_string()),
        );
    }
    for path in watched {
        // `--git-path` is relative to `dir` unless the git directory is elsewhere.
        println!("cargo:rerun-if-changed={}", dir.join(path).display());
    }
    let clean = Command::new("git")
        .args(["diff-index", "--quiet", "HEAD", "--"])
        .current_dir(dir)
        .status()
        .ok()?;
    Some(if clean.success() {
        head
    } else {
        format!("{head}-dirty")
    })
}

//! The layering of docs/architecture.md, kept true: each crate depends only on
//! the layers below it (the modules inside a crate: `modules.rs`), and no source
//! file is over 600 lines.

use crate::binary::root;

/// The layer crates, bottom first.
const LAYERS: [&str; 9] = [
    "lang",
    "motion",
    "world",
    "exec",
    "sim",
    "enumerate",
    "report",
    "lsp",
    "api",
];

/// What each crate may depend on: the crates drawn below it in docs/architecture.md.
const BELOW: [(&str, &[&str]); 9] = [
    ("lang", &[]),
    ("motion", &["lang"]),
    ("world", &["lang", "motion"]),
    ("exec", &["lang", "motion", "world"]),
    ("sim", &["lang", "world", "motion", "exec"]),
    ("enumerate", &["lang", "world", "motion", "exec"]),
    ("report", &["lang", "world", "motion", "exec", "sim"]),
    ("lsp", &["lang", "world", "exec"]),
    (
        "api",
        &[
            "lang",
            "world",
            "motion",
            "exec",
            "sim",
            "enumerate",
            "report",
        ],
    ),
];

#[test]
fn every_crate_has_a_layer() {
    for e in std::fs::read_dir(root().join("crates")).unwrap() {
        let name = e.unwrap().file_name().to_string_lossy().into_owned();
        assert!(
            LAYERS.contains(&name.as_str()) && BELOW.iter().any(|(n, _)| *n == name),
            "crates/{name} is not drawn in the layering (LAYERS and BELOW here, docs/architecture.md)"
        );
    }
}

#[test]
fn crates_depend_only_on_lower_layers() {
    for (name, below) in BELOW {
        let manifest =
            std::fs::read_to_string(root().join(format!("crates/{name}/Cargo.toml"))).unwrap();
        for line in manifest.lines() {
            let Some(dep) = line.trim().strip_prefix("ebt-") else {
                continue;
            };
            let dep = dep.split(['.', ' ', '=']).next().unwrap();
            assert!(
                below.contains(&dep),
                "ebt-{name} depends on ebt-{dep}, which is not drawn below it"
            );
        }
    }
}

#[test]
fn no_source_file_is_over_600_lines() {
    let mut stack = vec![root().join("crates"), root().join("src")];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                let lines = std::fs::read_to_string(&p).unwrap().lines().count();
                assert!(lines <= 600, "{} has {lines} lines", p.display());
            }
        }
    }
}

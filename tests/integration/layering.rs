//! The layering of docs/architecture.md, kept true: each crate depends only on
//! the layers below it (the modules inside a crate: `modules.rs`), and no source
//! file is over 600 lines.

use crate::binary::root;

/// The layer crates, bottom first.
const LAYERS: [&str; 10] = [
    "lang",
    "motion",
    "world",
    "exec",
    "sim",
    "enumerate",
    "report",
    "ros2",
    "lsp",
    "api",
];

/// What each crate may depend on: the crates drawn below it in docs/architecture.md.
const BELOW: [(&str, &[&str]); 10] = [
    ("lang", &[]),
    ("motion", &["lang"]),
    ("world", &["lang", "motion"]),
    ("exec", &["lang", "motion", "world"]),
    ("sim", &["lang", "world", "motion", "exec"]),
    ("enumerate", &["lang", "world", "motion", "exec"]),
    ("report", &["lang", "world", "motion", "exec", "sim"]),
    ("ros2", &["world", "motion", "exec", "sim"]),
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
            "ros2",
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

/// The Python bindings sit beside the binary, over the same library: they call
/// ebt-api, and may name the library's types, never the binary's code.
#[test]
fn the_python_package_is_over_the_library() {
    let manifest = std::fs::read_to_string(root().join("python/Cargo.toml")).unwrap();
    let deps: Vec<&str> = manifest
        .lines()
        .filter_map(|l| l.trim().strip_prefix("ebt-"))
        .map(|d| d.split(['.', ' ', '=']).next().unwrap())
        .collect();
    assert!(deps.contains(&"api"), "ebt-python does not call ebt-api");
    for dep in deps {
        assert!(
            LAYERS.contains(&dep) && dep != "lsp",
            "ebt-python depends on ebt-{dep}, which is not a library layer it converts"
        );
    }
}

#[test]
fn no_source_file_is_over_600_lines() {
    let mut stack = vec![
        root().join("crates"),
        root().join("src"),
        root().join("python/src"),
    ];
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

/// `cargo package` takes only the crate's own folder: the grammar pest reads must be
/// inside ebt-lang, and the top-level `grammar/skill.pest` readers open is that file.
#[test]
fn the_grammar_is_inside_its_crate() {
    let src = root().join("crates/lang/src/syntax");
    let attr = std::fs::read_to_string(src.join("grammar.rs")).unwrap();
    let path = attr
        .split("#[grammar = \"")
        .nth(1)
        .and_then(|rest| rest.split('"').next())
        .expect("grammar.rs names its grammar");
    // pest_derive resolves the path from the crate's `src/`.
    let file = root().join("crates/lang/src").join(path);
    let lang = root().join("crates/lang").canonicalize().unwrap();
    let real = file.canonicalize().unwrap();
    assert!(
        real.starts_with(&lang),
        "{} is outside ebt-lang",
        real.display()
    );
    let top = root().join("grammar/skill.pest").canonicalize().unwrap();
    assert_eq!(top, real, "grammar/skill.pest is not the crate's grammar");
}

//! The layering of docs/architecture.md, kept true: each crate depends only on
//! the layers below it, and inside a crate no two modules import each other
//! (directly or through others).

use std::collections::{BTreeMap, BTreeSet};

use crate::binary::root;

/// The layer crates, bottom first.
const LAYERS: [&str; 8] = [
    "lang",
    "motion",
    "world",
    "exec",
    "sim",
    "enumerate",
    "report",
    "lsp",
];

/// What each crate may depend on: the crates drawn below it in docs/architecture.md.
const BELOW: [(&str, &[&str]); 8] = [
    ("lang", &[]),
    ("motion", &["lang"]),
    ("world", &["lang", "motion"]),
    ("exec", &["lang", "motion", "world"]),
    ("sim", &["lang", "world", "motion", "exec"]),
    ("enumerate", &["lang", "world", "motion", "exec"]),
    ("report", &["lang", "world", "motion", "exec", "sim"]),
    ("lsp", &["lang", "world", "exec"]),
];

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

/// `crate::m` references of each top-level module of a crate's `src/`.
fn module_graph(src: &std::path::Path) -> BTreeMap<String, BTreeSet<String>> {
    let mut files = Vec::new();
    let mut stack = vec![src.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                files.push(p);
            }
        }
    }
    let top = |p: &std::path::Path| {
        let rel = p.strip_prefix(src).unwrap();
        let first = rel
            .components()
            .next()
            .unwrap()
            .as_os_str()
            .to_string_lossy()
            .into_owned();
        first.trim_end_matches(".rs").to_string()
    };
    let modules: BTreeSet<String> = files.iter().map(|p| top(p)).collect();
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for p in &files {
        let from = top(p);
        if from == "lib" || from == "main" {
            continue;
        }
        let text = std::fs::read_to_string(p).unwrap();
        // A file directly in the folder names its siblings `super::` too (`src/cli`).
        let direct = p.parent() == Some(src);
        let prefixes: &[&str] = if direct {
            &["crate::", "super::"]
        } else {
            &["crate::"]
        };
        for (i, prefix) in prefixes
            .iter()
            .flat_map(|pre| text.match_indices(pre).map(move |(i, _)| (i, *pre)))
        {
            let rest = &text[i + prefix.len()..];
            let names: Vec<&str> = if let Some(group) = rest.strip_prefix('{') {
                group[..group.find('}').unwrap_or(0)]
                    .split(',')
                    .map(|n| n.trim().split("::").next().unwrap_or(""))
                    .collect()
            } else {
                vec![
                    rest.split(|c: char| !(c.is_alphanumeric() || c == '_'))
                        .next()
                        .unwrap(),
                ]
            };
            for n in names {
                if modules.contains(n) && n != from {
                    graph.entry(from.clone()).or_default().insert(n.to_string());
                }
            }
        }
    }
    graph
}

#[test]
fn no_module_imports_itself_through_others() {
    let mut dirs: Vec<_> = LAYERS
        .iter()
        .map(|l| root().join(format!("crates/{l}/src")))
        .collect();
    dirs.push(root().join("src/cli"));
    for dir in dirs {
        let graph = module_graph(&dir);
        // Depth-first search for a back edge.
        fn visit(
            n: &str,
            g: &BTreeMap<String, BTreeSet<String>>,
            path: &mut Vec<String>,
            done: &mut BTreeSet<String>,
        ) -> Option<Vec<String>> {
            if let Some(at) = path.iter().position(|p| p == n) {
                return Some(path[at..].to_vec());
            }
            if done.contains(n) {
                return None;
            }
            path.push(n.to_string());
            for m in g.get(n).into_iter().flatten() {
                if let Some(cycle) = visit(m, g, path, done) {
                    return Some(cycle);
                }
            }
            path.pop();
            done.insert(n.to_string());
            None
        }
        let mut done = BTreeSet::new();
        for n in graph.keys() {
            let cycle = visit(n, &graph, &mut Vec::new(), &mut done);
            assert!(
                cycle.is_none(),
                "{}: modules import each other: {cycle:?}",
                dir.display()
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

//! Every module of every crate, as docs/architecture.md promises: no two modules
//! import each other, directly or through others, and the file table names every
//! source file.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use crate::binary::root;

/// The source folders: each layer crate's `src/`, and the binary's.
fn source_dirs() -> Vec<(String, PathBuf)> {
    let mut dirs: Vec<(String, PathBuf)> = std::fs::read_dir(root().join("crates"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.join("src").is_dir())
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (format!("ebt-{name}"), p.join("src"))
        })
        .collect();
    dirs.push(("ebt".into(), root().join("src")));
    dirs.push(("ebt-python".into(), root().join("python/src")));
    dirs.sort();
    dirs
}

/// Every `.rs` file under `dir`, with its module path (`syntax::format::rules`; the
/// crate root is the empty path).
fn modules(dir: &Path) -> BTreeMap<Vec<String>, PathBuf> {
    let mut out = BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                let rel = p.strip_prefix(dir).unwrap().with_extension("");
                let mut path: Vec<String> = rel
                    .components()
                    .map(|c| c.as_os_str().to_string_lossy().into_owned())
                    .collect();
                if matches!(
                    path.last().map(String::as_str),
                    Some("mod" | "lib" | "main")
                ) {
                    path.pop();
                }
                out.insert(path, p);
            }
        }
    }
    out
}

/// The text without `//` comments (doc links name modules without importing them).
fn code_of(text: &str) -> String {
    text.lines()
        .map(|l| match l.find("//") {
            Some(i) if !l[..i].contains('"') => &l[..i],
            _ => l,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// The paths `text` names after `crate::`, `super::` or `self::`, from `module`,
/// as absolute segment lists (brace groups expanded one level deep per brace).
fn references(text: &str, module: &[String]) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    for prefix in ["crate::", "super::", "self::"] {
        for (i, _) in text.match_indices(prefix) {
            let before = text[..i].chars().next_back();
            if before.is_some_and(|c| c.is_alphanumeric() || c == '_' || c == ':') {
                continue;
            }
            let mut base: Vec<String> = match prefix {
                "crate::" => Vec::new(),
                "super::" => module[..module.len().saturating_sub(1)].to_vec(),
                _ => module.to_vec(),
            };
            let mut rest = &text[i + prefix.len()..];
            while let Some(r) = rest.strip_prefix("super::") {
                base.pop();
                rest = r;
            }
            expand(rest, &base, &mut out);
        }
    }
    out
}

/// Adds the paths of a `use` tail (`a::b`, `a::{b, c::d}`) under `base`.
fn expand(rest: &str, base: &[String], out: &mut Vec<Vec<String>>) {
    let mut path = base.to_vec();
    let mut rest = rest;
    loop {
        let name: String = rest
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect();
        if let Some(group) = rest.strip_prefix('{') {
            let mut depth = 1;
            let end = group
                .char_indices()
                .find(|&(_, c)| {
                    depth += match c {
                        '{' => 1,
                        '}' => -1,
                        _ => 0,
                    };
                    depth == 0
                })
                .map_or(group.len(), |(i, _)| i);
            let mut level = 0;
            let mut start = 0;
            let inner = &group[..end];
            for (i, c) in inner.char_indices().chain([(inner.len(), ',')]) {
                match c {
                    '{' => level += 1,
                    '}' => level -= 1,
                    ',' if level == 0 => {
                        expand(inner[start..i].trim(), &path, out);
                        start = i + 1;
                    }
                    _ => {}
                }
            }
            return;
        }
        if name.is_empty() || name == "self" {
            break;
        }
        path.push(name.clone());
        rest = &rest[name.len()..];
        if rest.trim_start().starts_with("as ") {
            break;
        }
        match rest.strip_prefix("::") {
            Some(r) => rest = r,
            None => break,
        }
    }
    out.push(path);
}

/// What each module re-exports (`pub use a::B;`, `pub(crate) use b::{C as D};`): the
/// name it offers, and the absolute path of what the name is.
type Reexports = BTreeMap<(Vec<String>, String), Vec<String>>;

fn reexports(mods: &BTreeMap<Vec<String>, PathBuf>) -> Reexports {
    let mut out = Reexports::new();
    for (m, file) in mods {
        let code = code_of(&std::fs::read_to_string(file).unwrap());
        for stmt in code.split(';') {
            let stmt = stmt.trim();
            let Some(body) = ["pub use ", "pub(crate) use ", "pub(super) use "]
                .iter()
                .find_map(|p| stmt.strip_prefix(p))
            else {
                continue;
            };
            let mut paths = Vec::new();
            let mut names = Vec::new();
            for item in use_items(body) {
                let (path, alias) = match item.split_once(" as ") {
                    Some((p, a)) => (p.trim().to_string(), Some(a.trim().to_string())),
                    None => (item.trim().to_string(), None),
                };
                paths.push(path.clone());
                names.push(alias.unwrap_or_else(|| path.rsplit("::").next().unwrap().to_string()));
            }
            for (path, name) in paths.iter().zip(names) {
                let segs: Vec<&str> = path.split("::").collect();
                let mut abs: Vec<String> = match segs[0] {
                    "crate" => Vec::new(),
                    "super" => m[..m.len().saturating_sub(1)].to_vec(),
                    "self" => m.clone(),
                    _ => {
                        let mut child = m.clone();
                        child.push(segs[0].to_string());
                        if !mods.contains_key(&child) {
                            continue; // another crate's item
                        }
                        m.clone()
                    }
                };
                let skip = usize::from(matches!(segs[0], "crate" | "super" | "self"));
                abs.extend(segs[skip..].iter().map(ToString::to_string));
                out.insert((m.clone(), name), abs);
            }
        }
    }
    out
}

/// The items of a `use` tree, each as one path (`a::{b, c::d}` → `a::b`, `a::c::d`).
fn use_items(body: &str) -> Vec<String> {
    let body = body.trim();
    let Some(open) = body.find('{') else {
        return vec![body.to_string()];
    };
    let head = &body[..open];
    let inner = &body[open + 1..body.rfind('}').unwrap_or(body.len())];
    let (mut level, mut start, mut out) = (0, 0, Vec::new());
    for (i, c) in inner.char_indices().chain([(inner.len(), ',')]) {
        match c {
            '{' => level += 1,
            '}' => level -= 1,
            ',' if level == 0 => {
                let part = inner[start..i].trim();
                if !part.is_empty() && part != "self" {
                    out.extend(use_items(&format!("{head}{part}")));
                }
                start = i + 1;
            }
            _ => {}
        }
    }
    out
}

/// The module a path names: its longest module prefix, following re-exports.
fn resolve(r: &[String], mods: &BTreeMap<Vec<String>, PathBuf>, re: &Reexports) -> Vec<String> {
    let mut r = r.to_vec();
    for _ in 0..16 {
        let n = (0..=r.len())
            .rev()
            .find(|&n| mods.contains_key(&r[..n]))
            .unwrap_or(0);
        let Some(target) = r
            .get(n)
            .and_then(|next| re.get(&(r[..n].to_vec(), next.clone())))
        else {
            return r[..n].to_vec();
        };
        r = target.iter().chain(&r[n + 1..]).cloned().collect();
    }
    Vec::new()
}

/// Module → the modules it imports: each reference resolved to the module that
/// defines what it names. A module naming its own ancestors (`super::X`, the parent's
/// items) is not an import: the parent is the namespace it lives in.
fn graph(mods: &BTreeMap<Vec<String>, PathBuf>) -> BTreeMap<Vec<String>, BTreeSet<Vec<String>>> {
    let re = reexports(mods);
    let mut g: BTreeMap<Vec<String>, BTreeSet<Vec<String>>> = BTreeMap::new();
    for (m, file) in mods {
        let code = code_of(&std::fs::read_to_string(file).unwrap());
        for r in references(&code, m) {
            let target = resolve(&r, mods, &re);
            if target.is_empty() || target == *m || m.starts_with(&target) {
                continue;
            }
            g.entry(m.clone()).or_default().insert(target);
        }
    }
    g
}

/// The same graph with each folder's files as one module (the crate's top level).
fn top_level(
    g: &BTreeMap<Vec<String>, BTreeSet<Vec<String>>>,
) -> BTreeMap<Vec<String>, BTreeSet<Vec<String>>> {
    let top = |m: &Vec<String>| m[..1.min(m.len())].to_vec();
    let mut t: BTreeMap<Vec<String>, BTreeSet<Vec<String>>> = BTreeMap::new();
    for (from, tos) in g {
        for to in tos {
            if top(from) != top(to) && !top(from).is_empty() && !top(to).is_empty() {
                t.entry(top(from)).or_default().insert(top(to));
            }
        }
    }
    t
}

/// A cycle of `g`, if it has one.
fn cycle(g: &BTreeMap<Vec<String>, BTreeSet<Vec<String>>>) -> Option<Vec<String>> {
    let mut done = BTreeSet::new();
    for start in g.keys() {
        // Iterative depth-first search; `path` is the chain from `start`.
        let mut path: Vec<(Vec<String>, Vec<Vec<String>>)> = Vec::new();
        if done.contains(start) {
            continue;
        }
        path.push((start.clone(), g[start].iter().cloned().collect()));
        while let Some((node, next)) = path.last_mut() {
            let Some(m) = next.pop() else {
                done.insert(node.clone());
                path.pop();
                continue;
            };
            if let Some(at) = path.iter().position(|(n, _)| *n == m) {
                return Some(path[at..].iter().map(|(n, _)| n.join("::")).collect());
            }
            if !done.contains(&m) {
                let kids = g
                    .get(&m)
                    .map(|s| s.iter().cloned().collect())
                    .unwrap_or_default();
                path.push((m, kids));
            }
        }
    }
    None
}

#[test]
fn no_two_modules_of_any_crate_import_each_other() {
    let (mut modules_total, mut imports_total) = (0, 0);
    for (name, dir) in source_dirs() {
        let mods = modules(&dir);
        let g = graph(&mods);
        modules_total += mods.len();
        imports_total += g.values().map(BTreeSet::len).sum::<usize>();
        assert_eq!(
            cycle(&g),
            None,
            "{name}: these modules import each other in a circle"
        );
        assert_eq!(
            cycle(&top_level(&g)),
            None,
            "{name}: these top-level modules (folders) import each other in a circle"
        );
    }
    eprintln!("{modules_total} modules, {imports_total} imports between them, no circle");
}

#[test]
fn the_cycle_search_finds_a_circle() {
    let m = |s: &str| vec![s.to_string()];
    let mut g = BTreeMap::new();
    g.insert(m("a"), BTreeSet::from([m("b")]));
    g.insert(m("b"), BTreeSet::from([m("c")]));
    g.insert(m("c"), BTreeSet::from([m("a")]));
    assert_eq!(cycle(&g), Some(vec!["a".into(), "b".into(), "c".into()]));
    g.insert(m("c"), BTreeSet::new());
    assert_eq!(cycle(&g), None);
    let refs = references("use super::{x::{A, B}, y};", &["p".into(), "q".into()]);
    assert_eq!(
        refs,
        vec![vec!["p", "x", "A"], vec!["p", "x", "B"], vec!["p", "y"]]
    );
}

#[test]
fn the_architecture_file_table_names_every_source_file() {
    let doc = std::fs::read_to_string(root().join("docs/architecture.md")).unwrap();
    for (name, dir) in source_dirs() {
        let row = doc
            .lines()
            .find(|l| l.starts_with(&format!("| `{name}` |")))
            .unwrap_or_else(|| panic!("docs/architecture.md has no row for `{name}`"));
        for (m, file) in modules(&dir) {
            let f = file.file_name().unwrap().to_string_lossy().into_owned();
            let named = match f.as_str() {
                "lib.rs" | "main.rs" => continue,
                // A folder's module is named by the folder.
                "mod.rs" => format!("{}/", m.last().unwrap()),
                _ => f.clone(),
            };
            assert!(
                row.contains(&format!("`{named}")),
                "docs/architecture.md's row for `{name}` does not name {}",
                file.strip_prefix(root()).unwrap().display()
            );
        }
    }
}

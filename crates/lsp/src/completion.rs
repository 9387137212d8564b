//! Completion from the text before the cursor: the innermost open bracket and
//! the word before it say where the cursor is (a processor, a condition, a
//! ConfigMotion argument, a child, a property, a label); the names come from
//! the language's vocabulary, the checked program and the world.

use ebt_lang::{allen, params, sensed};
use lsp_types::{CompletionItem, CompletionItemKind};

use crate::analysis::Analysis;

/// Where the cursor is, as far as completion cares.
#[derive(Debug, PartialEq)]
enum Place {
    TopLevel,
    Body,
    Processor,
    Params { after_colon: bool },
    Conditions,
    CondArgs,
    Children,
    ConfigArgs,
    Access,
    Label { ty: String },
    Other,
}

/// The innermost unclosed bracket before `offset` and the word written before it.
fn place(text: &str, offset: usize) -> Place {
    let b = &text.as_bytes()[..offset.min(text.len())];
    let mut open: Vec<usize> = Vec::new();
    let mut scan = ebt_lang::brackets(b, 0);
    for (i, c) in scan.by_ref() {
        if ebt_lang::opens_bracket(c) {
            open.push(i);
        } else {
            open.pop();
        }
    }
    let in_string = scan.open_string();
    let line_start = text[..offset].rfind('\n').map_or(0, |n| n + 1);
    let line = text[line_start..offset].trim_start();
    if line.starts_with("processor")
        && line.contains(':')
        && open.last().is_none_or(|&o| o < line_start)
    {
        return Place::Processor;
    }
    let Some(&o) = open.last() else {
        return Place::TopLevel;
    };
    let before = word_before(text, o);
    match (b[o], before) {
        (b'(', _) if in_string.is_some() => Place::Label {
            ty: before.to_string(),
        },
        (b'{', "children") => Place::Children,
        (b'{', "pre" | "post") => Place::Conditions,
        (b'{', "params") => Place::Params {
            after_colon: text[o..offset]
                .rsplit([',', '\n', '{'])
                .next()
                .is_some_and(|s| s.contains(':')),
        },
        (b'{', _) => Place::Body,
        (b'(', "ConfigMotion") => Place::ConfigArgs,
        (b'(', "isType" | "isGrounded" | "hasProperty" | "property" | "relation") => {
            Place::CondArgs
        }
        (b'[', w) if !w.is_empty() => Place::Access,
        _ => Place::Other,
    }
}

/// The identifier just before `at`, past blanks.
fn word_before(text: &str, at: usize) -> &str {
    let head = text[..at].trim_end();
    let start = head
        .rfind(|c: char| !(c.is_alphanumeric() || c == '_'))
        .map_or(0, |i| i + 1);
    &head[start..]
}

fn item(
    label: impl Into<String>,
    kind: CompletionItemKind,
    detail: impl Into<String>,
) -> CompletionItem {
    CompletionItem {
        label: label.into(),
        kind: Some(kind),
        detail: Some(detail.into()),
        ..Default::default()
    }
}

const PROCESSORS: [(&str, &str); 10] = [
    ("Serial", "reactive sequence"),
    ("Serial*", "sequence with memory"),
    ("Selector", "reactive selector"),
    ("Selector*", "selector with memory"),
    ("Parallel", "the paper's cooperative parallel"),
    ("ParallelFf", "fails on the first failure"),
    ("ParallelFs", "succeeds on the first success"),
    ("NoFail()", "NoFail(p): failure turned into success"),
    ("RetryOnFail()", "RetryOnFail(p, n): up to n tries"),
    ("Timeout()", "Timeout(p, d): fails once d has passed"),
];

const CONDITIONS: [(&str, &str); 5] = [
    ("isType", "isType(x, T)"),
    ("isGrounded", "isGrounded(x)"),
    ("hasProperty", "hasProperty(x, P)"),
    ("property", "property(OP x[P] value)"),
    ("relation", "relation(a, R, b)"),
];

const FIELDS: [&str; 6] = ["params", "pre", "post", "processor", "children", "exec"];

/// The completions at `offset` of the document.
pub(crate) fn items(text: &str, offset: usize, a: &Analysis) -> Vec<CompletionItem> {
    use CompletionItemKind as K;
    let program = &a.checked.program;
    let params_here = || {
        a.ast
            .decls
            .iter()
            .find(|d| d.span().range().contains(&offset))
            .map(|d| {
                d.params
                    .iter()
                    .map(|p| item(p.name.text.as_str(), K::VARIABLE, "parameter"))
                    .collect::<Vec<_>>()
            })
            .unwrap_or_default()
    };
    match place(text, offset) {
        Place::TopLevel => ["skill", "primitive", "use", "library"]
            .map(|k| item(k, K::KEYWORD, "declaration"))
            .to_vec(),
        Place::Body => FIELDS.map(|k| item(k, K::KEYWORD, "field")).to_vec(),
        Place::Processor => PROCESSORS
            .iter()
            .map(|(n, d)| item(*n, K::FUNCTION, *d))
            .collect(),
        Place::Conditions => {
            let mut out: Vec<_> = CONDITIONS
                .iter()
                .map(|(n, d)| item(*n, K::FUNCTION, *d))
                .collect();
            out.push(item("not", K::KEYWORD, "negates the next condition"));
            out
        }
        Place::CondArgs => {
            let mut out = params_here();
            out.extend(allen::names().map(|n| {
                let (r, axis) = allen::parse(&n).expect("names() yields relations");
                item(
                    n,
                    K::ENUM_MEMBER,
                    format!("{} along {}", r.describe(), axis.name()),
                )
            }));
            out.extend(["contain", "hasA"].map(|n| item(n, K::ENUM_MEMBER, "scene relation")));
            out
        }
        Place::Children => {
            let mut out: Vec<_> = program
                .skills
                .iter()
                .map(|s| {
                    item(
                        s.name.as_str(),
                        K::MODULE,
                        s.ty.clone().unwrap_or_else(|| "skill".into()),
                    )
                })
                .collect();
            out.extend(
                ["ConfigMotion", "MotionCtrl", "Wait"].map(|n| item(n, K::FUNCTION, "built-in")),
            );
            out
        }
        Place::ConfigArgs => params::TABLE
            .iter()
            .map(|p| {
                let mut i = item(
                    p.name,
                    K::PROPERTY,
                    format!("{} ({})", p.meaning(), p.dim()),
                );
                i.insert_text = Some(format!("{}: ", p.name));
                i
            })
            .collect(),
        Place::Access => {
            let mut out: Vec<_> = sensed::SENSED
                .iter()
                .map(|(_, n, dim, m)| item(*n, K::FIELD, format!("{m} ({dim})")))
                .collect();
            if let Some(w) = &a.world {
                let mut names: Vec<&str> = w
                    .objects
                    .iter()
                    .flat_map(|o| o.properties.iter().map(|(k, _)| k.as_str()))
                    .collect();
                names.sort_unstable();
                names.dedup();
                out.extend(
                    names
                        .into_iter()
                        .map(|n| item(n, K::FIELD, "declared in the world")),
                );
            }
            out
        }
        Place::Params { after_colon: true } => {
            let mut types: Vec<&str> = a
                .world
                .iter()
                .flat_map(|w| w.objects.iter().map(|o| o.ty.as_str()))
                .collect();
            types.sort_unstable();
            types.dedup();
            types
                .into_iter()
                .map(|t| item(t, K::CLASS, "a type of the world"))
                .collect()
        }
        Place::Label { ty } => a
            .world
            .iter()
            .flat_map(|w| w.objects.iter())
            .filter(|o| o.ty == ty && !o.label.is_empty())
            .map(|o| {
                item(
                    o.label.as_str(),
                    K::VALUE,
                    format!("label of the world's `{}`", o.name),
                )
            })
            .collect(),
        Place::Params { after_colon: false } | Place::Other => Vec::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bracket_before_the_cursor_says_where_it_is() {
        let t = "skill a : T {\n    params { g: ";
        assert_eq!(place(t, t.len()), Place::Params { after_colon: true });
        let t = "skill a {\n    processor: Se";
        assert_eq!(place(t, t.len()), Place::Processor);
        let t = "skill a {\n    children { b, ConfigMotion(k.z: 0 N/m, ";
        assert_eq!(place(t, t.len()), Place::ConfigArgs);
        let t = "skill a {\n    pre { relation(x, ";
        assert_eq!(place(t, t.len()), Place::CondArgs);
        let t = "skill a {\n    pre { property(> g[";
        assert_eq!(place(t, t.len()), Place::Access);
        let t = "skill a {\n    params { t: Cylinder(\"ho";
        assert_eq!(
            place(t, t.len()),
            Place::Label {
                ty: "Cylinder".into()
            }
        );
        let t = "skill a { # {\n    ";
        assert_eq!(place(t, t.len()), Place::Body);
        assert_eq!(place("skill a {}\n", 11), Place::TopLevel);
    }
}

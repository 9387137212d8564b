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
    match place(text, offset) {
        Place::TopLevel => ["skill", "primitive", "use", "library"]
            .map(|k| item(k, K::KEYWORD, "declaration"))
            .to_vec(),
        Place::Body => FIELDS.map(|k| item(k, K::KEYWORD, "field")).to_vec(),
        Place::Processor => PROCESSORS
            .iter()
            .map(|(n, d)| item(*n, K::FUNCTION, *d))
            .collect(),
        Place::Conditions => conditions(),
        Place::CondArgs => condition_args(a, offset),
        Place::Children => children(a),
        Place::ConfigArgs => config_args(),
        Place::Access => properties(a),
        Place::Params { after_colon: true } => world_types(a),
        Place::Label { ty } => labels(a, &ty),
        Place::Params { after_colon: false } | Place::Other => Vec::new(),
    }
}

/// In `pre { }` or `post { }`: the conditions, and `not`.
fn conditions() -> Vec<CompletionItem> {
    let mut out: Vec<_> = CONDITIONS
        .iter()
        .map(|(n, d)| item(*n, CompletionItemKind::FUNCTION, *d))
        .collect();
    out.push(item(
        "not",
        CompletionItemKind::KEYWORD,
        "negates the next condition",
    ));
    out
}

/// In a condition's arguments: the parameters of the declaration at `offset`,
/// then every Allen relation and the scene relations.
fn condition_args(a: &Analysis, offset: usize) -> Vec<CompletionItem> {
    use CompletionItemKind as K;
    let mut out = a
        .ast
        .decls
        .iter()
        .find(|d| d.span().range().contains(&offset))
        .map(|d| {
            d.params
                .iter()
                .map(|p| item(p.name.text.as_str(), K::VARIABLE, "parameter"))
                .collect::<Vec<_>>()
        })
        .unwrap_or_default();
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

/// In `children { }`: the program's skills, then the built-ins.
fn children(a: &Analysis) -> Vec<CompletionItem> {
    use CompletionItemKind as K;
    let mut out: Vec<_> = a
        .checked
        .program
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
    out.extend(["ConfigMotion", "MotionCtrl", "Wait"].map(|n| item(n, K::FUNCTION, "built-in")));
    out
}

/// In `ConfigMotion( )`: Table I's parameters, each inserted with its colon.
fn config_args() -> Vec<CompletionItem> {
    params::TABLE
        .iter()
        .map(|p| {
            let mut i = item(
                p.name,
                CompletionItemKind::PROPERTY,
                format!("{} ({})", p.meaning(), p.dim()),
            );
            i.insert_text = Some(format!("{}: ", p.name));
            i
        })
        .collect()
}

/// In `object[ ]`: the sensed properties, then those the world declares.
fn properties(a: &Analysis) -> Vec<CompletionItem> {
    use CompletionItemKind as K;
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

/// After a parameter's colon: the world's object types.
fn world_types(a: &Analysis) -> Vec<CompletionItem> {
    let mut types: Vec<&str> = a
        .world
        .iter()
        .flat_map(|w| w.objects.iter().map(|o| o.ty.as_str()))
        .collect();
    types.sort_unstable();
    types.dedup();
    types
        .into_iter()
        .map(|t| item(t, CompletionItemKind::CLASS, "a type of the world"))
        .collect()
}

/// In the string of `Type("...")`: the labels of the world's objects of that type.
fn labels(a: &Analysis, ty: &str) -> Vec<CompletionItem> {
    a.world
        .iter()
        .flat_map(|w| w.objects.iter())
        .filter(|o| o.ty == ty && !o.label.is_empty())
        .map(|o| {
            item(
                o.label.as_str(),
                CompletionItemKind::VALUE,
                format!("label of the world's `{}`", o.name),
            )
        })
        .collect()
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

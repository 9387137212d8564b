//! Drawing a checked tree: indented text with box-drawing guides, or Graphviz DOT.
//!
//! Conditions and calls are shown as `ebt fmt` writes them, on one line and
//! without comments: the drawing follows the syntax tree, not the layout.

use std::collections::HashSet;
use std::fmt::Write;

use ebt_lang::{Builtin, Child, Fragment, Program, Skill, SkillBody, SkillId};
use ebt_lang::{SourceMap, Span};

/// Deeper levels than this are summarised, so that the output stays linear in the tree's size.
pub const MAX_DEPTH_LIMIT: usize = 512;

/// The condition or call at `span` as `ebt fmt` writes it, on one line.
pub(crate) fn written(sources: &SourceMap, span: Span, what: Fragment) -> String {
    canonical(sources.slice(span), what)
}

fn canonical(src: &str, what: Fragment) -> String {
    // A checked program's spans hold what they parsed from; the blanks collapsed
    // are only a fallback for a span that would not.
    ebt_lang::format_one_line(src, what)
        .unwrap_or_else(|| src.split_whitespace().collect::<Vec<_>>().join(" "))
}

fn conditions(sources: &SourceMap, s: &Skill) -> String {
    let mut out = String::new();
    for (word, conds) in [("pre", &s.pre), ("post", &s.post)] {
        if !conds.is_empty() {
            let list: Vec<String> = conds
                .iter()
                .map(|c| written(sources, c.span, Fragment::Condition))
                .collect();
            let _ = write!(out, "  {word} {{ {} }}", list.join(", "));
        }
    }
    out
}

fn heading(s: &Skill) -> String {
    match &s.ty {
        Some(t) => format!("{} : {t}", s.name),
        None => s.name.clone(),
    }
}

/// Draws the tree under `root` as indented text. A skill used twice is drawn once;
/// later uses say so. Levels deeper than `max_depth` are summarised.
pub fn ascii(p: &Program, sources: &SourceMap, root: SkillId, max_depth: usize) -> String {
    let mut out = String::new();
    let mut drawn = HashSet::new();
    let max_depth = max_depth.min(MAX_DEPTH_LIMIT);
    let _ = writeln!(out, "{}", line(p, sources, root));
    draw_children(p, sources, root, "", 1, max_depth, &mut drawn, &mut out);
    out
}

fn line(p: &Program, sources: &SourceMap, id: SkillId) -> String {
    let s = p.skill(id);
    let kind = match &s.body {
        SkillBody::Compound { processor, .. } => format!("[{}]", processor.name()),
        SkillBody::Primitive(b) => format!("primitive {}", builtin(sources, b)),
    };
    format!("{}  {kind}{}", heading(s), conditions(sources, s))
}

#[allow(clippy::too_many_arguments)]
fn draw_children(
    p: &Program,
    sources: &SourceMap,
    id: SkillId,
    prefix: &str,
    depth: usize,
    max_depth: usize,
    drawn: &mut HashSet<SkillId>,
    out: &mut String,
) {
    drawn.insert(id);
    let SkillBody::Compound { children, .. } = &p.skill(id).body else {
        return;
    };
    if depth > max_depth && !children.is_empty() {
        let _ = writeln!(
            out,
            "{prefix}└── … deeper levels not drawn (raise --max-depth, at most {MAX_DEPTH_LIMIT})"
        );
        return;
    }
    for (i, c) in children.iter().enumerate() {
        let last = i + 1 == children.len();
        let (branch, more) = if last {
            ("└── ", "    ")
        } else {
            ("├── ", "│   ")
        };
        match c {
            Child::Builtin(b) => {
                let _ = writeln!(out, "{prefix}{branch}{}", builtin(sources, b));
            }
            Child::Skill { id: child, .. } => {
                if drawn.contains(child) {
                    let _ = writeln!(
                        out,
                        "{prefix}{branch}{}  (drawn above)",
                        p.skill(*child).name
                    );
                } else {
                    let _ = writeln!(out, "{prefix}{branch}{}", line(p, sources, *child));
                    let deeper = format!("{prefix}{more}");
                    draw_children(
                        p,
                        sources,
                        *child,
                        &deeper,
                        depth + 1,
                        max_depth,
                        drawn,
                        out,
                    );
                }
            }
        }
    }
}

fn builtin(sources: &SourceMap, b: &Builtin) -> String {
    written(sources, b.span, Fragment::Call)
}

fn dot_escape(s: &str) -> String {
    s.replace('\\', "\\\\").replace('"', "\\\"")
}

/// Draws the graph under `root` in Graphviz DOT: one node per skill (shared skills
/// have several parents), one per use of a built-in, edges in tick order.
pub fn dot(p: &Program, sources: &SourceMap, root: SkillId) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "digraph \"{}\" {{", dot_escape(&p.skill(root).name));
    let _ = writeln!(out, "  ordering=out;");
    let _ = writeln!(out, "  node [fontname=\"Helvetica\", fontsize=11];");
    let mut seen = HashSet::new();
    let mut stack = vec![root];
    let mut builtin_count = 0usize;
    seen.insert(root);
    while let Some(id) = stack.pop() {
        let s = p.skill(id);
        let mut label = heading(s);
        match &s.body {
            SkillBody::Compound { processor, .. } => {
                let _ = write!(label, "\\n{}", processor.name());
            }
            SkillBody::Primitive(b) => {
                let _ = write!(label, "\\n{}", dot_escape(&builtin(sources, b)));
            }
        }
        for (word, conds) in [("pre", &s.pre), ("post", &s.post)] {
            for c in conds {
                let cond = written(sources, c.span, Fragment::Condition);
                let _ = write!(label, "\\n{word}: {}", dot_escape(&cond));
            }
        }
        let shape = if matches!(s.body, SkillBody::Primitive(_)) {
            "ellipse"
        } else {
            "box"
        };
        let _ = writeln!(
            out,
            "  s{} [shape={shape}, label=\"{}\"];",
            id.0,
            dot_escape_label(&label)
        );
        if let SkillBody::Compound { children, .. } = &s.body {
            for c in children {
                match c {
                    Child::Builtin(b) => {
                        builtin_count += 1;
                        let _ = writeln!(
                            out,
                            "  b{builtin_count} [shape=ellipse, style=filled, fillcolor=\"#eeeeee\", label=\"{}\"];",
                            dot_escape(&builtin(sources, b))
                        );
                        let _ = writeln!(out, "  s{} -> b{builtin_count};", id.0);
                    }
                    Child::Skill { id: child, .. } => {
                        let _ = writeln!(out, "  s{} -> s{};", id.0, child.0);
                        if seen.insert(*child) {
                            stack.push(*child);
                        }
                    }
                }
            }
        }
    }
    out.push_str("}\n");
    out
}

/// Labels were escaped piecewise; only quotes in names remain to escape.
fn dot_escape_label(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    let mut prev = '\0';
    for c in s.chars() {
        if c == '"' && prev != '\\' {
            out.push('\\');
        }
        out.push(c);
        prev = c;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::{Fragment, canonical};

    #[test]
    fn a_list_broken_over_lines_draws_on_one_as_fmt_writes_it() {
        let broken = "ConfigMotion(\n    x_g: target,  # aim\n    k.z: 0 N/m,\n)";
        let call = |s| canonical(s, Fragment::Call);
        assert_eq!(call(broken), "ConfigMotion(x_g: target, k.z: 0 N/m)");
        let vector = "ConfigMotion( # in vector\n x_off: [0, 0, 0.2] m,\n)";
        assert_eq!(call(vector), "ConfigMotion(x_off: [0, 0, 0.2] m)");
        assert_eq!(
            canonical("property(> gripper[ForceNorm]   10 N)", Fragment::Condition),
            "property(> gripper[ForceNorm] 10 N)"
        );
    }

    #[test]
    fn strings_keep_their_text() {
        let s = r#"isType(x, "a  # not, a comment \" )")"#;
        assert_eq!(canonical(s, Fragment::Condition), s);
    }
}

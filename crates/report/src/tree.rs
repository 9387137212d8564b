//! Drawing a checked tree: indented text with box-drawing guides, or Graphviz DOT.
//!
//! Conditions and primitive arguments are shown as the user wrote them.

use std::collections::HashSet;
use std::fmt::Write;

use ebt_lang::{Builtin, Child, Program, Skill, SkillBody, SkillId};
use ebt_lang::{SourceMap, Span};

/// Deeper levels than this are summarised, so that the output stays linear in the tree's size.
pub const MAX_DEPTH_LIMIT: usize = 512;

/// The source text of a span on one line: comments dropped, blanks collapsed,
/// and none of the layout a list takes over several lines (`ConfigMotion(` then
/// one argument a line, each with its comma), so a formatted file draws as the
/// unformatted one.
fn text(sources: &SourceMap, span: Span) -> String {
    one_line(sources.slice(span))
}

fn one_line(src: &str) -> String {
    let mut out = String::with_capacity(src.len());
    let (mut in_string, mut escaped, mut in_comment, mut blank) = (false, false, false, false);
    for c in src.chars() {
        if in_comment {
            in_comment = c != '\n';
            continue;
        }
        if in_string {
            out.push(c);
            (in_string, escaped) = (escaped || c != '"', !escaped && c == '\\');
            continue;
        }
        match c {
            '#' => in_comment = true,
            c if c.is_whitespace() => blank = true,
            ')' | ']' | '}' => {
                // `a, )` was a list broken over lines; `{ a }` keeps its blanks.
                if out.ends_with(',') {
                    out.pop();
                }
                if blank && c == '}' {
                    out.push(' ');
                }
                out.push(c);
                blank = false;
            }
            c => {
                let after_open = out.ends_with('(') || out.ends_with('[');
                if blank && !out.is_empty() && !after_open {
                    out.push(' ');
                }
                out.push(c);
                in_string = c == '"';
                blank = false;
            }
        }
    }
    out
}

fn conditions(sources: &SourceMap, s: &Skill) -> String {
    let mut out = String::new();
    for (word, conds) in [("pre", &s.pre), ("post", &s.post)] {
        if !conds.is_empty() {
            let list: Vec<String> = conds.iter().map(|c| text(sources, c.span)).collect();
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
        SkillBody::Primitive(b) => format!("primitive {}", text(sources, b.span)),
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
    text(sources, b.span)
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
                let _ = write!(label, "\\n{word}: {}", dot_escape(&text(sources, c.span)));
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
    use super::one_line;

    #[test]
    fn a_list_broken_over_lines_draws_as_written_on_one() {
        let broken = "ConfigMotion(\n    x_g: target,  # aim\n    k.z: 0 N/m,\n)";
        assert_eq!(one_line(broken), "ConfigMotion(x_g: target, k.z: 0 N/m)");
        let vector = "ConfigMotion( # in vector\n x_off: [0, 0, 0.2] m,\n)";
        assert_eq!(one_line(vector), "ConfigMotion(x_off: [0, 0, 0.2] m)");
        assert_eq!(
            one_line("property(> gripper[ForceNorm]   10 N)"),
            "property(> gripper[ForceNorm] 10 N)"
        );
    }

    #[test]
    fn strings_keep_their_text() {
        let s = r#"isType(x, "a  # not, a comment \" )")"#;
        assert_eq!(one_line(s), s);
    }
}

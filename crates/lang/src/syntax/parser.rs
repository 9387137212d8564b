//! The pest parser over `grammar/skill.pest`, its error adapter, and the AST builder.
//!
//! Naming rule: every `build_*` function turns one pest pair of the rule of the
//! same name into one AST node. A file is parsed one item at a time, so that
//! after a syntax error the parser resumes at the next top-level item and one
//! run reports every broken skill.

use crate::Code;
use pest::Parser as _;

use super::ast::*;
use super::builder::Builder;
use super::pest_error::pest_error;
use crate::diag::{Diagnostic, FileId, Span};

#[derive(pest_derive::Parser)]
#[grammar = "../../../grammar/skill.pest"]
pub(super) struct SkillParser;

/// Deeper bracket nesting than this is refused before parsing: no real skill
/// nests so deep, and the limit keeps the recursive parser far from the stack's end.
pub(crate) const MAX_NESTING: usize = 64;

/// Parses one file's text into its AST and the syntax errors found.
pub(crate) fn parse(file: FileId, src: &str) -> (File, Vec<Diagnostic>) {
    if let Some(d) = check_nesting(file, src) {
        return (File::default(), vec![d]);
    }
    // A large file is parsed in two halves, split where a top-level item starts, on
    // two threads. Should either half fail, the whole file is parsed again in one
    // piece, so that diagnostics never depend on where the split fell.
    if src.len() >= PARALLEL_BYTES
        && let Some(mid) = resync(src, src.len() / 2)
    {
        let (a, b) = std::thread::scope(|s| {
            let second = s.spawn(|| parse_range(file, src, mid, src.len()));
            (parse_range(file, src, 0, mid), second.join())
        });
        if let (a, Ok(b)) = (a, b)
            && a.1.is_empty()
            && b.1.is_empty()
            && b.0.library.is_none()
        {
            let (mut ast, other) = (a.0, b.0);
            ast.uses.extend(other.uses);
            ast.decls.extend(other.decls);
            return (ast, Vec::new());
        }
    }
    parse_range(file, src, 0, src.len())
}

/// Files from this size on are parsed on two threads.
const PARALLEL_BYTES: usize = 1 << 20;

/// Parses the items of `src[start..end]`; spans are offsets in `src`.
fn parse_range(file: FileId, src: &str, start: usize, end: usize) -> (File, Vec<Diagnostic>) {
    let mut ast = File::default();
    let mut diags = Vec::new();
    let mut pos = start;
    let src = &src[..end];
    loop {
        match SkillParser::parse(Rule::step, &src[pos..]) {
            Ok(mut pairs) => {
                let step = pairs.next().expect("the step rule always yields one pair");
                let end = pos + step.as_span().end();
                let mut b = Builder {
                    file,
                    base: pos,
                    diags: &mut diags,
                };
                let mut at_end = true;
                for item in step.into_inner() {
                    at_end = false;
                    match item.as_rule() {
                        Rule::use_decl => ast.uses.push(b.build_use(item)),
                        Rule::library_decl => {
                            let span = b.span(&item);
                            if let Some(first) = ast.library {
                                b.diags.push(
                                    Diagnostic::warning(
                                        Code::RepeatedLibrary,
                                        "`library` is written twice",
                                    )
                                    .label(span, "written again here")
                                    .label(first, "first written here")
                                    .help("remove one of them"),
                                );
                            }
                            ast.library.get_or_insert(span);
                        }
                        Rule::skill | Rule::primitive => ast.decls.push(b.build_decl(item)),
                        Rule::EOI => at_end = true,
                        _ => unreachable!("step yields an item or EOI"),
                    }
                }
                if at_end || end == pos {
                    break;
                }
                pos = end;
            }
            Err(e) => {
                // Detailed attempts (which tokens were expected where) cost time, so they
                // are only recorded when parsing the failed item again.
                pest::set_error_detail(true);
                let detailed = SkillParser::parse(Rule::step, &src[pos..]).err();
                pest::set_error_detail(false);
                let d = pest_error(file, src, pos, detailed.unwrap_or(e));
                let failed_at = d.primary().map_or(pos, |l| l.span.start as usize);
                diags.push(d);
                match resync(src, failed_at.max(pos + 1)) {
                    Some(next) => pos = next,
                    None => break,
                }
            }
        }
    }
    (ast, diags)
}

/// Refuses nesting deeper than [`MAX_NESTING`], outside comments and strings.
pub(super) fn check_nesting(file: FileId, src: &str) -> Option<Diagnostic> {
    let bytes = src.as_bytes();
    let mut depth = 0usize;
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'#' => {
                while i < bytes.len() && bytes[i] != b'\n' {
                    i += 1;
                }
            }
            b'"' => {
                i += 1;
                while i < bytes.len() && bytes[i] != b'"' && bytes[i] != b'\n' {
                    i += if bytes[i] == b'\\' { 2 } else { 1 };
                }
            }
            b'(' | b'[' | b'{' => {
                depth += 1;
                if depth > MAX_NESTING {
                    return Some(
                        Diagnostic::error(
                            Code::TooDeep,
                            format!("brackets nest more than {MAX_NESTING} levels deep"),
                        )
                        .label(Span::new(file, i, i + 1), format!("level {depth} opens here"))
                        .help("a tree gets its depth from children that name other skills, not from nested brackets"),
                    );
                }
            }
            b')' | b']' | b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
        i += 1;
    }
    None
}

/// The start of the next line, from `from` on, that begins a top-level item.
pub(super) fn resync(src: &str, from: usize) -> Option<usize> {
    let mut at = from.min(src.len());
    while !src.is_char_boundary(at) {
        at += 1;
    }
    let mut first = at == 0 || src.as_bytes().get(at - 1) == Some(&b'\n');
    loop {
        if !first {
            at += src[at..].find('\n')? + 1;
        }
        first = false;
        let rest = &src[at..];
        let word_end = rest
            .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
            .unwrap_or(rest.len());
        if matches!(&rest[..word_end], "skill" | "primitive" | "use" | "library") {
            return Some(at);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parsing_in_two_halves_gives_the_one_piece_result() {
        let mut src = String::new();
        let mut i = 0;
        while src.len() < 2 * PARALLEL_BYTES {
            src.push_str(&format!(
                "skill s{i} : T {{ params {{ g: Gripper }} pre {{ isGrounded(g) }} children {{ ConfigMotion(k.z: {i} N/m), Wait(1 s) }} }}\n"
            ));
            i += 1;
        }
        let (whole, d1) = parse_range(FileId(0), &src, 0, src.len());
        let (halves, d2) = parse(FileId(0), &src);
        assert!(d1.is_empty() && d2.is_empty());
        assert_eq!(whole, halves);
        let last = halves.decls.last().unwrap();
        assert_eq!(last.name.text, format!("s{}", i - 1));
        assert_eq!(
            &src[last.name.span.range()],
            last.name.text.as_str(),
            "spans stay file offsets"
        );
    }
}

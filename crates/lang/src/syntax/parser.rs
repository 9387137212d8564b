//! Parsing a file item by item with the pest parser of [`super::grammar`], its
//! errors adapted by `pest_error.rs` and its pairs built into the AST by `builder.rs`.
//!
//! Naming rule: every `build_*` function turns one pest pair of the rule of the
//! same name into one AST node. A file is parsed one item at a time, so that
//! after a syntax error the parser resumes at the next top-level item and one
//! run reports every broken skill.

use pest::Parser as _;

use super::ast::*;
use super::builder::Builder;
use super::grammar::{Rule, SkillParser};
use super::pest_error::pest_error;
use crate::code::Code;
use crate::diag::{Diagnostic, FileId, Span};

/// Deeper bracket nesting than this is refused before parsing: no real skill
/// nests so deep, and the limit keeps the recursive parser far from the stack's end.
pub(crate) const MAX_NESTING: usize = 64;

/// One `step` of the parse: the next item (none at the end of the file or at a
/// syntax error) with the diagnostics it gave, and the text it took.
#[derive(Clone, Debug)]
pub(super) struct Step {
    /// Where the step began (its leading blanks and comments included).
    pub(super) from: usize,
    /// Where the next step begins.
    pub(super) to: usize,
    pub(super) item: Option<Item>,
    pub(super) diags: Vec<Diagnostic>,
    /// Whether the file ends here.
    pub(super) last: bool,
}

/// A top-level item.
#[derive(Clone, Debug)]
pub(super) enum Item {
    Use(Use),
    Library(Span),
    Decl(Box<Decl>),
    /// The name of a declaration that did not parse.
    Broken(Ident),
}

impl Item {
    /// Whether the item parsed (a broken one is a syntax error's step).
    pub(super) fn parsed(&self) -> bool {
        !matches!(self, Item::Broken(_))
    }
}

/// Parses one file's text into its AST and the syntax errors found.
pub(crate) fn parse(file: FileId, src: &str) -> (File, Vec<Diagnostic>) {
    match steps(file, src) {
        Ok(steps) => assemble(steps),
        Err(d) => (File::default(), vec![d]),
    }
}

/// The steps of the whole file; `Err` if its brackets nest too deep to parse.
pub(super) fn steps(file: FileId, src: &str) -> Result<Vec<Step>, Diagnostic> {
    if let Some(d) = check_nesting(file, src) {
        return Err(d);
    }
    // A large file is parsed in two halves, split where a top-level item starts, on
    // two threads. A first half without diagnostics ends where the one-piece parse
    // would begin the second half, so the second half's steps are the one-piece
    // parse's. Should the first half have any, the whole file is parsed again in
    // one piece: its error recovery may have run past the split, and its messages
    // saw the text cut there.
    if src.len() >= PARALLEL_BYTES
        && let Some(mid) = resync(src, src.len() / 2)
    {
        let (mut a, b) = std::thread::scope(|s| {
            let second = s.spawn(|| steps_in(file, src, mid, src.len()));
            (steps_in(file, src, 0, mid), second.join())
        });
        if let Ok(b) = b
            && a.iter().all(|s| s.diags.is_empty())
        {
            a.extend(b);
            return Ok(a);
        }
    }
    Ok(steps_in(file, src, 0, src.len()))
}

/// Files from this size on are parsed on two threads (a 256 KiB file takes about
/// 30 ms to parse, a thread about 50 us to start).
const PARALLEL_BYTES: usize = 1 << 18;

/// The steps of `src[start..end]`; spans are offsets in `src`.
fn steps_in(file: FileId, src: &str, start: usize, end: usize) -> Vec<Step> {
    let src = &src[..end];
    let mut steps = Vec::new();
    let mut pos = start;
    loop {
        let step = step_at(file, src, pos);
        pos = step.to;
        let last = step.last;
        steps.push(step);
        if last {
            return steps;
        }
    }
}

/// The step that begins at `pos` of `src`.
pub(super) fn step_at(file: FileId, src: &str, pos: usize) -> Step {
    let mut diags = Vec::new();
    match SkillParser::parse(Rule::step, &src[pos..]) {
        Ok(mut pairs) => {
            let step = pairs.next().expect("the step rule always yields one pair");
            let end = pos + step.as_span().end();
            let mut b = Builder {
                file,
                base: pos,
                diags: &mut diags,
            };
            let mut item = None;
            let mut at_end = true;
            for pair in step.into_inner() {
                at_end = false;
                item = match pair.as_rule() {
                    Rule::use_decl => Some(Item::Use(b.build_use(pair))),
                    Rule::library_decl => Some(Item::Library(b.span(&pair))),
                    Rule::skill | Rule::primitive => Some(Item::Decl(Box::new(b.build_decl(pair)))),
                    Rule::EOI => {
                        at_end = true;
                        None
                    }
                    _ => unreachable!("step yields an item or EOI"),
                };
            }
            Step {
                from: pos,
                to: end,
                item,
                diags,
                last: at_end || end == pos,
            }
        }
        Err(e) => {
            // Detailed attempts (which tokens were expected where) cost time, so they
            // are only recorded when parsing the failed item again.
            pest::set_error_detail(true);
            let detailed = SkillParser::parse(Rule::step, &src[pos..]).err();
            pest::set_error_detail(false);
            let d = pest_error(file, src, pos, detailed.unwrap_or(e));
            let failed_at = d.primary().map_or(pos, |l| l.span.start as usize);
            let next = resync(src, failed_at.max(pos + 1));
            Step {
                from: pos,
                to: next.unwrap_or(src.len()),
                item: broken_name(file, &src[..failed_at.max(pos)], pos).map(Item::Broken),
                diags: vec![d],
                last: next.is_none(),
            }
        }
    }
}

/// The name of the declaration that starts at `pos` (before the point where it failed
/// to parse, which `src` ends at), if its head is whole.
fn broken_name(file: FileId, src: &str, pos: usize) -> Option<Ident> {
    let head = SkillParser::parse(Rule::decl_head, &src[pos..])
        .ok()?
        .next()?;
    let name = head.into_inner().find(|p| p.as_rule() == Rule::name)?;
    let span = name.as_span();
    Some(Ident {
        text: name.as_str().into(),
        span: Span::new(file, pos + span.start(), pos + span.end()),
    })
}

/// The file the steps make, and their diagnostics in order.
pub(super) fn assemble(steps: impl IntoIterator<Item = Step>) -> (File, Vec<Diagnostic>) {
    let mut ast = File::default();
    let mut diags = Vec::new();
    for step in steps {
        diags.extend(step.diags);
        match step.item {
            Some(Item::Use(u)) => ast.uses.push(u),
            Some(Item::Library(span)) => {
                if let Some(first) = ast.library {
                    diags.push(
                        Diagnostic::warning(Code::RepeatedLibrary, "`library` is written twice")
                            .label(span, "written again here")
                            .label(first, "first written here")
                            .help("remove one of them"),
                    );
                }
                ast.library.get_or_insert(span);
            }
            Some(Item::Decl(d)) => ast.decls.push(*d),
            Some(Item::Broken(name)) => ast.broken.push(name),
            None => {}
        }
    }
    (ast, diags)
}

/// The steps of `src[start..end]` made into a file (tests compare it with [`parse`]).
#[cfg(test)]
fn parse_range(file: FileId, src: &str, start: usize, end: usize) -> (File, Vec<Diagnostic>) {
    assemble(steps_in(file, src, start, end))
}

/// Refuses nesting deeper than [`MAX_NESTING`], outside comments and strings.
pub(super) fn check_nesting(file: FileId, src: &str) -> Option<Diagnostic> {
    let mut depth = 0usize;
    for (i, c) in super::brackets::brackets(src.as_bytes(), 0) {
        if !super::brackets::opens(c) {
            depth = depth.saturating_sub(1);
            continue;
        }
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

    /// A valid file of `skill s0`, `skill s1`, ... of twice the two-thread size.
    fn big_file() -> String {
        let mut src = String::new();
        let mut i = 0;
        while src.len() < 2 * PARALLEL_BYTES {
            src.push_str(&format!(
                "skill s{i} : T {{ params {{ g: Gripper }} pre {{ isGrounded(g) }} children {{ ConfigMotion(k.z: {i} N/m), Wait(1 s) }} }}\n"
            ));
            i += 1;
        }
        src
    }

    /// Spans included (`Span`'s equality ignores them).
    fn same(a: &(File, Vec<Diagnostic>), b: &(File, Vec<Diagnostic>)) -> bool {
        format!("{a:?}") == format!("{b:?}")
    }

    #[test]
    fn diagnostics_do_not_depend_on_the_split() {
        let clean = big_file();
        let (early, late) = (clean.len() / 5, clean.len() * 4 / 5);
        let broken = |at: usize, what: &str| {
            let line = at + clean[at..].find("\nskill").unwrap() + 1;
            format!("{}{what}{}", &clean[..line], &clean[line..])
        };
        for src in [
            broken(late, "skill x { children { Wait(1 s) }\n"),
            broken(early, "skill x { children { Wait(1 s) }\n"),
            broken(early, "skill x { children { Wait(1 s) }\n\"unclosed\n"),
            broken(late, "library\n"),
            broken(early, "library\n") + "library\n",
            broken(late, "library\nlibrary\n"),
            broken(late, "skill y : T { childs { Wait(1 s) } }\n"),
        ] {
            let whole = parse_range(FileId(0), &src, 0, src.len());
            assert!(same(&whole, &parse(FileId(0), &src)));
        }
    }

    #[test]
    fn parsing_in_two_halves_gives_the_one_piece_result() {
        let src = big_file();
        let whole = parse_range(FileId(0), &src, 0, src.len());
        let halves = parse(FileId(0), &src);
        assert!(whole.1.is_empty() && same(&whole, &halves));
        let last = halves.0.decls.last().unwrap();
        assert_eq!(last.name.text, format!("s{}", halves.0.decls.len() - 1));
        assert_eq!(
            &src[last.name.span.range()],
            last.name.text.as_str(),
            "spans stay file offsets"
        );
    }
}

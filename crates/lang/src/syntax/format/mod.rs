//! `ebt fmt`: one canonical layout for a skill file, its comments kept.
//!
//! The layout is computed from the pest parse of each item (`rules.rs`); the
//! grammar drops comments, so they are found in the text (`comments.rs`) and
//! attached to the list element beside them: on the element's last line, it
//! trails it; otherwise it leads the next element. A comment inside something
//! that is not a list (between `skill` and its name, inside a vector) is moved
//! before the nearest element holding it. Lists stay on one line when they fit
//! in [`WIDTH`] columns and hold no comment; otherwise one element per line.

mod comments;
mod printer;
mod rules;

use pest::Parser as _;

use super::grammar::{Rule, SkillParser};
use crate::diag::{Diagnostic, FileId, SourceMap};
use comments::Text;
use printer::{Lines, Printer};

pub use printer::WIDTH;

/// Why a file could not be formatted: its syntax errors, with the text they point into.
#[derive(Debug)]
pub struct FormatError {
    /// The file's text, for rendering the diagnostics.
    pub sources: SourceMap,
    /// The syntax errors (and a file that is not UTF-8, or nests too deep).
    pub diags: Vec<Diagnostic>,
}

/// The canonical layout of a skill file, or the syntax errors that prevent one.
///
/// ```
/// let out = ebt_lang::format("a.skill", b"skill a{children{MotionCtrl}} # end").unwrap();
/// assert_eq!(out, "skill a {\n    children { MotionCtrl }\n}  # end\n");
/// ```
pub fn format(name: &str, bytes: &[u8]) -> Result<String, FormatError> {
    let formatted = std::str::from_utf8(bytes).ok().and_then(format_text);
    formatted.ok_or_else(|| {
        // Refused: the loader's own pass reports every error, as `ebt check` does.
        let mut loaded = super::load::load_str(name, bytes);
        loaded.diags.retain(Diagnostic::is_error);
        FormatError {
            sources: loaded.sources,
            diags: loaded.diags,
        }
    })
}

/// What a piece of skill text is, for [`format_one_line`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fragment {
    /// A pre- or post-condition: `not relation(zone, dz, gripper)`.
    Condition,
    /// A child or an `exec:` target: `ConfigMotion(k.z: 0 N/m)`, `MotionCtrl`.
    Call,
}

/// A condition or a call (the text its span covers) laid out as `ebt fmt` lays
/// it out, on one line whatever its length, its comments dropped: what drawings
/// of the tree show, so that they follow the syntax tree, not the layout.
/// `None` if the text does not start with one.
///
/// ```
/// use ebt_lang::{Fragment, format_one_line};
/// let written = "property( > # more than\n g[ForceNorm]  10N )";
/// let line = format_one_line(written, Fragment::Condition);
/// assert_eq!(line.as_deref(), Some("property(> g[ForceNorm] 10 N)"));
/// ```
pub fn format_one_line(text: &str, what: Fragment) -> Option<String> {
    let rule = match what {
        Fragment::Condition => Rule::condition,
        Fragment::Call => Rule::call,
    };
    // The parser recurses into brackets: bound their nesting first, as for a file.
    if super::parser::check_nesting(FileId(0), text).is_some() {
        return None;
    }
    let pair = SkillParser::parse(rule, text).ok()?.next()?;
    let mut p = Printer::unbounded(text);
    let lines = match what {
        Fragment::Condition => rules::condition(&mut p, pair, 0),
        Fragment::Call => rules::call(&mut p, pair, 0),
    };
    // Without comments or a width, every list fits on its line.
    match lines.as_slice() {
        [one] => Some(one.clone()),
        _ => None,
    }
}

/// Files from this size on are formatted in two halves on two threads.
const PARALLEL_BYTES: usize = 1 << 18;

/// The formatted text, or `None` if the text does not parse.
fn format_text(src: &str) -> Option<String> {
    let whole = || format_range(src, 0, src.len());
    let Some(mid) = (src.len() >= PARALLEL_BYTES)
        .then(|| split_point(src, src.len() / 2))
        .flatten()
    else {
        return whole().map(Formatted::text);
    };
    halves(src, mid).or_else(|| whole().map(Formatted::text))
}

/// The file formatted as two halves cut at `mid`, on two threads; `None` if a half
/// does not parse (a cut in an odd place: a line starting with `skill` inside a string).
fn halves(src: &str, mid: usize) -> Option<String> {
    let (a, b) = std::thread::scope(|s| {
        let second = s.spawn(|| format_range(src, mid, src.len()));
        (format_range(src, 0, mid), second.join().ok().flatten())
    });
    let (mut a, b) = (a?, b?);
    // The blank line the one pass would have written between the halves.
    if let (Some(last), Some((first_at, first_decl))) = (a.last_decl, b.first)
        && (last || first_decl || Text::new(src).blank_above(first_at))
    {
        a.lines.push(String::new());
    }
    a.lines.extend(b.lines);
    Some(a.text())
}

/// Where to cut the file for two threads: right after the line that ends an
/// item, when the next item follows after only blank lines and comment lines
/// (they all lead it, as in one pass) and that line holds no comment.
fn split_point(src: &str, from: usize) -> Option<usize> {
    let mut at = from;
    loop {
        at = super::parser::resync(src, at)?;
        let mut end = at;
        let found = loop {
            let Some(nl) = src[..end.saturating_sub(1)].rfind('\n') else {
                break None;
            };
            let line = &src[nl + 1..end];
            let t = line.trim();
            if t.is_empty() || t.starts_with('#') {
                end = nl + 1;
                continue;
            }
            break (!line.contains('#')).then_some(end);
        };
        if let Some(cut) = found {
            return Some(cut);
        }
        at += 1;
    }
}

/// A formatted stretch of the file's items.
struct Formatted {
    lines: Lines,
    /// The first item: where its first row starts, and whether it is a declaration.
    first: Option<(usize, bool)>,
    /// Whether the last item is a declaration (`None` without items).
    last_decl: Option<bool>,
}

impl Formatted {
    fn text(self) -> String {
        let mut text = self.lines.join("\n");
        if !text.is_empty() {
            text.push('\n');
        }
        text
    }
}

/// Formats the items of `src[from..to]` (`from` starts the file or follows an item);
/// `None` if one does not parse, or its brackets nest too deep for the parser.
fn format_range(src: &str, from: usize, to: usize) -> Option<Formatted> {
    // Checked here, by each thread for its own part: what bounds the parser's
    // recursion is the depth within the part it parses.
    if super::parser::check_nesting(FileId(0), &src[from..to]).is_some() {
        return None;
    }
    let mut p = Printer::new(src, from, to);
    let mut out = Lines::new();
    let mut first = None;
    let (mut pos, mut prev_end, mut prev_decl) = (from, None::<usize>, false);
    let part = &src[..to];
    loop {
        let mut pairs = SkillParser::parse(Rule::step, &part[pos..]).ok()?;
        let step = pairs.next().expect("the step rule always yields one pair");
        let step_end = pos + step.as_span().end();
        let Some(item) = step.into_inner().find(|i| i.as_rule() != Rule::EOI) else {
            break;
        };
        p.base = pos;
        let (start, end) = p.range(&item);
        let decl = matches!(item.as_rule(), Rule::skill | Rule::primitive);
        let mut rows = p.gap(prev_end.unwrap_or(from), start, prev_end, &mut out);
        let lines = rules::item(&mut p, item);
        rows.extend(p.strays(start, end));
        let first_row = rows.first().map_or(start, |&c| p.comments[c].start);
        first.get_or_insert((first_row, decl));
        if prev_end.is_some() && (decl || prev_decl || p.text.blank_above(first_row)) {
            out.push(String::new());
        }
        p.push_rows(&mut out, &rows, 0);
        if !rows.is_empty() && p.text.blank_above(start) {
            out.push(String::new());
        }
        out.extend(lines);
        (prev_end, prev_decl, pos) = (Some(end), decl, step_end);
        if pos >= to {
            break;
        }
    }
    let rows = p.gap(prev_end.unwrap_or(from), to, prev_end, &mut out);
    if !rows.is_empty() && prev_end.is_some() && p.text.blank_above(p.comments[rows[0]].start) {
        out.push(String::new());
    }
    p.push_rows(&mut out, &rows, 0);
    Some(Formatted {
        lines: out,
        first,
        last_decl: prev_end.map(|_| prev_decl),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_comment_after_a_processor_or_exec_trails_it() {
        // Their pairs end in an optional part, whose absence takes the blanks and comment.
        let src = "skill a {\n    processor: Serial  # p\n    children { MotionCtrl }\n}\n\nprimitive b {\n    exec: ConfigMotion(stop: true)  # e\n}\n";
        assert_eq!(format_text(src).unwrap(), src);
    }

    #[test]
    fn two_halves_format_as_the_one_pass() {
        // Items led by comment blocks, blank lines, uses and trailing comments.
        let mut src = String::new();
        let mut i = 0;
        while src.len() < 200_000 {
            let lead = [
                "# about s\n",
                "\n# one\n\n# two\n",
                "",
                "use \"x.skill\"  # u\n",
            ][i % 4];
            let tail = if i % 3 == 0 { "  # end" } else { "" };
            src.push_str(&format!(
                "{lead}skill s{i} {{ children {{ ConfigMotion(k.z: {i} N/m), Wait(1 s) }} }}{tail}\n"
            ));
            i += 1;
        }
        let whole = format_range(&src, 0, src.len()).unwrap().text();
        assert_eq!(format_text(&src).unwrap(), whole);
        // Cuts next to every kind of neighbour.
        let mut from = src.len() / 2;
        for _ in 0..12 {
            let mid = split_point(&src, from).expect("a cut exists");
            assert_eq!(halves(&src, mid).unwrap(), whole, "cut at {mid}");
            from = mid + 1;
        }
    }
}

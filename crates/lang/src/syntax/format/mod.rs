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
mod rules;

use pest::Parser as _;

use super::parser::{Rule, SkillParser};
use crate::diag::{Diagnostic, FileId, SourceMap};
use comments::{Comment, Text};

/// The column a formatted line should not pass.
pub const WIDTH: usize = 100;
/// Each nested list is indented by this many spaces.
const INDENT: usize = 4;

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
    let mut loaded = super::load_str(name, bytes);
    if loaded.diags.iter().any(Diagnostic::is_error) {
        loaded.diags.retain(Diagnostic::is_error);
        return Err(FormatError {
            sources: loaded.sources,
            diags: loaded.diags,
        });
    }
    let src = loaded.sources.get(FileId(0)).text.clone();
    Ok(format_valid(&src))
}

/// Formats text the parser accepts.
fn format_valid(src: &str) -> String {
    let mut p = Printer {
        text: Text::new(src),
        comments: comments::scan(src),
        used: Vec::new(),
        base: 0,
    };
    p.used = vec![false; p.comments.len()];
    let mut out: Vec<String> = Vec::new();
    let (mut pos, mut prev_end, mut prev_decl) = (0, None::<usize>, false);
    while let Ok(mut pairs) = SkillParser::parse(Rule::step, &src[pos..]) {
        let step = pairs.next().expect("the step rule always yields one pair");
        let step_end = pos + step.as_span().end();
        let Some(item) = step.into_inner().find(|i| i.as_rule() != Rule::EOI) else {
            break;
        };
        p.base = pos;
        let (start, end) = p.range(&item);
        let decl = matches!(item.as_rule(), Rule::skill | Rule::primitive);
        let mut rows = p.gap(prev_end.unwrap_or(0), start, prev_end, &mut out);
        let lines = rules::item(&mut p, item);
        rows.extend(p.strays(start, end));
        let first = rows.first().map_or(start, |&c| p.comments[c].start);
        if prev_end.is_some() && (decl || prev_decl || p.text.blank_above(first)) {
            out.push(String::new());
        }
        p.push_rows(&mut out, &rows, 0);
        if !rows.is_empty() && p.text.blank_above(start) {
            out.push(String::new());
        }
        out.extend(lines);
        if step_end == pos {
            break;
        }
        (prev_end, prev_decl, pos) = (Some(end), decl, step_end);
    }
    let rows = p.gap(prev_end.unwrap_or(0), src.len(), prev_end, &mut out);
    if !rows.is_empty() && prev_end.is_some() && p.text.blank_above(p.comments[rows[0]].start) {
        out.push(String::new());
    }
    p.push_rows(&mut out, &rows, 0);
    let mut text = out.join("\n");
    if !text.is_empty() {
        text.push('\n');
    }
    text
}

/// One element of a list: its comments and its lines (the first without indentation).
struct Piece {
    leading: Vec<usize>,
    lines: Vec<String>,
    trailing: Option<usize>,
    start: usize,
}

/// How a list is bracketed and separated.
struct Shape {
    open: &'static str,
    close: &'static str,
    /// `{ a }` rather than `(a)` on one line.
    pad: bool,
    /// Written after each element when the list takes several lines.
    line_sep: &'static str,
    /// One element per line even when they would fit on one.
    always_break: bool,
}

/// A declaration's body: one field per line.
const BODY: Shape = Shape {
    open: "{",
    close: "}",
    pad: true,
    line_sep: "",
    always_break: true,
};

/// A brace list: `{ a, b }`, one element per line when broken.
const BRACES: Shape = Shape {
    open: "{",
    close: "}",
    pad: true,
    line_sep: "",
    always_break: false,
};
/// An argument list: `(a, b)`, a comma after each element when broken.
const PARENS: Shape = Shape {
    open: "(",
    close: ")",
    pad: false,
    line_sep: ",",
    always_break: false,
};

struct Printer<'s> {
    text: Text<'s>,
    comments: Vec<Comment<'s>>,
    used: Vec<bool>,
    /// Where the item being printed starts: pest's offsets are relative to it.
    base: usize,
}

impl Printer<'_> {
    /// The pair's offsets in the file, without the blanks and comments some rules end with.
    fn range(&self, pair: &pest::iterators::Pair<Rule>) -> (usize, usize) {
        let start = self.base + pair.as_span().start();
        (
            start,
            start + super::builder::significant_len(pair.as_str()),
        )
    }

    /// The offset of the bracket `c` at or after `from`, past blanks and comments.
    fn bracket(&self, from: usize, c: u8) -> usize {
        let b = self.text.src.as_bytes();
        let mut i = from;
        while i < b.len() && b[i] != c {
            if b[i] == b'#' {
                while i < b.len() && b[i] != b'\n' {
                    i += 1;
                }
            } else {
                i += 1;
            }
        }
        i
    }

    /// Takes the unused comments in `from..to`: one on the line of `prev_end` is
    /// appended to the last line of `out`; the rest are returned, in order.
    fn gap(
        &mut self,
        from: usize,
        to: usize,
        prev_end: Option<usize>,
        out: &mut [String],
    ) -> Vec<usize> {
        let mut rows = Vec::new();
        for k in self.unused_in(from, to) {
            self.used[k] = true;
            match (prev_end, out.last_mut()) {
                (Some(e), Some(last)) if self.text.same_line(e, self.comments[k].start) => {
                    last.push_str("  ");
                    last.push_str(self.comments[k].text);
                }
                _ => rows.push(k),
            }
        }
        rows
    }

    /// The unused comments in `from..to`, marked used: they move before the element holding them.
    fn strays(&mut self, from: usize, to: usize) -> Vec<usize> {
        let found = self.unused_in(from, to);
        for &k in &found {
            self.used[k] = true;
        }
        found
    }

    fn unused_in(&self, from: usize, to: usize) -> Vec<usize> {
        let first = self.comments.partition_point(|c| c.start < from);
        (first..self.comments.len())
            .take_while(|&k| self.comments[k].start < to)
            .filter(|&k| !self.used[k])
            .collect()
    }

    /// Comments on lines of their own at `indent`, keeping a blank line above each
    /// but the first that had one (the caller decides about the first).
    fn push_rows(&self, out: &mut Vec<String>, rows: &[usize], indent: usize) {
        for (j, &k) in rows.iter().enumerate() {
            let c = &self.comments[k];
            if j > 0 && self.text.blank_above(c.start) {
                out.push(String::new());
            }
            out.push(format!("{:indent$}{}", "", c.text));
        }
    }

    /// A bracketed list of `elems` between the brackets at `open` and `close`, its
    /// first line to be written at column `col` of a line indented by `indent`.
    /// `seps` separate the elements on one line.
    fn list<'p>(
        &mut self,
        (open, close): (usize, usize),
        elems: Vec<pest::iterators::Pair<'p, Rule>>,
        (indent, col): (usize, usize),
        shape: &Shape,
        seps: &[&str],
        render: impl Fn(&mut Self, pest::iterators::Pair<'p, Rule>, usize) -> Vec<String>,
    ) -> Vec<String> {
        let inner = indent + INDENT;
        let ranges: Vec<(usize, usize)> = elems.iter().map(|e| self.range(e)).collect();
        let mut pieces: Vec<Piece> = ranges
            .iter()
            .map(|&(start, _)| Piece {
                leading: Vec::new(),
                lines: Vec::new(),
                trailing: None,
                start,
            })
            .collect();
        let mut dangling = Vec::new();
        // Comments between the elements.
        for k in self.unused_in(open + 1, close) {
            let at = self.comments[k].start;
            if ranges.iter().any(|&(s, e)| s <= at && at < e) {
                continue;
            }
            self.used[k] = true;
            let next = ranges.partition_point(|&(s, _)| s <= at);
            match next.checked_sub(1) {
                Some(prev) if self.text.same_line(ranges[prev].1, at) => {
                    pieces[prev].trailing = Some(k);
                }
                _ if next < pieces.len() => pieces[next].leading.push(k),
                _ => dangling.push(k),
            }
        }
        for ((piece, elem), &(start, end)) in pieces.iter_mut().zip(elems).zip(&ranges) {
            piece.lines = render(self, elem, inner);
            piece.leading.extend(self.strays(start, end));
        }
        let plain = dangling.is_empty()
            && (!shape.always_break || pieces.is_empty())
            && pieces
                .iter()
                .all(|p| p.lines.len() == 1 && p.leading.is_empty() && p.trailing.is_none());
        if plain {
            let mut one = String::from(shape.open);
            let pad = if shape.pad && !pieces.is_empty() {
                " "
            } else {
                ""
            };
            one.push_str(pad);
            for (i, p) in pieces.iter().enumerate() {
                if i > 0 {
                    one.push_str(seps[i - 1]);
                }
                one.push_str(&p.lines[0]);
            }
            one.push_str(pad);
            one.push_str(shape.close);
            if col + cols(&one) <= WIDTH {
                return vec![one];
            }
        }
        let mut out = vec![shape.open.to_string()];
        let widths = self.aligned(&pieces, shape);
        for (i, p) in pieces.iter().enumerate() {
            let first = p
                .leading
                .first()
                .map_or(p.start, |&k| self.comments[k].start);
            if i > 0 && self.text.blank_above(first) {
                out.push(String::new());
            }
            self.push_rows(&mut out, &p.leading, inner);
            if !p.leading.is_empty() && self.text.blank_above(p.start) {
                out.push(String::new());
            }
            let n = p.lines.len();
            for (j, line) in p.lines.iter().enumerate() {
                let mut row = if j == 0 {
                    format!("{:inner$}{line}", "")
                } else {
                    line.clone()
                };
                if j + 1 == n {
                    row.push_str(shape.line_sep);
                    if let Some(k) = p.trailing {
                        let pad = (inner + widths[i]).saturating_sub(cols(&row));
                        row = format!("{row}{:pad$}  {}", "", self.comments[k].text);
                    }
                }
                out.push(row);
            }
        }
        if let Some(&k) = dangling.first()
            && !pieces.is_empty()
            && self.text.blank_above(self.comments[k].start)
        {
            out.push(String::new());
        }
        self.push_rows(&mut out, &dangling, inner);
        out.push(format!("{:indent$}{}", "", shape.close));
        out
    }

    /// The width trailing comments are aligned to, per piece: consecutive one-line
    /// elements with trailing comments, no blank line or comment between them, share one.
    fn aligned(&self, pieces: &[Piece], shape: &Shape) -> Vec<usize> {
        let mut widths = vec![0; pieces.len()];
        let mut i = 0;
        while i < pieces.len() {
            let joins = |p: &Piece, first: bool| {
                p.lines.len() == 1
                    && p.trailing.is_some()
                    && p.leading.is_empty()
                    && (first || !self.text.blank_above(p.start))
            };
            if !joins(&pieces[i], true) {
                i += 1;
                continue;
            }
            let mut j = i + 1;
            while j < pieces.len() && joins(&pieces[j], false) {
                j += 1;
            }
            let w = pieces[i..j]
                .iter()
                .map(|p| cols(&p.lines[0]) + shape.line_sep.len())
                .max()
                .unwrap_or(0);
            for x in &mut widths[i..j] {
                *x = w;
            }
            i = j;
        }
        widths
    }
}

/// The columns a line takes: its characters, not its bytes (`µm`).
fn cols(s: &str) -> usize {
    s.chars().count()
}

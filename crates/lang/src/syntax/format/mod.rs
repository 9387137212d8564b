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
use smallvec::{SmallVec, smallvec};

use super::parser::{Rule, SkillParser};
use crate::diag::{Diagnostic, FileId, SourceMap};
use comments::{Comment, Text};

/// Formatted lines: most elements of a list take one, which then needs no allocation of its own.
type Lines = SmallVec<[String; 1]>;
/// The elements of a list, and what separates them on one line: few enough, mostly, to stay on the stack.
type Elems<'p> = SmallVec<[pest::iterators::Pair<'p, Rule>; 8]>;
type Seps = SmallVec<[&'static str; 8]>;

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
    let formatted = std::str::from_utf8(bytes).ok().and_then(format_text);
    formatted.ok_or_else(|| {
        // Refused: the loader's own pass reports every error, as `ebt check` does.
        let mut loaded = super::load_str(name, bytes);
        loaded.diags.retain(Diagnostic::is_error);
        FormatError {
            sources: loaded.sources,
            diags: loaded.diags,
        }
    })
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
    let mut p = Printer {
        text: Text::new(src),
        comments: comments::scan(src, from, to),
        used: Vec::new(),
        base: 0,
    };
    p.used = vec![false; p.comments.len()];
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

/// One element of a list: its comments and its lines (the first without indentation).
struct Piece {
    leading: Vec<usize>,
    lines: Lines,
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
    /// The pair's offsets in the file, without trailing blanks and comments.
    fn range(&self, pair: &pest::iterators::Pair<Rule>) -> (usize, usize) {
        let start = self.base + pair.as_span().start();
        (start, start + super::builder::pair_len(pair))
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

    /// Whether an unused comment starts in `from..to`.
    fn any_unused(&self, from: usize, to: usize) -> bool {
        let first = self.comments.partition_point(|c| c.start < from);
        (first..self.comments.len())
            .take_while(|&k| self.comments[k].start < to)
            .any(|k| !self.used[k])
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
    fn push_rows(&self, out: &mut Lines, rows: &[usize], indent: usize) {
        for (j, &k) in rows.iter().enumerate() {
            let c = &self.comments[k];
            if j > 0 && self.text.blank_above(c.start) {
                out.push(String::new());
            }
            out.push(format!("{:indent$}{}", "", c.text));
        }
    }

    /// `head` and a bracketed list of `elems` between the brackets at `open` and
    /// `close`, its first line to be written at column `col` of a line indented by
    /// `indent` (`col` counts `head`). `seps` separate the elements on one line.
    #[allow(clippy::too_many_arguments)]
    fn list<'p>(
        &mut self,
        head: &str,
        (open, close): (usize, usize),
        elems: Elems<'p>,
        (indent, col): (usize, usize),
        shape: &Shape,
        seps: &[&str],
        render: impl Fn(&mut Self, pest::iterators::Pair<'p, Rule>, usize) -> Lines,
    ) -> Lines {
        let inner = indent + INDENT;
        // No comment between the brackets (the common case): none to place, and
        // the elements' ends (a scan of their text for comments) are not needed.
        let quiet = !self.any_unused(open + 1, close);
        let ranges: SmallVec<[(usize, usize); 8]> = elems
            .iter()
            .map(|e| {
                if quiet {
                    let start = self.base + e.as_span().start();
                    (start, start)
                } else {
                    self.range(e)
                }
            })
            .collect();
        let mut pieces: Vec<Piece> = ranges
            .iter()
            .map(|&(start, _)| Piece {
                leading: Vec::new(),
                lines: Lines::new(),
                trailing: None,
                start,
            })
            .collect();
        let mut dangling = Vec::new();
        // Comments between the elements.
        let between = if quiet {
            Vec::new()
        } else {
            self.unused_in(open + 1, close)
        };
        for k in between {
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
            if !quiet {
                piece.leading.extend(self.strays(start, end));
            }
        }
        let plain = dangling.is_empty()
            && (!shape.always_break || pieces.is_empty())
            && pieces
                .iter()
                .all(|p| p.lines.len() == 1 && p.leading.is_empty() && p.trailing.is_none());
        if plain {
            let pad = if shape.pad && !pieces.is_empty() {
                " "
            } else {
                ""
            };
            let len = head.len()
                + 2 * (pad.len() + 1)
                + pieces.iter().map(|p| p.lines[0].len()).sum::<usize>()
                + seps.iter().map(|s| s.len()).sum::<usize>();
            let mut one = String::with_capacity(len);
            one.push_str(head);
            one.push_str(shape.open);
            one.push_str(pad);
            for (i, p) in pieces.iter().enumerate() {
                if i > 0 {
                    one.push_str(seps[i - 1]);
                }
                one.push_str(&p.lines[0]);
            }
            one.push_str(pad);
            one.push_str(shape.close);
            if col + cols(&one[head.len()..]) <= WIDTH {
                return smallvec![one];
            }
        }
        let mut out: Lines = smallvec![format!("{head}{}", shape.open)];
        let widths = self.aligned(&pieces, shape);
        for (i, p) in pieces.iter_mut().enumerate() {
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
            for (j, line) in std::mem::take(&mut p.lines).into_iter().enumerate() {
                let mut row = if j == 0 { indented(inner, &line) } else { line };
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

/// `line` after `indent` blanks.
fn indented(indent: usize, line: &str) -> String {
    let mut row = String::with_capacity(indent + line.len());
    row.extend(std::iter::repeat_n(' ', indent));
    row.push_str(line);
    row
}

/// The columns a line takes: its characters, not its bytes (`µm`).
fn cols(s: &str) -> usize {
    s.chars().count()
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

//! The printer: the file's comments and which are placed, and the layout of a
//! bracketed list (on one line when it fits, else one element per line) that
//! every rule of `rules.rs` is made of.

use smallvec::{SmallVec, smallvec};

use super::comments::{Comment, Text};
use crate::syntax::builder::pair_len;
use crate::syntax::grammar::Rule;

/// Formatted lines: most elements of a list take one, which then needs no allocation of its own.
pub(super) type Lines = SmallVec<[String; 1]>;
/// The elements of a list, and what separates them on one line: few enough, mostly, to stay on the stack.
pub(super) type Elems<'p> = SmallVec<[pest::iterators::Pair<'p, Rule>; 8]>;
pub(super) type Seps = SmallVec<[&'static str; 8]>;

/// The column a formatted line should not pass.
pub const WIDTH: usize = 100;
/// Each nested list is indented by this many spaces.
const INDENT: usize = 4;

/// One element of a list: its comments and its lines (the first without indentation).
struct Piece {
    leading: Vec<usize>,
    lines: Lines,
    trailing: Option<usize>,
    start: usize,
}

/// How a list is bracketed and separated.
pub(super) struct Shape {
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
pub(super) const BODY: Shape = Shape {
    open: "{",
    close: "}",
    pad: true,
    line_sep: "",
    always_break: true,
};

/// A brace list: `{ a, b }`, one element per line when broken.
pub(super) const BRACES: Shape = Shape {
    open: "{",
    close: "}",
    pad: true,
    line_sep: "",
    always_break: false,
};
/// An argument list: `(a, b)`, a comma after each element when broken.
pub(super) const PARENS: Shape = Shape {
    open: "(",
    close: ")",
    pad: false,
    line_sep: ",",
    always_break: false,
};

/// The comments of the text being formatted, and which of them are placed.
pub(super) struct Printer<'s> {
    pub(super) text: Text<'s>,
    pub(super) comments: Vec<Comment<'s>>,
    used: Vec<bool>,
    /// Where the item being printed starts: pest's offsets are relative to it.
    pub(super) base: usize,
    /// The column a one-line list must end by.
    width: usize,
}

/// A bracketed list to lay out.
pub(super) struct List<'a, 'p> {
    /// What its first line starts with (a keyword, a name).
    pub(super) head: &'a str,
    /// The offsets of its opening and closing brackets.
    pub(super) brackets: (usize, usize),
    pub(super) elems: Elems<'p>,
    /// The indentation of the line it starts on, and the column its first line
    /// is written at (`head` counted).
    pub(super) at: (usize, usize),
    pub(super) shape: &'a Shape,
    /// What separates the elements on one line.
    pub(super) seps: &'a [&'a str],
}

impl<'s> Printer<'s> {
    /// A printer of `src[from..to]`, none of its comments placed yet.
    pub(super) fn new(src: &'s str, from: usize, to: usize) -> Printer<'s> {
        let comments = super::comments::scan(src, from, to);
        Printer {
            text: Text::new(src),
            used: vec![false; comments.len()],
            comments,
            base: 0,
            width: WIDTH,
        }
    }

    /// A printer of `src` that sees no comment and no width: every list fits on one line.
    pub(super) fn unbounded(src: &'s str) -> Printer<'s> {
        Printer {
            text: Text::new(src),
            comments: Vec::new(),
            used: Vec::new(),
            base: 0,
            width: usize::MAX,
        }
    }
}

impl Printer<'_> {
    /// The pair's offsets in the file, without trailing blanks and comments.
    pub(super) fn range(&self, pair: &pest::iterators::Pair<Rule>) -> (usize, usize) {
        let start = self.base + pair.as_span().start();
        (start, start + pair_len(pair))
    }

    /// The offset of the bracket `c` at or after `from`, past blanks and comments.
    pub(super) fn bracket(&self, from: usize, c: u8) -> usize {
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
    pub(super) fn gap(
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
    pub(super) fn strays(&mut self, from: usize, to: usize) -> Vec<usize> {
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
    pub(super) fn push_rows(&self, out: &mut Lines, rows: &[usize], indent: usize) {
        for (j, &k) in rows.iter().enumerate() {
            let c = &self.comments[k];
            if j > 0 && self.text.blank_above(c.start) {
                out.push(String::new());
            }
            out.push(format!("{:indent$}{}", "", c.text));
        }
    }

    /// The `list` with its comments, each element laid out by `render` at the
    /// list's inner indentation: on one line if it fits, else one element per line.
    pub(super) fn list<'p>(
        &mut self,
        list: List<'_, 'p>,
        render: impl Fn(&mut Self, pest::iterators::Pair<'p, Rule>, usize) -> Lines,
    ) -> Lines {
        let (indent, col) = list.at;
        let inner = indent + INDENT;
        let (open, close) = list.brackets;
        // No comment between the brackets (the common case): none to place, and
        // the elements' ends (a scan of their text for comments) are not needed.
        let quiet = !self.any_unused(open + 1, close);
        let ranges = self.elem_ranges(&list.elems, quiet);
        let (mut pieces, dangling) = self.place_between(&ranges, list.brackets, quiet);
        for ((piece, elem), &(start, end)) in pieces.iter_mut().zip(list.elems).zip(&ranges) {
            piece.lines = render(self, elem, inner);
            if !quiet {
                piece.leading.extend(self.strays(start, end));
            }
        }
        if dangling.is_empty()
            && let Some(one) =
                one_line(list.head, &pieces, list.shape, list.seps, (col, self.width))
        {
            return smallvec![one];
        }
        self.broken(list.head, pieces, &dangling, indent, list.shape)
    }

    /// Each element's offsets in the file; only its start (as both ends) when
    /// `quiet`, as no comment is placed against its end.
    fn elem_ranges(&self, elems: &Elems, quiet: bool) -> SmallVec<[(usize, usize); 8]> {
        elems
            .iter()
            .map(|e| {
                if quiet {
                    let start = self.base + e.as_span().start();
                    (start, start)
                } else {
                    self.range(e)
                }
            })
            .collect()
    }

    /// A piece for each element, and the comments between the `brackets` placed
    /// (none when `quiet`): one on the line an element ends on trails it, the
    /// others lead the next element; those after the last element are returned
    /// as dangling. Comments inside an element are left to it.
    fn place_between(
        &mut self,
        ranges: &[(usize, usize)],
        (open, close): (usize, usize),
        quiet: bool,
    ) -> (Vec<Piece>, Vec<usize>) {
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
        (pieces, dangling)
    }

    /// The list broken one element per line, indented one level deeper than
    /// `indent`: each piece's leading comments above it, its trailing comment
    /// aligned after it, blank lines kept where the text had them, then the
    /// `dangling` comments and the closing bracket at `indent`.
    fn broken(
        &self,
        head: &str,
        mut pieces: Vec<Piece>,
        dangling: &[usize],
        indent: usize,
        shape: &Shape,
    ) -> Lines {
        let inner = indent + INDENT;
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
        self.push_rows(&mut out, dangling, inner);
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

/// The list on one line after `head`, if it may take one (each element one line,
/// no comment, not a body that always breaks) and then ends by column `width`
/// when written at column `col`.
fn one_line(
    head: &str,
    pieces: &[Piece],
    shape: &Shape,
    seps: &[&str],
    (col, width): (usize, usize),
) -> Option<String> {
    let plain = (!shape.always_break || pieces.is_empty())
        && pieces
            .iter()
            .all(|p| p.lines.len() == 1 && p.leading.is_empty() && p.trailing.is_none());
    if !plain {
        return None;
    }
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
    (col.saturating_add(cols(&one[head.len()..])) <= width).then_some(one)
}

/// `line` after `indent` blanks.
fn indented(indent: usize, line: &str) -> String {
    let mut row = String::with_capacity(indent + line.len());
    row.extend(std::iter::repeat_n(' ', indent));
    row.push_str(line);
    row
}

/// The columns a line takes: its characters, not its bytes (`µm`).
pub(super) fn cols(s: &str) -> usize {
    s.chars().count()
}

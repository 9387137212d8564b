//! The comments of a file, which the grammar skips, and the line facts the
//! formatter keeps: which lines are blank, which offsets share a line.

/// A `#` comment: where it starts, and its text without trailing blanks.
pub(super) struct Comment<'s> {
    pub(super) start: usize,
    pub(super) text: &'s str,
}

/// Every comment of `src[from..to]` in order: `#` outside a string, to the end
/// of its line. `from` must lie outside a string (an item's start does).
pub(super) fn scan(src: &str, from: usize, to: usize) -> Vec<Comment<'_>> {
    let b = &src.as_bytes()[..to];
    let (mut out, mut i) = (Vec::new(), from);
    while i < b.len() {
        match b[i] {
            b'"' => {
                i += 1;
                // The grammar's string: no raw newline, `\` escapes any character.
                while i < b.len() && b[i] != b'"' && b[i] != b'\n' {
                    i += if b[i] == b'\\' { 2 } else { 1 };
                }
                i += 1;
            }
            b'#' => {
                let start = i;
                while i < b.len() && b[i] != b'\n' {
                    i += 1;
                }
                out.push(Comment {
                    start,
                    text: src[start..i].trim_end(),
                });
            }
            _ => i += 1,
        }
    }
    out
}

/// The text with the start of every line.
pub(super) struct Text<'s> {
    pub(super) src: &'s str,
    line_starts: Vec<usize>,
}

impl<'s> Text<'s> {
    pub(super) fn new(src: &'s str) -> Text<'s> {
        let line_starts = std::iter::once(0)
            .chain(src.match_indices('\n').map(|(i, _)| i + 1))
            .collect();
        Text { src, line_starts }
    }

    fn line(&self, offset: usize) -> usize {
        self.line_starts.partition_point(|&s| s <= offset) - 1
    }

    /// Whether the two offsets are on one line.
    pub(super) fn same_line(&self, a: usize, b: usize) -> bool {
        self.line(a) == self.line(b)
    }

    /// Whether `offset` begins its line and the line above is blank.
    pub(super) fn blank_above(&self, offset: usize) -> bool {
        let line = self.line(offset);
        if line == 0 || !self.src[self.line_starts[line]..offset].trim().is_empty() {
            return false;
        }
        let (from, to) = (self.line_starts[line - 1], self.line_starts[line]);
        self.src[from..to].trim().is_empty()
    }
}

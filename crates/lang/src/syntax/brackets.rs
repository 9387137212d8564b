//! The brackets of a skill text outside its comments and strings, read the way
//! the grammar reads them (a string ends at its quote or at the end of its line),
//! for what must look at brackets before or without a parse: the nesting limit,
//! the bracket left open, where an editor's cursor is.

/// The `{`, `(`, `[`, `}`, `)` and `]` of `text` from `from` on, as (offset, byte).
pub fn brackets(text: &[u8], from: usize) -> Brackets<'_> {
    Brackets {
        b: text,
        i: from,
        open_string: None,
    }
}

/// An iterator over brackets; see [`brackets`].
#[derive(Clone, Debug)]
pub struct Brackets<'a> {
    b: &'a [u8],
    i: usize,
    open_string: Option<usize>,
}

impl Brackets<'_> {
    /// Where the string the text ends in began, once the iterator has run to the end.
    pub fn open_string(&self) -> Option<usize> {
        self.open_string
    }
}

impl Iterator for Brackets<'_> {
    type Item = (usize, u8);

    fn next(&mut self) -> Option<(usize, u8)> {
        let b = self.b;
        while self.i < b.len() {
            let at = self.i;
            match b[at] {
                b'#' => {
                    self.i = b[at..]
                        .iter()
                        .position(|&c| c == b'\n')
                        .map_or(b.len(), |n| at + n + 1);
                }
                b'"' => {
                    let mut j = at + 1;
                    while j < b.len() && b[j] != b'"' && b[j] != b'\n' {
                        j += if b[j] == b'\\' { 2 } else { 1 };
                    }
                    if j >= b.len() {
                        self.open_string = Some(at);
                    }
                    self.i = j + 1;
                }
                c @ (b'{' | b'(' | b'[' | b'}' | b')' | b']') => {
                    self.i = at + 1;
                    return Some((at, c));
                }
                _ => self.i = at + 1,
            }
        }
        None
    }
}

/// Whether the bracket `c` opens (else it closes).
pub fn opens(c: u8) -> bool {
    matches!(c, b'{' | b'(' | b'[')
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comments_and_strings_hide_their_brackets() {
        let text = "a { \"{ \\\" (\" # ( [\n ] ) \"open [";
        let mut it = brackets(text.as_bytes(), 0);
        let found: Vec<(usize, u8)> = it.by_ref().collect();
        assert_eq!(found, vec![(2, b'{'), (20, b']'), (22, b')')]);
        assert_eq!(it.open_string(), Some(24));
        let unclosed_line = "\"{\n(";
        assert_eq!(
            brackets(unclosed_line.as_bytes(), 0).collect::<Vec<_>>(),
            vec![(3, b'(')]
        );
        assert_eq!(brackets(text.as_bytes(), 3).next(), Some((20, b']')));
    }
}

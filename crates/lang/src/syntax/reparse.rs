//! Parsing a file being edited again only where it changed: an editor sends
//! the whole text after every keystroke, and most of it is what it was.

use super::ast::File;
use super::parser::{self, Item, Step};
use super::shift::Shift;
use crate::diag::{Diagnostic, FileId};

/// The last version of one file and its parse, item by item; [`crate::reload`]
/// parses the next version again from the first item the edit touched to the
/// first one after it that starts where it started before.
#[derive(Debug, Default)]
pub struct Reparse {
    last: Option<(FileId, String, Vec<Step>)>,
}

impl Reparse {
    /// `src` parsed as [`parser::parse`] would, reusing the last version's items
    /// that the edit did not reach.
    pub(super) fn parse(&mut self, file: FileId, src: &str) -> (File, Vec<Diagnostic>) {
        let steps = match self.last.take() {
            Some((id, old, steps)) if id == file => match parser::check_nesting(file, src) {
                Some(d) => return (File::default(), vec![d]),
                None => again(file, &old, steps, src),
            },
            _ => match parser::steps(file, src) {
                Ok(steps) => steps,
                Err(d) => return (File::default(), vec![d]),
            },
        };
        let parsed = parser::assemble(steps.iter().cloned());
        self.last = Some((file, src.to_string(), steps));
        parsed
    }

    /// Forgets the last version (a text that is not UTF-8 has no parse).
    pub(super) fn forget(&mut self) {
        self.last = None;
    }
}

/// The steps of `src`, given those of `old`.
fn again(file: FileId, old: &str, steps: Vec<Step>, src: &str) -> Vec<Step> {
    let (a, b) = (old.as_bytes(), src.as_bytes());
    let prefix = a.iter().zip(b).take_while(|(x, y)| x == y).count();
    let room = a.len().min(b.len()) - prefix;
    let suffix = (a.iter().rev().zip(b.iter().rev()))
        .take(room)
        .take_while(|(x, y)| x == y)
        .count();
    let by = b.len() as isize - a.len() as isize;
    // The old text from here on is the new text's end, moved by `by`.
    let kept = a.len() - suffix;
    // An item parsed to the same steps if its text and the character after it are
    // unchanged (a keyword's `!ident_char` looks one further). A syntax error's
    // message and recovery may have read further: parsed again.
    let reused = steps
        .iter()
        .take_while(|s| s.item.as_ref().is_some_and(Item::parsed) && s.to < prefix)
        .count();
    let mut pos = steps[..reused].last().map_or(0, |s| s.to);
    let mut old = steps.into_iter();
    let mut out: Vec<Step> = old.by_ref().take(reused).collect();
    let rest: Vec<Step> = old.collect();
    // A step wholly in the kept end, from the start of its line on (an unclosed
    // bracket's message compares indentations), gives what it gave before: the
    // line must begin there in the new text too, not have text glued before it.
    let starts_kept = |s: &Step| {
        let line = a[..s.from]
            .iter()
            .rposition(|&c| c == b'\n')
            .map_or(0, |i| i + 1);
        let moved = line as isize + by;
        line > kept || (line == kept && (moved == 0 || b[moved as usize - 1] == b'\n'))
    };
    loop {
        let at = pos as isize - by;
        if at >= kept as isize
            && let Ok(j) = rest.binary_search_by_key(&(at as usize), |s| s.from)
            && starts_kept(&rest[j])
        {
            out.extend(rest.into_iter().skip(j).map(|mut s| {
                s.from = (s.from as isize + by) as usize;
                s.to = (s.to as isize + by) as usize;
                s.item.shift(by);
                s.diags.shift(by);
                s
            }));
            return out;
        }
        let step = parser::step_at(file, src, pos);
        pos = step.to;
        let last = step.last;
        out.push(step);
        if last {
            return out;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `new` parsed again after `old`, and parsed whole, as their `Debug` texts.
    fn again_and_whole(cache: &mut Reparse, new: &str) -> [String; 2] {
        [
            format!("{:?}", cache.parse(FileId(0), new)),
            format!("{:?}", parser::parse(FileId(0), new)),
        ]
    }

    /// Text glued before the line a kept step starts on changes its indentation;
    /// a letter right after `library` makes it a name (the keyword looks one further).
    #[test]
    fn an_edit_next_to_a_kept_step_parses_it_again() {
        for (old, new) in [
            ("library\nskill a {}\n", "libraryx\nskill a {}\n"),
            (
                " skill b { children { M\n }\n",
                "skill a {} skill b { children { M\n }\n",
            ),
            (
                "skill x\nskill b { children { M\n  }\n",
                "skill x {\n  }skill b { children { M\n  }\n",
            ),
        ] {
            let mut cache = Reparse::default();
            cache.parse(FileId(0), old);
            let [again, whole] = again_and_whole(&mut cache, new);
            assert_eq!(again, whole);
        }
    }

    /// Sixty skills of a few lines each, each naming the next as a child.
    fn generated() -> String {
        let mut generated = String::new();
        for i in 0..60 {
            generated.push_str(&format!(
                "# skill {i}\nskill s{i} : T {{\n    params {{ g: Gripper, f: {i} N }}\n    pre {{ isGrounded(g) }}\n    children {{ s{}, ConfigMotion(k.z: {i} N/m), Wait(1 s) }}\n}}\n\n",
                i + 1
            ));
        }
        generated
    }

    /// Random edits: a deletion of up to 20 bytes, or an insertion of a piece
    /// of text that opens, closes or breaks something.
    struct Edits {
        seed: u64,
    }

    impl Edits {
        const PIECES: [&str; 20] = [
            "{",
            "}",
            "(",
            ")",
            "[",
            "\n",
            " ",
            "#",
            "\"",
            "skill s9 { ",
            "\nskill",
            "library\n",
            "use \"x.skill\"\n",
            "x",
            "1",
            ",",
            ":",
            "é",
            "1e999 N",
            "nan",
        ];

        /// A pseudo-random number below `n` (xorshift).
        fn next(&mut self, n: usize) -> usize {
            self.seed ^= self.seed << 13;
            self.seed ^= self.seed >> 7;
            self.seed ^= self.seed << 17;
            (self.seed % n.max(1) as u64) as usize
        }

        /// Edits `text` once, at a random character boundary.
        fn apply(&mut self, text: &mut String) {
            let mut at = self.next(text.len() + 1);
            while !text.is_char_boundary(at) {
                at -= 1;
            }
            if self.next(3) == 0 {
                let mut to = (at + 1 + self.next(20)).min(text.len());
                while !text.is_char_boundary(to) {
                    to += 1;
                }
                text.replace_range(at..to, "");
            } else {
                text.insert_str(at, Self::PIECES[self.next(Self::PIECES.len())]);
            }
        }
    }

    /// Every version of a text edited at random parses, again only where it
    /// changed, to exactly what parsing it whole gives: spans and diagnostics too.
    #[test]
    fn an_edited_text_parses_as_the_whole_text_does() {
        let texts = [
            include_str!("../../../../skills/insert.skill").to_string(),
            generated(),
        ];
        let mut edits = Edits {
            seed: 0x9e37_79b9_7f4a_7c15_u64,
        };
        for original in texts {
            let mut cache = Reparse::default();
            let mut text = original.clone();
            for round in 0..400 {
                if round % 97 == 96 {
                    text = original.clone();
                } else {
                    edits.apply(&mut text);
                }
                let [again, whole] = again_and_whole(&mut cache, &text);
                assert_eq!(again, whole, "round {round}:\n{text}");
            }
        }
    }
}

//! One byte per trial, run-length encoded: a shard's record costs its runs of
//! equal outcomes, not its trial count (the trials not run yet are one run, and
//! trials finish roughly in index order). In a file, `["3S", "F", "996."]`: each
//! run its length (omitted when 1) and its byte; a plain string of one byte per
//! trial (`"SSSF..."`, as the first shard files were written) reads as well.

use std::fmt;

use serde::de::{self, SeqAccess, Visitor};
use serde::ser::SerializeSeq;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// A run: its byte, up to (not including) index `end`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Run {
    end: u64,
    byte: u8,
}

/// A column of bytes as runs, each unlike the next.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub(crate) struct Runs {
    runs: Vec<Run>,
}

/// Why a run of a file's record cannot be read.
#[derive(Debug)]
enum RunError {
    /// Its last character, the byte, is not ASCII (or it is empty).
    Byte(String),
    /// Its length is not a positive whole number.
    Length(String),
    /// The runs together are too long to count.
    Overflow,
}

impl fmt::Display for RunError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RunError::Byte(t) => write!(f, "the run `{t}` does not end in an ASCII letter"),
            RunError::Length(t) => write!(f, "the run `{t}` has no positive length"),
            RunError::Overflow => f.write_str("the runs are too long to count"),
        }
    }
}

impl Runs {
    /// `len` times `byte`.
    pub(crate) fn filled(len: u64, byte: u8) -> Runs {
        let mut r = Runs::default();
        r.push(len, byte);
        r
    }

    /// One byte per index, as a plain string holds them.
    fn from_bytes(bytes: &[u8]) -> Runs {
        let mut r = Runs::default();
        for &b in bytes {
            r.push(1, b);
        }
        r
    }

    /// Appends `n` times `byte` (`n` checked by the caller not to overflow).
    fn push(&mut self, n: u64, byte: u8) {
        let end = self.len() + n;
        match self.runs.last_mut() {
            _ if n == 0 => {}
            Some(last) if last.byte == byte => last.end = end,
            _ => self.runs.push(Run { end, byte }),
        }
    }

    /// How many bytes the column has.
    pub(crate) fn len(&self) -> u64 {
        self.runs.last().map_or(0, |r| r.end)
    }

    /// The runs as `(from, to, byte)`, in order.
    pub(crate) fn spans(&self) -> impl Iterator<Item = (u64, u64, u8)> + '_ {
        let starts = std::iter::once(0).chain(self.runs.iter().map(|r| r.end));
        starts
            .zip(&self.runs)
            .map(|(from, r)| (from, r.end, r.byte))
    }

    /// Sets index `j` (within the column) to `byte`, splitting its run.
    pub(crate) fn set(&mut self, j: u64, byte: u8) {
        let i = self.runs.partition_point(|r| r.end <= j);
        let Some(&run) = self.runs.get(i) else {
            return;
        };
        if run.byte == byte {
            return;
        }
        let from = if i == 0 { 0 } else { self.runs[i - 1].end };
        let before = (j > from).then_some(Run {
            end: j,
            byte: run.byte,
        });
        let after = (run.end > j + 1).then_some(run);
        let kept = before
            .into_iter()
            .chain([Run { end: j + 1, byte }])
            .chain(after);
        self.runs.splice(i..=i, kept);
        self.coalesce(i.saturating_sub(1), i + 3);
    }

    /// Joins equal neighbours among runs `from..to`.
    fn coalesce(&mut self, from: usize, to: usize) {
        let mut k = from;
        while k + 1 < to.min(self.runs.len()) {
            if self.runs[k].byte == self.runs[k + 1].byte {
                self.runs.remove(k);
            } else {
                k += 1;
            }
        }
    }

    /// Both columns' stretches `(from, to, a, b)` over which neither changes, up
    /// to the shorter one's end.
    pub(crate) fn zip<'a>(
        &'a self,
        other: &'a Runs,
    ) -> impl Iterator<Item = (u64, u64, u8, u8)> + 'a {
        let (mut i, mut k, mut from) = (0, 0, 0);
        std::iter::from_fn(move || {
            let (a, b) = (self.runs.get(i)?, other.runs.get(k)?);
            let to = a.end.min(b.end);
            let stretch = (from, to, a.byte, b.byte);
            i += usize::from(a.end == to);
            k += usize::from(b.end == to);
            from = to;
            Some(stretch)
        })
    }
}

/// One run as a file writes it: `3S`, or `S` for one.
fn token(n: u64, byte: u8) -> String {
    let b = char::from(byte);
    if n == 1 {
        b.to_string()
    } else {
        format!("{n}{b}")
    }
}

/// A run as a file writes it, read back.
fn parse_token(t: &str) -> Result<(u64, u8), RunError> {
    let byte = t.bytes().last().filter(u8::is_ascii);
    let Some(byte) = byte else {
        return Err(RunError::Byte(t.to_owned()));
    };
    let digits = &t[..t.len() - 1];
    if digits.is_empty() {
        return Ok((1, byte));
    }
    match digits.parse::<u64>() {
        Ok(n) if n > 0 && digits.bytes().all(|d| d.is_ascii_digit()) => Ok((n, byte)),
        _ => Err(RunError::Length(t.to_owned())),
    }
}

impl Serialize for Runs {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut seq = s.serialize_seq(Some(self.runs.len()))?;
        for (from, to, byte) in self.spans() {
            seq.serialize_element(&token(to - from, byte))?;
        }
        seq.end()
    }
}

/// Reads either form: a list of runs, or a plain string.
struct RunsVisitor;

impl<'de> Visitor<'de> for RunsVisitor {
    type Value = Runs;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a list of runs such as [\"3S\", \"F\"], or one letter per trial")
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<Runs, E> {
        Ok(Runs::from_bytes(v.as_bytes()))
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Runs, A::Error> {
        let mut runs = Runs::default();
        while let Some(t) = seq.next_element::<String>()? {
            let (n, byte) = parse_token(&t).map_err(de::Error::custom)?;
            runs.len()
                .checked_add(n)
                .ok_or_else(|| de::Error::custom(RunError::Overflow))?;
            runs.push(n, byte);
        }
        Ok(runs)
    }
}

impl<'de> Deserialize<'de> for Runs {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(RunsVisitor)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn expand(r: &Runs) -> String {
        r.spans()
            .map(|(a, b, c)| char::from(c).to_string().repeat((b - a) as usize))
            .collect()
    }

    #[test]
    fn setting_any_index_keeps_equal_neighbours_joined() {
        let mut r = Runs::filled(8, b'.');
        let mut want = *b"........";
        for (j, b) in [
            (0, b'S'),
            (2, b'S'),
            (1, b'S'),
            (7, b'F'),
            (3, b'F'),
            (3, b'T'),
            (6, b'F'),
            (5, b'F'),
            (4, b'F'),
        ] {
            r.set(j, b);
            want[j as usize] = b;
            assert_eq!(expand(&r), String::from_utf8_lossy(&want));
            assert!(
                r.runs
                    .windows(2)
                    .all(|w| w[0].byte != w[1].byte && w[0].end < w[1].end)
            );
        }
        assert_eq!(r.runs.len(), 3);
        r.set(8, b'S');
        assert_eq!(r.len(), 8);
    }

    #[test]
    fn runs_write_as_tokens_and_read_back() {
        let r = Runs::from_bytes(b"SST..");
        let tokens: Vec<String> = r.spans().map(|(a, b, c)| token(b - a, c)).collect();
        assert_eq!(tokens, ["2S", "T", "2."]);
        for t in &tokens {
            let (n, b) = parse_token(t).unwrap();
            assert_eq!(token(n, b), *t);
        }
        assert_eq!(parse_token("31").unwrap(), (3, b'1'));
        for bad in [
            "0S",
            "x2",
            "",
            "-1S",
            "+1S",
            "99999999999999999999S",
            "2\u{e9}",
        ] {
            assert!(parse_token(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn zip_gives_the_stretches_where_neither_changes() {
        let a = Runs::from_bytes(b"SSS..");
        let b = Runs::from_bytes(b"1...0");
        let z: Vec<_> = a.zip(&b).collect();
        assert_eq!(
            z,
            [
                (0, 1, b'S', b'1'),
                (1, 3, b'S', b'.'),
                (3, 4, b'.', b'.'),
                (4, 5, b'.', b'0')
            ]
        );
    }
}

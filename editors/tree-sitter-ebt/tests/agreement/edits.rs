//! Texts one edit away from real ones: both parsers must still agree.

use crate::files::{skill_blocks, skill_files};
use crate::oracle::Tally;

/// Every construct of the language in a few lines, written the way pest allows
/// and the docs do not show: commas left out, units after blanks, keywords as
/// names, `true` and `nan` as argument names, a unit on the vector's next line.
pub(crate) const DENSE: &str = r#"use "m.skill" library
skill pre : T {
  params { g: Gripper, c: Cylinder("c_2") f: 80 N v: [0, 0, 0.2]
    m s: "a\"b" on: true user: 1e-3 mm/s^2 e: [,] w: -Infinity }
  pre { not not isGrounded(g) property(> g[ForceNorm] 10N) relation(c dx g) }
  post { hasProperty(g, P), property(!= g [1, 2, 3] x nan) }
  processor: RetryOnFail(Serial* 3,)
  children { b, ConfigMotion(k.z: 0 N/m, c_F.3: -8.5e1 N*m/rad,
    x_off: [1 mm, 2 µm, +3 m/s^-2,], true: false, nan: inf) Wait(5 s) # a comment
  }
}
primitive p { exec: Foo(a, b,) processor: Timeout(->*(?), 5 s) }
"#;

/// Characters that start, end or join tokens.
const INSERTED: [char; 14] = [
    ' ', '\n', '\t', ':', ',', '#', '"', '[', ']', '(', '*', '.', 'x', '1',
];

/// Every text with one character of `src` deleted.
fn deletions(src: &str) -> impl Iterator<Item = (usize, String)> + '_ {
    src.char_indices().map(move |(i, c)| {
        let mut s = String::with_capacity(src.len());
        s.push_str(&src[..i]);
        s.push_str(&src[i + c.len_utf8()..]);
        (i, s)
    })
}

#[test]
fn every_deletion_in_insert_skill() {
    let files = skill_files("skills");
    let (name, text) = files
        .iter()
        .find(|(n, _)| n.ends_with("/insert.skill"))
        .expect("skills/insert.skill exists");
    let mut t = Tally::default();
    for (at, s) in deletions(text) {
        t.check(&format!("{name} without byte {at}"), &s);
    }
    t.assert_agreement(text.chars().count());
    assert!(
        t.accepted > 100 && t.refused > 100,
        "{} / {}",
        t.accepted,
        t.refused
    );
}

#[test]
fn every_deletion_in_the_documented_examples() {
    let mut t = Tally::default();
    let mut n = 0;
    for b in skill_blocks() {
        for (at, s) in deletions(&b.body) {
            n += 1;
            t.check(&format!("{} without byte {at}", b.place), &s);
        }
    }
    t.assert_agreement(n);
    assert!(
        t.accepted > 100 && t.refused > 100,
        "{} / {}",
        t.accepted,
        t.refused
    );
}

#[test]
fn every_deletion_and_insertion_in_a_dense_text() {
    let mut t = Tally::default();
    t.check("the dense text", DENSE);
    assert_eq!(t.accepted, 1, "the dense text is valid");
    let mut n = 1;
    for (at, s) in deletions(DENSE) {
        n += 1;
        t.check(&format!("dense without byte {at}"), &s);
    }
    let mut at = 0;
    loop {
        for c in INSERTED {
            let mut s = DENSE.to_string();
            s.insert(at, c);
            n += 1;
            t.check(&format!("dense with {c:?} at byte {at}"), &s);
        }
        match DENSE[at..].chars().next() {
            Some(c) => at += c.len_utf8(),
            None => break,
        }
    }
    t.assert_agreement(n);
    assert!(
        t.accepted > 100 && t.refused > 100,
        "{} / {}",
        t.accepted,
        t.refused
    );
}

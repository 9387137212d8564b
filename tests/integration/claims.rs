//! The prose cannot drift from the data: every number the README and the docs quote
//! from `docs/data/` carries, right after it, a comment naming where it comes from,
//! `76<!-- table2_ab bins.1.pooled.difference.estimate % -->`: the file (in
//! docs/data, without `.json`), the path to the value (object keys and array
//! indices, dot-separated) and its scale (`%` times 100, `mm` times 1000, or none).
//! The number must equal the value rounded to the number's decimals. Within a
//! `<!-- claims -->` ... `<!-- /claims -->` stretch, every percentage and every count
//! of points must carry one.

use crate::binary::root;

/// The files whose claims are checked.
const DOCS: [&str; 3] = [
    "README.md",
    "docs/reproduction.md",
    "docs/operating-point.md",
];

/// One quoted number and where it says it comes from.
struct Claim {
    doc: &'static str,
    line: usize,
    number: String,
    file: String,
    path: String,
    scale: f64,
}

fn claims(doc: &'static str, text: &str) -> Vec<Claim> {
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let mut from = 0;
        while let Some(at) = line[from..].find("<!-- ").map(|a| from + a) {
            // What precedes the comment on its line, to the previous comment's end.
            let before = &line[from..at];
            let whole_before = &line[..at];
            let after = &line[at + 5..];
            let Some(end) = after.find(" -->") else { break };
            let body = &after[..end];
            from = at + 5 + end + 4;
            let words: Vec<&str> = body.split_whitespace().collect();
            let names_data = (2..=3).contains(&words.len())
                && root().join(format!("docs/data/{}.json", words[0])).exists();
            if !names_data {
                continue; // another kind of comment (a table's marker)
            }
            let digits: String = before
                .chars()
                .rev()
                .take_while(|c| c.is_ascii_digit() || *c == '.')
                .collect::<Vec<_>>()
                .into_iter()
                .rev()
                .collect();
            assert!(
                !digits.is_empty(),
                "{doc}:{}: <!-- {body} --> follows no number: write it right after the digits",
                i + 1
            );
            // A sign only where a number starts: `3-12` is a range, `(-0.7` a sign.
            let lead = &whole_before[..whole_before.len() - digits.len()];
            let sign = match lead.chars().last() {
                Some(s @ ('-' | '+')) => {
                    let prior = lead[..lead.len() - 1].chars().last();
                    if prior.is_none_or(|p| p.is_whitespace() || p == '(') {
                        Some(s)
                    } else {
                        None
                    }
                }
                _ => None,
            };
            let number = sign.map_or(digits.clone(), |s| format!("{s}{digits}"));
            let scale = match words.get(2) {
                None => 1.0,
                Some(&"%") => 100.0,
                Some(&"mm") => 1000.0,
                Some(s) => panic!("{doc}:{}: unknown scale `{s}` in <!-- {body} -->", i + 1),
            };
            out.push(Claim {
                doc,
                line: i + 1,
                number,
                file: words[0].to_string(),
                path: words[1].to_string(),
                scale,
            });
        }
    }
    out
}

fn value(file: &str, path: &str) -> Option<f64> {
    let text = std::fs::read_to_string(root().join(format!("docs/data/{file}.json"))).ok()?;
    let mut v: serde_json::Value = serde_json::from_str(&text).ok()?;
    for key in path.split('.') {
        v = match key.parse::<usize>() {
            Ok(i) => v.get(i)?.clone(),
            Err(_) => v.get(key)?.clone(),
        };
    }
    v.as_f64()
}

#[test]
fn every_quoted_number_is_its_data() {
    let mut checked = 0;
    for doc in DOCS {
        let text = std::fs::read_to_string(root().join(doc)).unwrap();
        for c in claims(doc, &text) {
            let v = value(&c.file, &c.path).unwrap_or_else(|| {
                panic!(
                    "{}:{}: no number at {} in docs/data/{}.json",
                    c.doc, c.line, c.path, c.file
                )
            });
            let decimals = c.number.split_once('.').map_or(0, |(_, d)| d.len());
            let quoted: f64 = c
                .number
                .trim_start_matches('+')
                .parse()
                .unwrap_or_else(|_| panic!("{}:{}: `{}` is not a number", c.doc, c.line, c.number));
            let want = format!("{:.*}", decimals, v * c.scale);
            let want: f64 = want.parse().unwrap();
            assert!(
                (quoted - want).abs() < 1e-9 || (quoted == 0.0 && want == 0.0),
                "{}:{}: quotes {} where docs/data/{}.json's {} gives {want} (run docs/regenerate.sh, then update the prose)",
                c.doc,
                c.line,
                c.number,
                c.file,
                c.path
            );
            checked += 1;
        }
    }
    assert!(checked >= 30, "{checked} claims checked");
}

#[test]
fn every_rate_in_a_claims_stretch_is_sourced() {
    for doc in DOCS {
        let text = std::fs::read_to_string(root().join(doc)).unwrap();
        let mut inside = false;
        for (i, line) in text.lines().enumerate() {
            match line.trim() {
                "<!-- claims -->" => inside = true,
                "<!-- /claims -->" => inside = false,
                _ => {}
            }
            if !inside {
                continue;
            }
            // A number directly before ` %` or ` points` must be a claim's:
            // `97<!-- ... --> %`, never `97 %`. The markers themselves are left
            // out: `<!-- robustness_a interval.0 % -->` names a path and a scale.
            let line = &without_comments(line);
            let bytes = line.as_bytes();
            for unit in [" %", " points"] {
                let mut from = 0;
                while let Some(at) = line[from..].find(unit) {
                    let at = from + at;
                    from = at + unit.len();
                    // "95 % CI", "a 95 % interval": a confidence level, not a result.
                    let level = [" CI", " interval", " Wilson", " confidence"]
                        .iter()
                        .any(|w| line[from..].starts_with(w));
                    if at > 0 && bytes[at - 1].is_ascii_digit() && !level {
                        panic!(
                            "{doc}:{}: a number before `{}` without its source: `{}`",
                            i + 1,
                            unit.trim(),
                            line.trim()
                        );
                    }
                }
            }
        }
        assert!(!inside, "{doc}: a `<!-- claims -->` stretch is not closed");
    }
}

/// `line` with every `<!-- ... -->` replaced by `<>`, so that a marker's path is
/// not read as prose.
fn without_comments(line: &str) -> String {
    let mut out = String::with_capacity(line.len());
    let mut rest = line;
    while let Some(at) = rest.find("<!--") {
        out.push_str(&rest[..at]);
        out.push_str("<>");
        rest = rest[at..]
            .find("-->")
            .map_or("", |end| &rest[at + end + 3..]);
    }
    out.push_str(rest);
    out
}

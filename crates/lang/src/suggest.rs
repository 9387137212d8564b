//! "Did you mean": the closest known name to a misspelt one.

use crate::units::{self, Dim};

/// Names longer than this get no suggestion: comparing them would cost more than it helps.
const MAX_LEN: usize = 64;

/// The candidate closest to `word`, if one is close enough to be a likely typo.
pub fn closest<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    if word.len() > MAX_LEN {
        return None;
    }
    let lower = word.to_lowercase();
    let mut best: Option<(f64, &str)> = None;
    for c in candidates {
        if c.len() > MAX_LEN || c == word {
            continue;
        }
        // A difference of case only is the likeliest typo of all.
        let score = if c.to_lowercase() == lower {
            2.0
        } else {
            strsim::jaro_winkler(&lower, &c.to_lowercase())
        };
        // Ties go to the first name in alphabetical order: the candidates may come
        // from a hash map, whose order changes from run to run.
        if score >= 0.8 && best.is_none_or(|(s, b)| score > s || (score == s && c < b)) {
            best = Some((score, c));
        }
    }
    best.map(|(_, c)| c)
}

/// The help for a unit that is not one, in a place that expects `dim` (any
/// dimension when `None`): the closest unit of that dimension, or all of them.
pub(crate) fn unit_help(word: &str, dim: Option<Dim>) -> String {
    let fits = |name: &&str| dim.is_none_or(|d| units::parse_unit(name).is_ok_and(|(_, u)| u == d));
    let names: Vec<&str> = units::unit_names().filter(fits).collect();
    if let Some(close) = closest(word, names.iter().copied()) {
        return format!("did you mean `{close}`?");
    }
    match dim {
        Some(d) if !names.is_empty() => {
            format!("write {} in one of {}", d.describe(), names.join(", "))
        }
        _ => format!(
            "known units: {}",
            units::unit_names().collect::<Vec<_>>().join(", ")
        ),
    }
}

/// `Some("did you mean `x`?")` when a close name exists.
pub fn did_you_mean<'a>(
    word: &str,
    candidates: impl IntoIterator<Item = &'a str>,
) -> Option<String> {
    closest(word, candidates).map(|c| format!("did you mean `{c}`?"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_typos_and_case_slips() {
        let names = [
            "isGrounded",
            "isType",
            "hasProperty",
            "property",
            "relation",
        ];
        assert_eq!(closest("isGrouded", names), Some("isGrounded"));
        assert_eq!(closest("Relation", names), Some("relation"));
        assert_eq!(closest("frobnicate", names), None);
    }

    #[test]
    fn a_tie_does_not_depend_on_the_order_of_the_candidates() {
        let names = ["guarded_search", "guarded_circle"];
        let reversed = ["guarded_circle", "guarded_search"];
        let score = |c| strsim::jaro_winkler("guarded_down", c);
        assert_eq!(score(names[0]), score(names[1]), "the two are a tie");
        assert_eq!(closest("guarded_down", names), Some("guarded_circle"));
        assert_eq!(closest("guarded_down", reversed), Some("guarded_circle"));
    }
}

//! A world valid as written but refused with its `--set`s: the refusal is the
//! argument's, not the file's, so it names the argument and points into no file.

use super::*;

/// `diags` of a world refused with `sets`, blamed on the first `--set` that makes
/// it invalid when the file alone is valid (and left as they are otherwise).
pub(super) fn blame_sets(
    file: FileId,
    text: &str,
    sets: &[String],
    seed: u64,
    diags: Vec<Diagnostic>,
) -> Vec<Diagnostic> {
    let refused_as_set = |d: &Diagnostic| d.code == Code::BadSet;
    if sets.is_empty()
        || diags.iter().any(refused_as_set)
        || validated(file, text, &[], seed).is_err()
    {
        return diags;
    }
    // One more set at a time: the first that breaks the world is the one to name.
    for i in 0..sets.len() {
        if let Err(d) = validated(file, text, &sets[..=i], seed) {
            let of_key = key_of(file, text, &sets[i], &d);
            return d
                .into_iter()
                .map(|d| as_set(&sets[i], d, of_key.as_ref()))
                .collect();
        }
    }
    diags
}

/// The key of `set` and what the world says of it, for a refusal of its unit's dimension.
fn key_of(file: FileId, text: &str, set: &str, diags: &[Diagnostic]) -> Option<(String, KeyUnit)> {
    if !diags.iter().any(|d| d.code == Code::Dimension) {
        return None;
    }
    let (key, _) = set.split_once('=')?;
    let of_key = key_unit(file, text, key.trim());
    of_key.dim.map(|_| (key.trim().to_string(), of_key))
}

/// A diagnostic of the world as the fault of `--set set` (its code kept); a
/// refused unit names the dimension the key takes (`of_key`) before where the
/// world reads it.
fn as_set(set: &str, d: Diagnostic, of_key: Option<&(String, KeyUnit)>) -> Diagnostic {
    let prefix = format!("cannot apply `--set {set}`");
    if d.message.starts_with(&prefix) {
        return d;
    }
    let mut why = d.message.replace(" (the value comes from `--set`)", "");
    if d.code == Code::Dimension
        && let Some((key, takes)) = of_key.and_then(|(k, u)| Some((k, u.describe()?)))
    {
        why = format!("`{key}` is {takes}; {why}");
    }
    let mut d = d.without_labels();
    d.message = format!("{prefix}: {why}");
    d
}

/// Whether `d` refuses a `--set` argument rather than the world file (the
/// argument is named, the file is not pointed into).
pub fn refuses_a_set(d: &Diagnostic) -> bool {
    d.code == Code::BadSet
        || (d.message.starts_with("cannot apply `--set") && d.primary().is_none())
}

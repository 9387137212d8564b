//! Which bracket was left open, when an item runs into the end of the file or
//! into the next declaration: pest reports where it gave up, far from the cause.

/// The offset of the `{`, `(` or `[` in `src[from..to]` most likely left open:
/// the first whose `}` sits at another indentation than the line that opened it
/// (it was meant for an outer bracket; then `true`), else the innermost still open at `to`.
pub(super) fn unclosed(src: &str, from: usize, to: usize) -> Option<(usize, bool)> {
    let mut open: Vec<usize> = Vec::new();
    let mut suspect = None;
    for (i, c) in super::brackets::brackets(&src.as_bytes()[..to.min(src.len())], from) {
        if super::brackets::opens(c) {
            open.push(i);
        } else if let Some(o) = open.pop()
            && suspect.is_none()
            && first_on_line(src, i)
            && indentation(src, i) != indentation(src, o)
        {
            suspect = Some(o);
        }
    }
    if open.is_empty() {
        return None;
    }
    suspect
        .map(|o| (o, true))
        .or(open.last().map(|&o| (o, false)))
}

/// The indentation of the line holding `at`, in bytes.
fn indentation(src: &str, at: usize) -> usize {
    let start = src[..at].rfind('\n').map_or(0, |n| n + 1);
    src[start..].len() - src[start..].trim_start_matches([' ', '\t']).len()
}

fn first_on_line(src: &str, at: usize) -> bool {
    let start = src[..at].rfind('\n').map_or(0, |n| n + 1);
    src[start..at].trim().is_empty()
}

#[cfg(test)]
mod tests {
    use super::unclosed;

    #[test]
    fn the_bracket_closed_at_the_wrong_indentation_is_the_suspect() {
        let src = "skill a {\n    children { MotionCtrl\n}\n\nskill b {}";
        assert_eq!(
            unclosed(src, 0, src.find("skill b").unwrap()),
            src.find("{ M").map(|o| (o, true))
        );
        let src = "skill a {\n    children { MotionCtrl\n";
        assert_eq!(
            unclosed(src, 0, src.len()),
            src.find("{ M").map(|o| (o, false))
        );
        let src = "skill a {\n    children { MotionCtrl }\n";
        assert_eq!(unclosed(src, 0, src.len()), Some((8, false)));
        assert_eq!(unclosed("skill a { \"{\" # {\n}", 0, 20), None);
    }
}

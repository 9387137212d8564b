//! Allen's interval algebra: the 13 relations between two intervals, on three axes.
//!
//! Relation names are the paper's: `p pi m mi o oi s si d di f fi eq` followed
//! by the axis, as in `dy`. The skill language reads `relation(A, Rk, B)` as
//! "B's interval on axis k stands in relation R to A's" (the paper's example:
//! `relation(dst, dy, src)` holds when src is during dst on y).

use std::cmp::Ordering;

/// One of Allen's 13 relations of an interval X to an interval Y.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Allen {
    /// X precedes Y: X ends before Y starts.
    Precedes,
    /// Y precedes X.
    PrecededBy,
    /// X meets Y: X ends where Y starts.
    Meets,
    /// Y meets X.
    MetBy,
    /// X overlaps Y: X starts first and ends inside Y.
    Overlaps,
    /// Y overlaps X.
    OverlappedBy,
    /// X starts Y: same start, X ends first.
    Starts,
    /// Y starts X.
    StartedBy,
    /// X during Y: X lies strictly inside Y.
    During,
    /// Y during X.
    Contains,
    /// X finishes Y: same end, X starts later.
    Finishes,
    /// Y finishes X.
    FinishedBy,
    /// Same start and end.
    Equals,
}

/// The 13 relations.
pub const ALL: [Allen; 13] = [
    Allen::Precedes,
    Allen::PrecededBy,
    Allen::Meets,
    Allen::MetBy,
    Allen::Overlaps,
    Allen::OverlappedBy,
    Allen::Starts,
    Allen::StartedBy,
    Allen::During,
    Allen::Contains,
    Allen::Finishes,
    Allen::FinishedBy,
    Allen::Equals,
];

impl Allen {
    /// The paper's short name: `p`, `pi`, ..., `eq`.
    pub fn short(self) -> &'static str {
        match self {
            Allen::Precedes => "p",
            Allen::PrecededBy => "pi",
            Allen::Meets => "m",
            Allen::MetBy => "mi",
            Allen::Overlaps => "o",
            Allen::OverlappedBy => "oi",
            Allen::Starts => "s",
            Allen::StartedBy => "si",
            Allen::During => "d",
            Allen::Contains => "di",
            Allen::Finishes => "f",
            Allen::FinishedBy => "fi",
            Allen::Equals => "eq",
        }
    }

    /// The relation's picture in words, for messages and hover text.
    pub fn describe(self) -> &'static str {
        match self {
            Allen::Precedes => "before",
            Allen::PrecededBy => "after",
            Allen::Meets => "meets",
            Allen::MetBy => "met by",
            Allen::Overlaps => "overlaps",
            Allen::OverlappedBy => "overlapped by",
            Allen::Starts => "starts",
            Allen::StartedBy => "started by",
            Allen::During => "during",
            Allen::Contains => "contains",
            Allen::Finishes => "finishes",
            Allen::FinishedBy => "finished by",
            Allen::Equals => "equals",
        }
    }

    /// The relation of Y to X when X stands in `self` to Y.
    pub fn inverse(self) -> Allen {
        use Allen::*;
        match self {
            Precedes => PrecededBy,
            PrecededBy => Precedes,
            Meets => MetBy,
            MetBy => Meets,
            Overlaps => OverlappedBy,
            OverlappedBy => Overlaps,
            Starts => StartedBy,
            StartedBy => Starts,
            During => Contains,
            Contains => During,
            Finishes => FinishedBy,
            FinishedBy => Finishes,
            Equals => Equals,
        }
    }

    /// The one relation in which interval `x` stands to `y`, endpoints equal within `tol`.
    ///
    /// A decision procedure rather than 13 independent tests, so that exactly
    /// one relation holds for any pair, and swapping the pair gives the inverse.
    pub fn between(x: (f64, f64), y: (f64, f64), tol: f64) -> Allen {
        let cmp = |a: f64, b: f64| {
            if (a - b).abs() <= tol {
                Equal
            } else if a < b {
                Less
            } else {
                Greater
            }
        };
        use Ordering::*;
        let (x_end_y_start, x_start_y_end) = (cmp(x.1, y.0), cmp(x.0, y.1));
        match (x_end_y_start, x_start_y_end) {
            (Less, _) => return Allen::Precedes,
            (_, Greater) => return Allen::PrecededBy,
            (Equal, Less) => return Allen::Meets,
            (Greater, Equal) => return Allen::MetBy,
            _ => {}
        }
        match (cmp(x.0, y.0), cmp(x.1, y.1)) {
            (Equal, Equal) => Allen::Equals,
            (Equal, Less) => Allen::Starts,
            (Equal, Greater) => Allen::StartedBy,
            (Greater, Equal) => Allen::Finishes,
            (Less, Equal) => Allen::FinishedBy,
            (Greater, Less) => Allen::During,
            (Less, Greater) => Allen::Contains,
            (Less, Less) => Allen::Overlaps,
            (Greater, Greater) => Allen::OverlappedBy,
        }
    }
}

/// A world axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Axis {
    /// The x axis.
    X,
    /// The y axis.
    Y,
    /// The z axis.
    Z,
}

impl Axis {
    /// The three axes.
    pub const ALL: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];
    /// 0, 1, 2.
    pub fn index(self) -> usize {
        self as usize
    }
    /// `x`, `y`, `z`.
    pub fn name(self) -> &'static str {
        ["x", "y", "z"][self as usize]
    }
}

/// Reads a spatial relation name such as `dy` or `eqz`.
pub fn parse(name: &str) -> Option<(Allen, Axis)> {
    let (rel, axis) = name.split_at(name.len().checked_sub(1)?);
    let axis = match axis {
        "x" => Axis::X,
        "y" => Axis::Y,
        "z" => Axis::Z,
        _ => return None,
    };
    ALL.iter().find(|r| r.short() == rel).map(|&r| (r, axis))
}

/// All 39 spatial relation names.
pub fn names() -> impl Iterator<Item = String> {
    ALL.iter().flat_map(|r| {
        Axis::ALL
            .iter()
            .map(move |a| format!("{}{}", r.short(), a.name()))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        let all: Vec<String> = names().collect();
        assert_eq!(all.len(), 39);
        for n in &all {
            let (r, a) = parse(n).unwrap();
            assert_eq!(format!("{}{}", r.short(), a.name()), *n);
        }
        assert_eq!(parse("dq"), None);
        assert_eq!(parse(""), None);
    }

    #[test]
    fn the_paper_example_reads_src_during_dst() {
        // A gripper 2 cm wide inside a 10 cm target on y.
        assert_eq!(
            Allen::between((0.04, 0.06), (0.0, 0.1), 1e-3),
            Allen::During
        );
    }

    #[test]
    fn swapping_gives_the_inverse_on_a_grid() {
        let pts = [-1.0, -0.5, 0.0, 0.0005, 0.5, 1.0, 2.0];
        for &a in &pts {
            for &b in &pts {
                for &c in &pts {
                    for &d in &pts {
                        if a > b || c > d {
                            continue;
                        }
                        let r = Allen::between((a, b), (c, d), 1e-3);
                        assert_eq!(Allen::between((c, d), (a, b), 1e-3), r.inverse());
                    }
                }
            }
        }
    }
}

//! Physical dimensions and the units the skill language accepts on literals.
//!
//! Values are stored in SI. The angle is kept as a dimension of its own so
//! that `kappa: 2000 N*m/rad` and `k: 2000 N/m` cannot be mixed up.

use std::fmt;

/// Exponents of metre, kilogram, second and radian.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct Dim(pub [i8; 4]);

impl Dim {
    /// A plain number.
    pub const NONE: Dim = Dim([0, 0, 0, 0]);
    /// Metres.
    pub const LENGTH: Dim = Dim([1, 0, 0, 0]);
    /// Kilograms.
    pub const MASS: Dim = Dim([0, 1, 0, 0]);
    /// Seconds.
    pub const TIME: Dim = Dim([0, 0, 1, 0]);
    /// Radians.
    pub const ANGLE: Dim = Dim([0, 0, 0, 1]);
    /// Hertz.
    pub const FREQUENCY: Dim = Dim([0, 0, -1, 0]);
    /// m/s.
    pub const VELOCITY: Dim = Dim([1, 0, -1, 0]);
    /// m/s^2.
    pub const ACCELERATION: Dim = Dim([1, 0, -2, 0]);
    /// rad/s.
    pub const ANGULAR_VELOCITY: Dim = Dim([0, 0, -1, 1]);
    /// rad/s^2.
    pub const ANGULAR_ACCELERATION: Dim = Dim([0, 0, -2, 1]);
    /// Newtons.
    pub const FORCE: Dim = Dim([1, 1, -2, 0]);
    /// N m.
    pub const TORQUE: Dim = Dim([2, 1, -2, 0]);
    /// N/m.
    pub const STIFFNESS: Dim = Dim([0, 1, -2, 0]);
    /// N m/rad.
    pub const ANGULAR_STIFFNESS: Dim = Dim([2, 1, -2, -1]);
    /// N s/m.
    pub const DAMPING: Dim = Dim([0, 1, -1, 0]);

    fn mul(self, other: Dim, sign: i8) -> Dim {
        let mut d = self.0;
        for (a, b) in d.iter_mut().zip(other.0) {
            *a = a.saturating_add(sign.saturating_mul(b));
        }
        Dim(d)
    }

    fn pow(self, p: i8) -> Dim {
        Dim(self.0.map(|e| e.saturating_mul(p)))
    }

    /// The quantity's name and its SI unit, for messages.
    pub fn describe(self) -> String {
        let name = NAMED.iter().find(|(d, _, _)| *d == self);
        match name {
            Some((_, what, "")) => what.to_string(),
            Some((_, what, unit)) => format!("{what} ({unit})"),
            None => format!("a quantity in {self}"),
        }
    }
}

const NAMED: &[(Dim, &str, &str)] = &[
    (Dim::NONE, "a plain number", ""),
    (Dim::LENGTH, "a length", "m"),
    (Dim::MASS, "a mass", "kg"),
    (Dim::TIME, "a duration", "s"),
    (Dim::ANGLE, "an angle", "rad"),
    (Dim::FREQUENCY, "a frequency", "Hz"),
    (Dim::VELOCITY, "a velocity", "m/s"),
    (Dim::ACCELERATION, "an acceleration", "m/s^2"),
    (Dim::ANGULAR_VELOCITY, "an angular velocity", "rad/s"),
    (
        Dim::ANGULAR_ACCELERATION,
        "an angular acceleration",
        "rad/s^2",
    ),
    (Dim::FORCE, "a force", "N"),
    (Dim::TORQUE, "a torque", "N*m"),
    (Dim::STIFFNESS, "a stiffness", "N/m"),
    (Dim::ANGULAR_STIFFNESS, "an angular stiffness", "N*m/rad"),
    (Dim::DAMPING, "a damping", "N*s/m"),
];

impl fmt::Display for Dim {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some((_, _, unit)) = NAMED.iter().find(|(d, _, _)| d == self)
            && !unit.is_empty()
        {
            return f.write_str(unit);
        }
        let names = ["m", "kg", "s", "rad"];
        let mut parts = Vec::new();
        for (n, e) in names.iter().zip(self.0) {
            match e {
                0 => {}
                1 => parts.push(n.to_string()),
                e => parts.push(format!("{n}^{e}")),
            }
        }
        if parts.is_empty() {
            f.write_str("1")
        } else {
            f.write_str(&parts.join("*"))
        }
    }
}

/// The unit words: name, factor to SI, dimension.
const UNITS: &[(&str, f64, Dim)] = &[
    ("m", 1.0, Dim::LENGTH),
    ("km", 1e3, Dim::LENGTH),
    ("cm", 1e-2, Dim::LENGTH),
    ("mm", 1e-3, Dim::LENGTH),
    ("um", 1e-6, Dim::LENGTH),
    ("µm", 1e-6, Dim::LENGTH),
    ("s", 1.0, Dim::TIME),
    ("ms", 1e-3, Dim::TIME),
    ("min", 60.0, Dim::TIME),
    ("kg", 1.0, Dim::MASS),
    ("g", 1e-3, Dim::MASS),
    ("N", 1.0, Dim::FORCE),
    ("kN", 1e3, Dim::FORCE),
    ("mN", 1e-3, Dim::FORCE),
    ("Nm", 1.0, Dim::TORQUE),
    ("Hz", 1.0, Dim::FREQUENCY),
    ("kHz", 1e3, Dim::FREQUENCY),
    ("rad", 1.0, Dim::ANGLE),
    ("mrad", 1e-3, Dim::ANGLE),
    ("deg", std::f64::consts::PI / 180.0, Dim::ANGLE),
];

/// The names of every unit word, for suggestions.
pub fn unit_names() -> impl Iterator<Item = &'static str> {
    UNITS.iter().map(|(n, _, _)| *n)
}

/// A unit expression that could not be read: the offending word's byte range within it.
#[derive(Debug, PartialEq)]
pub struct UnknownUnit {
    /// The word that is not a unit.
    pub word: String,
    pub(crate) start: usize,
    pub(crate) end: usize,
}

/// Reads a unit expression such as `N*m/rad` or `m/s^2` into (factor to SI, dimension).
pub fn parse_unit(text: &str) -> Result<(f64, Dim), UnknownUnit> {
    let mut scale = 1.0;
    let mut dim = Dim::NONE;
    let mut sign = 1i8;
    let mut start = 0;
    for (i, c) in text
        .char_indices()
        .chain(std::iter::once((text.len(), '*')))
    {
        if c != '*' && c != '/' {
            continue;
        }
        let factor = &text[start..i];
        let (word, power) = match factor.split_once('^') {
            Some((w, p)) => (w, p.parse::<i8>().ok()),
            None => (factor, Some(1)),
        };
        let found = UNITS.iter().find(|(n, _, _)| *n == word);
        let (Some((_, f, d)), Some(power)) = (found, power) else {
            return Err(UnknownUnit {
                word: factor.to_string(),
                start,
                end: i,
            });
        };
        let power = power.saturating_mul(sign);
        scale *= f.powi(power as i32);
        dim = dim.mul(d.pow(power), 1);
        sign = if c == '/' { -1 } else { 1 };
        start = i + 1;
    }
    Ok((scale, dim))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compound_units_reduce_to_si() {
        assert_eq!(parse_unit("N*m/rad").unwrap().1, Dim::ANGULAR_STIFFNESS);
        assert_eq!(parse_unit("m/s^2").unwrap().1, Dim::ACCELERATION);
        let (f, d) = parse_unit("cm").unwrap();
        assert_eq!((f, d), (0.01, Dim::LENGTH));
        let (f, d) = parse_unit("deg").unwrap();
        assert!((f * 90.0 - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        assert_eq!(d, Dim::ANGLE);
        assert_eq!(parse_unit("N/m").unwrap().1, Dim::STIFFNESS);
        assert_eq!(parse_unit("Hz").unwrap().1, Dim::FREQUENCY);
    }

    #[test]
    fn unknown_words_are_located() {
        let e = parse_unit("N*mm/sec").unwrap_err();
        assert_eq!((e.word.as_str(), e.start, e.end), ("sec", 5, 8));
    }

    #[test]
    fn dimensions_print_as_units() {
        assert_eq!(Dim::FORCE.to_string(), "N");
        assert_eq!(Dim([1, 0, 1, 0]).to_string(), "m*s");
        assert_eq!(Dim::STIFFNESS.describe(), "a stiffness (N/m)");
    }
}

//! Numbers with units as the world file and the command line write them (`"4 cm"`).

use std::fmt;

use ebt_lang::units::{self, Dim};

/// Why a text is not a quantity.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum QuantityError {
    /// The text before the unit is not a number.
    NotANumber(String),
    /// The unit is not one the language knows.
    UnknownUnit(String),
}

impl fmt::Display for QuantityError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            QuantityError::NotANumber(t) => write!(f, "`{t}` is not a number"),
            QuantityError::UnknownUnit(u) => write!(f, "unknown unit `{u}`"),
        }
    }
}

impl std::error::Error for QuantityError {}

/// Reads `4 cm`, `1.5mm`, `0.2` or `90deg` into SI and its dimension (`None` for a bare number).
pub fn parse_quantity(text: &str) -> Result<(f64, Option<Dim>), QuantityError> {
    let (number, unit) = split_quantity(text);
    let number: f64 = number
        .parse()
        .map_err(|_| QuantityError::NotANumber(text.trim().to_string()))?;
    if unit.is_empty() {
        return Ok((number, None));
    }
    let (factor, dim) =
        units::parse_unit(unit).map_err(|e| QuantityError::UnknownUnit(e.word.clone()))?;
    Ok((number * factor, Some(dim)))
}

/// `4 cm` as its number's text and its unit's (`""` for a bare number), both trimmed.
pub fn split_quantity(text: &str) -> (&str, &str) {
    let t = text.trim();
    let split = t
        .char_indices()
        .find(|&(i, c)| {
            !(c.is_ascii_digit()
                || c == '.'
                || c == '-'
                || c == '+'
                || ((c == 'e' || c == 'E')
                    && i > 0
                    && t[i + 1..].starts_with(|d: char| d.is_ascii_digit() || d == '-')))
        })
        .map_or(t.len(), |(i, _)| i);
    (&t[..split], t[split..].trim())
}

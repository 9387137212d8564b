//! What a number given on the command line for a key means in a world: the
//! dimension the key takes, and the unit the file writes its value in.

use ebt_lang::units;

use super::*;
use crate::quantity::split_quantity;

/// What a world says of a key that the command line gives a number for
/// (`--set`, `--vary`, `--bins`).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct KeyUnit {
    /// The dimension the key takes, found by asking the world; none when it cannot
    /// tell (an unknown key, a plain number, a value that nothing reads).
    pub dim: Option<Dim>,
    /// The unit the file writes the key's value in when it is not the SI one
    /// (`mm` for `misalignment: 0 mm`), with its factor to SI.
    pub written: Option<(String, f64)>,
}

impl KeyUnit {
    /// What the key takes, in words: `a length (the world writes it in mm)`, or
    /// `a length (m)`; none when the world tells no dimension.
    pub fn describe(&self) -> Option<String> {
        let what = self.dim?.describe();
        Some(match &self.written {
            Some((unit, _)) => {
                let name = what.split(" (").next().unwrap_or(&what);
                format!("{name} (the world writes it in {unit})")
            }
            None => what,
        })
    }
}

/// One unit of each dimension a world key can take, to ask the world with.
const PROBES: [&str; 13] = [
    "m", "rad", "N/m", "N", "s", "kg", "m/s", "Hz", "m/s^2", "rad/s", "rad/s^2", "N*m/rad",
    "kg*m^2",
];

/// What the world `text` (registered as `file`) says of `key`.
pub fn key_unit(file: FileId, text: &str, key: &str) -> KeyUnit {
    KeyUnit {
        dim: dimension(file, text, key),
        written: written_unit(text, key),
    }
}

/// The one dimension whose unit an override of `key` is not refused for
/// (`--set KEY=1mm`); none if it is refused for all, or several are accepted.
fn dimension(file: FileId, text: &str, key: &str) -> Option<Dim> {
    let refused = |d: &Diagnostic| matches!(d.code, Code::Dimension | Code::BadSet);
    let mut accepted = PROBES.iter().filter_map(|unit| {
        let (_, dim) = units::parse_unit(unit).ok()?;
        match validated(file, text, &[format!("{key}=1{unit}")], 0) {
            Ok(_) => Some(dim),
            Err(diags) if !diags.iter().any(refused) => Some(dim),
            Err(_) => None,
        }
    });
    let first = accepted.next()?;
    accepted.next().is_none().then_some(first)
}

/// The unit other than SI the file writes `key`'s value in, with its factor.
fn written_unit(text: &str, key: &str) -> Option<(String, f64)> {
    let mut raw: WorldFile = serde_saphyr::from_str(text).ok()?;
    let parts: Vec<&str> = key.trim().split('.').collect();
    let RawNum::Text(t) = written(&mut raw, &parts)? else {
        return None;
    };
    let (_, unit) = split_quantity(&t);
    let (factor, _) = units::parse_unit(unit).ok()?;
    (!unit.is_empty() && factor != 1.0).then(|| (unit.to_string(), factor))
}

/// The number the file writes for the key `parts`, as `--set` names it.
fn written(raw: &mut WorldFile, parts: &[&str]) -> Option<RawNum> {
    let element = |v: &Option<Vec3>, axis: &str| {
        let i = ebt_lang::params::axis_index(axis)? as usize;
        v.as_ref()?.value.get(i).cloned()
    };
    match parts {
        ["values", name] | [name] if !raw.objects.contains_key(*name) && *name != "robot" => {
            match raw.values.get(*name) {
                Some(n) => Some(n.value.clone()),
                None => raw.random.get(*name)?.value.uniform.value.first().cloned(),
            }
        }
        ["robot", field] => Some(
            overrides::robot_number(&mut raw.robot, field)?
                .as_ref()?
                .value
                .clone(),
        ),
        ["robot", field, axis] => match *field {
            "stiffness" => element(&raw.robot.stiffness, axis),
            "angular_stiffness" => element(&raw.robot.angular_stiffness, axis),
            _ => None,
        },
        [object, rest @ ..] => {
            let o = &mut raw.objects.get_mut(*object)?.value;
            match rest {
                ["position", axis] => element(&o.position, axis),
                ["orientation", axis] => element(&o.orientation, axis),
                ["size", axis] => element(&o.size, axis),
                ["error", "position", axis] => element(&o.error.as_ref()?.position, axis),
                ["body", what] => {
                    let body = &mut o.body.as_mut()?.value;
                    Some(overrides::body_number(body, what)?.as_ref()?.value.clone())
                }
                _ => None,
            }
        }
        _ => None,
    }
}

/// Warnings for the world `--set`s that give a bare number (SI) to a key the
/// file writes in another unit: `--set misalignment=2` is 2 m, which a file
/// that writes `misalignment: 0 mm` may not have been meant to get.
pub fn bare_number_warnings(text: &str, sets: &[String]) -> Vec<Diagnostic> {
    sets.iter()
        .filter_map(|set| {
            let (key, value) = set.split_once('=')?;
            let key = key.trim();
            if key.starts_with("skill.") {
                return None;
            }
            let (number, unit) = split_quantity(value);
            let x: f64 = number.parse().ok().filter(|x: &f64| *x != 0.0)?;
            if !unit.is_empty() {
                return None;
            }
            let written = written_unit(text, key)?;
            Some(bare_number_warning(
                &format!("--set {set}"),
                key,
                number,
                x,
                &written,
            ))
        })
        .collect()
}

/// The warning for `given` (`--set misalignment=2`, `--vary ...`), whose bare
/// number `number` (`x` in SI) is read in SI while the file writes `key` in `written`.
pub fn bare_number_warning(
    given: &str,
    key: &str,
    number: &str,
    x: f64,
    written: &(String, f64),
) -> Diagnostic {
    let (unit, factor) = (&written.0, written.1);
    let si = units::parse_unit(unit).map_or_else(|_| "SI".into(), |(_, d)| d.to_string());
    let there = (x / factor * 1e9).round() / 1e9;
    Diagnostic::warning(
        Code::BadSet,
        format!(
            "`{given}`: a bare number is SI: {number} is read as {number} {si}, which is {there} {unit}; the world writes `{key}` in {unit}"
        ),
    )
    .help(format!(
        "write `{key}={number}{unit}` if you meant {unit}, or `{key}={number}{si}` to keep {si} without this warning"
    ))
}

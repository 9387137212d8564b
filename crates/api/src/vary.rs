//! The varied keys of a sweep, from `--vary KEY=FROM..TO` (once per key) and
//! `--bins EDGES` (one key) or `--bins KEY=EDGES` (per key).
//!
//! A bare number is SI; a unit written once in a range or a list of edges applies
//! to its bare numbers (`1..5mm`, `0,1,5mm`). Each unit is checked against the
//! dimension the key takes in the world, and a bare range for a key the world
//! writes in another unit is read in SI with a warning.

use std::path::Path;

use ebt_lang::units::Dim;
use ebt_sim::Axis;
use ebt_world::KeyUnit;

use crate::error::{Diagnostics, Error};
use crate::unit::{given_unit, set_warnings};

/// One `--vary`: the key and its range, with the range's dimension if it has a unit.
struct Range<'a> {
    key: &'a str,
    text: &'a str,
    from: f64,
    to: f64,
    dim: Option<Dim>,
    /// The unit written in the range, if one: the bins' bare numbers may want it.
    unit: Option<String>,
    /// What the world says of the key.
    of_key: KeyUnit,
}

/// Numbers as written in one range or list: in SI, with their unit's dimension.
struct Read {
    values: Vec<f64>,
    dim: Option<Dim>,
    /// The one unit written, if there is exactly one.
    unit: Option<String>,
}

/// `items` in SI; a bare number takes the one unit the others are written in.
/// `what` names the argument in messages (`--bins 0,1,5mm`); `check` refuses an
/// item (as written) whose own unit's dimension does not fit.
fn read(
    items: &[&str],
    what: &str,
    check: &dyn Fn(&str, Dim) -> Result<(), Error>,
) -> Result<Read, Error> {
    let split: Vec<(&str, &str)> = items.iter().map(|t| ebt_world::split_quantity(t)).collect();
    let mut units: Vec<&str> = split
        .iter()
        .map(|s| s.1)
        .filter(|u| !u.is_empty())
        .collect();
    units.dedup();
    let sole = match units.as_slice() {
        [u] => Some(*u),
        _ => None,
    };
    let mut out = Read {
        values: Vec::with_capacity(items.len()),
        dim: None,
        unit: sole.map(str::to_string),
    };
    for (item, (number, unit)) in items.iter().zip(&split) {
        let bare = unit.is_empty();
        if bare && units.len() > 1 && number.parse::<f64>().is_ok_and(|x| x != 0.0) {
            return Err(Error::refused(format!(
                "{what}: `{}` has no unit, and the others have several ({}): write a unit on each",
                item.trim(),
                units.join(", ")
            )));
        }
        let text = match (bare, sole) {
            (true, Some(u)) => format!("{number}{u}"),
            _ => item.to_string(),
        };
        let (x, dim) =
            ebt_world::parse_quantity(&text).map_err(|e| Error::refused(format!("{what}: {e}")))?;
        if let (false, Some(d)) = (bare, dim) {
            check(item.trim(), d)?;
        }
        if let (Some(d), Some(seen)) = (dim, out.dim)
            && d != seen
        {
            return Err(Error::refused(format!(
                "{what}: `{}` is {}, the rest {}",
                item.trim(),
                d.describe(),
                seen.describe()
            )));
        }
        out.dim = out.dim.or(dim);
        out.values.push(x);
    }
    Ok(out)
}

/// Refuses a number of dimension `dim` (as `what` gives it) for a key of another.
fn same_dimension(what: &str, key: &str, of_key: &KeyUnit, dim: Dim) -> Result<(), Error> {
    match of_key.dim {
        Some(k) if dim != k => Err(Error::refused(format!(
            "{what}: `{key}` is {}, not {}",
            of_key.describe().unwrap_or_else(|| k.describe()),
            dim.describe()
        ))),
        _ => Ok(()),
    }
}

fn range<'a>(vary: &'a str, world: &Path, limit: u64) -> Result<Range<'a>, Error> {
    let usage = || Error::refused(format!("--vary takes KEY=FROM..TO, not `{vary}`"));
    let (key, text) = vary.split_once('=').ok_or_else(usage)?;
    let (from, to) = text.split_once("..").ok_or_else(usage)?;
    let key = key.trim();
    let of_key = given_unit(world, key, limit);
    let what = format!("--vary {key}={text}");
    let fits = |item: &str, d: Dim| same_dimension(&format!("{what} (`{item}`)"), key, &of_key, d);
    let r = read(&[from, to], &what, &fits)?;
    match r.values[..] {
        [from, to] if from < to => Ok(Range {
            key,
            text,
            from,
            to,
            dim: r.dim,
            unit: r.unit,
            of_key,
        }),
        _ => Err(Error::refused(format!(
            "--vary: `{text}` is not a range FROM..TO with FROM < TO"
        ))),
    }
}

/// The edges of `bins` (`0,1mm,2mm`), within and in the unit of `r`.
fn edges(r: &Range, bins: &str) -> Result<Vec<f64>, Error> {
    let items: Vec<&str> = bins.split(',').collect();
    let what = format!("--bins {bins}");
    let fits = |item: &str, d: Dim| match r.dim {
        Some(want) if d != want => Err(Error::refused(format!(
            "--bins: `{item}` is {}, but the range `{}` is {}",
            d.describe(),
            r.text,
            want.describe()
        ))),
        _ => same_dimension(&format!("{what} (`{item}`)"), r.key, &r.of_key, d),
    };
    let read = read(&items, &what, &fits)?;
    let edges = read.values;
    if edges.len() < 2 || edges.windows(2).any(|w| w[0] >= w[1]) {
        return Err(Error::refused(format!(
            "--bins takes at least two increasing edges, not `{bins}`"
        )));
    }
    if edges[0] < r.from - 1e-12 || edges[edges.len() - 1] > r.to + 1e-12 {
        let hint = match (&read.dim, &r.unit) {
            (None, Some(u)) => format!(
                "; bare numbers are SI ({}): write `{bins}{u}` for {u}",
                r.dim.map_or_else(|| "SI".into(), |d| d.to_string())
            ),
            _ => String::new(),
        };
        return Err(Error::refused(format!(
            "--bins {bins} lie outside the range {} of `{}`{hint}",
            r.text, r.key
        )));
    }
    Ok(edges)
}

/// A bare range for a key the world writes in another unit: read in SI, said so.
fn bare_warning(r: &Range) -> Option<ebt_lang::Diagnostic> {
    let (None, Some(written)) = (r.dim, &r.of_key.written) else {
        return None;
    };
    if r.from == 0.0 && r.to == 0.0 {
        return None;
    }
    let (_, to) = r.text.split_once("..").unwrap_or(("", r.text));
    let given = format!("--vary {}={}", r.key, r.text);
    Some(ebt_world::bare_number_warning(
        &given,
        r.key,
        to.trim(),
        r.to,
        written,
    ))
}

/// The sweep's axes, in `--vary` order. One `--vary` takes a plain `--bins EDGES`
/// (or `--bins KEY=EDGES`); several take one `--bins KEY=EDGES` per key. Each
/// number is checked against the world's `world` key. With the axes come the
/// warnings of bare numbers, the `--set`s' first, if `warn_bare` (a person typed
/// them; see [`RunRequest::warn_bare_numbers`](crate::RunRequest)).
pub fn axes(
    vary: &[String],
    bins: &[String],
    world: &Path,
    sets: &[String],
    limit: u64,
    warn_bare: bool,
) -> Result<(Vec<Axis>, Diagnostics), Error> {
    let ranges = vary
        .iter()
        .map(|v| range(v, world, limit))
        .collect::<Result<Vec<_>, _>>()?;
    let axes = checked_axes(&ranges, bins)?;
    if !warn_bare {
        return Ok((axes, Diagnostics::default()));
    }
    let mut warnings = set_warnings(world, sets, limit);
    warnings
        .diags
        .extend(ranges.iter().filter_map(bare_warning));
    Ok((axes, warnings))
}

/// The axes of `ranges` with their `bins`.
fn checked_axes(ranges: &[Range], bins: &[String]) -> Result<Vec<Axis>, Error> {
    for (i, r) in ranges.iter().enumerate() {
        if ranges[..i].iter().any(|p| p.key == r.key) {
            return Err(Error::refused(format!(
                "--vary {} is given twice: vary a key once",
                r.key
            )));
        }
    }
    if let ([r], [b]) = (ranges, bins)
        && !b.contains('=')
    {
        return Ok(vec![Axis {
            key: r.key.to_string(),
            edges: edges(r, b)?,
        }]);
    }
    let mut per_key: Vec<Option<&str>> = vec![None; ranges.len()];
    for b in bins {
        let Some((key, list)) = b.split_once('=') else {
            return Err(Error::refused(format!(
                "--bins `{b}`: with several --vary, give each key's bins as KEY=EDGES"
            )));
        };
        let key = key.trim();
        let Some(i) = ranges.iter().position(|r| r.key == key) else {
            return Err(Error::refused(format!(
                "--bins {key}=...: `{key}` is not varied (the --vary keys: {})",
                names(ranges)
            )));
        };
        if per_key[i].replace(list).is_some() {
            return Err(Error::refused(format!("--bins {key}=... is given twice")));
        }
    }
    ranges
        .iter()
        .zip(per_key)
        .map(|(r, list)| {
            let list = list.ok_or_else(|| {
                Error::refused(format!("--vary {}: no --bins {}=EDGES", r.key, r.key))
            })?;
            Ok(Axis {
                key: r.key.to_string(),
                edges: edges(r, list)?,
            })
        })
        .collect()
}

fn names(ranges: &[Range]) -> String {
    ranges
        .iter()
        .map(|r| format!("`{}`", r.key))
        .collect::<Vec<_>>()
        .join(", ")
}

//! The varied keys of a sweep, from `--vary KEY=FROM..TO` (once per key) and
//! `--bins EDGES` (one key) or `--bins KEY=EDGES` (per key).

use ebt_sim::Axis;

use super::error::Error;

/// One `--vary`: the key and its range, with the range's dimension if it has a unit.
struct Range<'a> {
    key: &'a str,
    text: &'a str,
    from: f64,
    to: f64,
    dim: Option<ebt_lang::units::Dim>,
}

fn range(vary: &str) -> Result<Range<'_>, Error> {
    let usage = || Error::invalid(format!("--vary takes KEY=FROM..TO, not `{vary}`"));
    let (key, text) = vary.split_once('=').ok_or_else(usage)?;
    let (from, to) = text.split_once("..").ok_or_else(usage)?;
    match (
        ebt_world::parse_quantity(from),
        ebt_world::parse_quantity(to),
    ) {
        (Ok((from, d1)), Ok((to, d2))) if from < to => Ok(Range {
            key: key.trim(),
            text,
            from,
            to,
            dim: d1.or(d2),
        }),
        _ => Err(Error::invalid(format!(
            "--vary: `{text}` is not a range FROM..TO with FROM < TO"
        ))),
    }
}

/// The edges of `bins` (`0,1mm,2mm`), within and in the unit of `r`.
fn edges(r: &Range, bins: &str) -> Result<Vec<f64>, Error> {
    let mut edges = Vec::new();
    for text in bins.split(',') {
        let Ok((edge, dim)) = ebt_world::parse_quantity(text) else {
            edges.clear();
            break;
        };
        if let (Some(d), Some(want)) = (dim, r.dim)
            && d != want
        {
            return Err(Error::invalid(format!(
                "--bins: `{}` is {}, but the range `{}` is {}",
                text.trim(),
                d.describe(),
                r.text,
                want.describe()
            )));
        }
        edges.push(edge);
    }
    if edges.len() < 2 || edges.windows(2).any(|w| w[0] >= w[1]) {
        return Err(Error::invalid(format!(
            "--bins takes at least two increasing edges, not `{bins}`"
        )));
    }
    if edges[0] < r.from - 1e-12 || edges[edges.len() - 1] > r.to + 1e-12 {
        return Err(Error::invalid(format!(
            "--bins {bins} lie outside the range {}..{} of `{}`",
            r.from, r.to, r.key
        )));
    }
    Ok(edges)
}

/// The sweep's axes, in `--vary` order. One `--vary` takes a plain `--bins EDGES`
/// (or `--bins KEY=EDGES`); several take one `--bins KEY=EDGES` per key.
pub(crate) fn axes(vary: &[String], bins: &[String]) -> Result<Vec<Axis>, Error> {
    let ranges = vary
        .iter()
        .map(|v| range(v))
        .collect::<Result<Vec<_>, _>>()?;
    for (i, r) in ranges.iter().enumerate() {
        if ranges[..i].iter().any(|p| p.key == r.key) {
            return Err(Error::invalid(format!(
                "--vary {} is given twice: vary a key once",
                r.key
            )));
        }
    }
    if let ([r], [b]) = (&ranges[..], bins)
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
            return Err(Error::invalid(format!(
                "--bins `{b}`: with several --vary, give each key's bins as KEY=EDGES"
            )));
        };
        let key = key.trim();
        let Some(i) = ranges.iter().position(|r| r.key == key) else {
            return Err(Error::invalid(format!(
                "--bins {key}=...: `{key}` is not varied (the --vary keys: {})",
                names(&ranges)
            )));
        };
        if per_key[i].replace(list).is_some() {
            return Err(Error::invalid(format!("--bins {key}=... is given twice")));
        }
    }
    ranges
        .iter()
        .zip(per_key)
        .map(|(r, list)| {
            let list = list.ok_or_else(|| {
                Error::invalid(format!("--vary {}: no --bins {}=EDGES", r.key, r.key))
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

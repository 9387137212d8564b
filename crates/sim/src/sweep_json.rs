//! The JSON shapes of a [`SweepResult`]: one varied key as it was published
//! (`key`, `bins: [{from, to, ...}]`, failures with `value`), several as a grid
//! (`keys`, `cells: [{bins: {KEY: [from, to]}, ...}]`, failures with `values`).
//! Both are read back; maps keep the keys' order.

use std::collections::BTreeMap;
use std::fmt;

use serde::de::{self, Deserializer, MapAccess, Visitor};
use serde::ser::{SerializeMap, Serializer};
use serde::{Deserialize, Serialize};

use crate::run::Outcome;
use crate::sweep_result::{CellResult, ContactCount, FailureResult, ShardInfo, SweepResult};

#[derive(Serialize, Deserialize)]
struct SweepJson {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    key: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    keys: Option<Vec<String>>,
    #[serde(default)]
    file: String,
    #[serde(default)]
    world: String,
    #[serde(default)]
    seed: u64,
    #[serde(default)]
    trials: usize,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    bins: Option<Vec<CellJson>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    cells: Option<Vec<CellJson>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    shard: Option<ShardInfo>,
}

#[derive(Serialize, Deserialize)]
struct CellJson {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    from: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    to: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    bins: Option<Ordered<[f64; 2]>>,
    trials: usize,
    successes: usize,
    #[serde(default)]
    timeouts: usize,
    #[serde(default, skip_serializing_if = "is_zero")]
    at_rest: usize,
    #[serde(default)]
    contacts: BTreeMap<String, ContactCount>,
    #[serde(default)]
    failures: Vec<FailureJson>,
    #[serde(default, skip_serializing_if = "is_zero")]
    failures_omitted: usize,
}

#[derive(Serialize, Deserialize)]
struct FailureJson {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    value: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    values: Option<Ordered<f64>>,
    /// A JSON string: JavaScript, jq and Python's float-based readers round integers
    /// above 2^53, and a rounded seed replays another run.
    #[serde(with = "seed_text")]
    seed: u64,
    outcome: Outcome,
    reason: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    trial: Option<u64>,
}

fn is_zero(n: &usize) -> bool {
    *n == 0
}

/// A JSON object whose entries keep their order (the keys' order, not sorted).
struct Ordered<T>(Vec<(String, T)>);

impl<T: Serialize> Serialize for Ordered<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in &self.0 {
            map.serialize_entry(k, v)?;
        }
        map.end()
    }
}

impl<'de, T: Deserialize<'de>> Deserialize<'de> for Ordered<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Entries<T>(std::marker::PhantomData<T>);
        impl<'de, T: Deserialize<'de>> Visitor<'de> for Entries<T> {
            type Value = Ordered<T>;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("an object keyed by the varied keys")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut m: A) -> Result<Ordered<T>, A::Error> {
                let mut entries = Vec::new();
                while let Some(entry) = m.next_entry()? {
                    entries.push(entry);
                }
                Ok(Ordered(entries))
            }
        }
        d.deserialize_map(Entries(std::marker::PhantomData))
    }
}

impl<T: Copy> Ordered<T> {
    fn zip(keys: &[String], values: &[T]) -> Ordered<T> {
        Ordered(keys.iter().cloned().zip(values.iter().copied()).collect())
    }

    /// The values in `keys` order: every key once, no other.
    fn by<E: de::Error>(self, keys: &[String], what: &str) -> Result<Vec<T>, E> {
        if self.0.len() != keys.len() {
            return Err(E::custom(format!(
                "{what} names {} keys, the sweep {}",
                self.0.len(),
                keys.len()
            )));
        }
        keys.iter()
            .map(|k| {
                self.0
                    .iter()
                    .find(|(n, _)| n == k)
                    .map(|(_, v)| *v)
                    .ok_or_else(|| E::custom(format!("{what} lacks the key `{k}`")))
            })
            .collect()
    }
}

impl Serialize for SweepResult {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let grid = self.keys.len() != 1;
        let keys = &self.keys;
        let cells: Vec<CellJson> = self
            .cells
            .iter()
            .map(|c| CellJson {
                from: (!grid).then(|| c.bounds[0][0]),
                to: (!grid).then(|| c.bounds[0][1]),
                bins: grid.then(|| Ordered::zip(keys, &c.bounds)),
                trials: c.trials,
                successes: c.successes,
                timeouts: c.timeouts,
                at_rest: c.at_rest,
                contacts: c.contacts.clone(),
                failures: c
                    .failures
                    .iter()
                    .map(|f| FailureJson {
                        value: (!grid).then(|| f.values[0]),
                        values: grid.then(|| Ordered::zip(keys, &f.values)),
                        seed: f.seed,
                        outcome: f.outcome,
                        reason: f.reason.clone(),
                        trial: f.trial,
                    })
                    .collect(),
                failures_omitted: c.failures_omitted,
            })
            .collect();
        let (bins, cells) = if grid {
            (None, Some(cells))
        } else {
            (Some(cells), None)
        };
        SweepJson {
            key: (!grid).then(|| keys[0].clone()),
            keys: grid.then(|| keys.clone()),
            file: self.file.clone(),
            world: self.world.clone(),
            seed: self.seed,
            trials: self.trials,
            bins,
            cells,
            shard: self.shard.clone(),
        }
        .serialize(s)
    }
}

impl<'de> Deserialize<'de> for SweepResult {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let j = SweepJson::deserialize(d)?;
        let (keys, cells, grid) = match (j.key, j.keys, j.bins, j.cells) {
            (key, None, Some(bins), None) => (vec![key.unwrap_or_default()], bins, false),
            (None, Some(keys), None, Some(cells)) if !keys.is_empty() => (keys, cells, true),
            _ => {
                return Err(de::Error::custom(
                    "a sweep has `key` and `bins` (one varied key) or `keys` and `cells` (a grid)",
                ));
            }
        };
        let cells = cells
            .into_iter()
            .map(|c| cell(c, &keys, grid))
            .collect::<Result<_, D::Error>>()?;
        Ok(SweepResult {
            keys,
            file: j.file,
            world: j.world,
            seed: j.seed,
            trials: j.trials,
            cells,
            shard: j.shard,
        })
    }
}

fn cell<E: de::Error>(c: CellJson, keys: &[String], grid: bool) -> Result<CellResult, E> {
    let bounds = match (grid, c.from, c.to, c.bins) {
        (false, Some(from), Some(to), None) => vec![[from, to]],
        (true, None, None, Some(bins)) => bins.by(keys, "a cell's `bins`")?,
        (false, ..) => return Err(E::custom("a bin has `from` and `to`")),
        (true, ..) => return Err(E::custom("a cell has `bins: {KEY: [from, to], ...}`")),
    };
    let failures = c
        .failures
        .into_iter()
        .map(|f| {
            let values = match (grid, f.value, f.values) {
                (false, Some(v), None) => vec![v],
                (true, None, Some(values)) => values.by(keys, "a failure's `values`")?,
                (false, ..) => return Err(E::custom("a failure has `value`")),
                (true, ..) => return Err(E::custom("a failure has `values: {KEY: value, ...}`")),
            };
            Ok(FailureResult {
                values,
                seed: f.seed,
                outcome: f.outcome,
                reason: f.reason,
                trial: f.trial,
            })
        })
        .collect::<Result<_, E>>()?;
    Ok(CellResult {
        bounds,
        trials: c.trials,
        successes: c.successes,
        timeouts: c.timeouts,
        at_rest: c.at_rest,
        contacts: c.contacts,
        failures,
        failures_omitted: c.failures_omitted,
    })
}

/// A 64-bit seed as a JSON string, read back from a string or, as older files
/// have it, a number.
mod seed_text {
    use serde::{Deserialize, Deserializer, Serializer};

    pub(super) fn serialize<S: Serializer>(seed: &u64, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(seed)
    }

    #[derive(Deserialize)]
    #[serde(untagged)]
    enum Written {
        Number(u64),
        Text(String),
    }

    pub(super) fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<u64, D::Error> {
        match Written::deserialize(d)? {
            Written::Number(n) => Ok(n),
            Written::Text(t) => t.parse().map_err(serde::de::Error::custom),
        }
    }
}

//! `ebt compare BASE.json OTHER.json...`: two sweeps of the same trials (the same seed,
//! bins and trial count; another skill or setting), compared bin by bin, trial by trial.
//!
//! A sweep's trials are seeded by the sweep's seed, the cell and the trial's index
//! alone (`ebt_sim::trial_seed`), so two sweeps that share those ran the same draws:
//! their outcomes pair up by the failures' world seeds. Pairs with different seeds
//! are independent repetitions, reported each and pooled.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use ebt_report::Paired;
use ebt_sim::{CellResult, SweepResult};
use serde::Serialize;

use crate::error::Error;
use crate::sweep_file::read_sweep;
use crate::unit::key_unit;

/// What to compare.
#[derive(Debug, Clone, Default)]
pub struct CompareRequest {
    /// Sweep results in pairs, base then other: `a_s1 b_s1 a_s2 b_s2 ...`.
    pub files: Vec<PathBuf>,
    /// The largest input file read, in bytes.
    pub max_file_bytes: u64,
}

/// The comparison, as `ebt compare --format json` prints it.
#[derive(Debug, Clone, Serialize)]
pub struct Comparison {
    /// The varied key.
    pub key: String,
    /// The unit the bins are shown in (the JSON's edges stay SI).
    #[serde(skip)]
    pub unit: ebt_report::Unit,
    /// The pairs of files, in the order given.
    pub pairs: Vec<FilePair>,
    /// Per bin: each pair's paired table, and all of them pooled.
    pub bins: Vec<BinComparison>,
}

/// One pair of sweeps that ran the same trials.
#[derive(Debug, Clone, Serialize)]
pub struct FilePair {
    /// The base's file, as given.
    pub base: String,
    /// The other's file, as given.
    pub other: String,
    /// The base sweep's skill file, as it records it.
    pub base_skill: String,
    /// The other sweep's skill file.
    pub other_skill: String,
    /// Their shared seed.
    pub seed: u64,
}

/// One bin of the varied key.
#[derive(Debug, Clone, Serialize)]
pub struct BinComparison {
    /// The bin's lower edge (SI).
    pub from: f64,
    /// Its upper edge (SI).
    pub to: f64,
    /// Each pair's comparison, in the order of `pairs`.
    pub seeds: Vec<PairedCell>,
    /// Every pair's trials together (the paired tables summed).
    pub pooled: PairedCell,
}

/// Two rates over the same trials, with what can be said of their difference.
#[derive(Debug, Clone, Serialize)]
pub struct PairedCell {
    /// Trials.
    pub trials: usize,
    /// The base's successes and their 95 % Wilson interval.
    pub base: Rate,
    /// The other's.
    pub other: Rate,
    /// Trials both succeeded in.
    pub both: usize,
    /// Trials only the base succeeded in.
    pub base_only: usize,
    /// Trials only the other succeeded in.
    pub other_only: usize,
    /// Trials neither succeeded in.
    pub neither: usize,
    /// The other's rate less the base's, with Newcombe's 95 % interval for paired data.
    pub difference: Difference,
    /// McNemar's exact test on the discordant trials, two-sided.
    pub mcnemar_p: f64,
    /// Fisher's exact test of the two rates as independent samples, two-sided.
    pub fisher_p: f64,
}

/// A success rate.
#[derive(Debug, Clone, Serialize)]
pub struct Rate {
    /// Successes.
    pub successes: usize,
    /// The rate, 0 to 1.
    pub rate: f64,
    /// Its 95 % Wilson interval's lower end.
    pub low: f64,
    /// Its upper end.
    pub high: f64,
}

/// A difference of rates.
#[derive(Debug, Clone, Serialize)]
pub struct Difference {
    /// The estimate, -1 to 1.
    pub estimate: f64,
    /// The 95 % interval's lower end.
    pub low: f64,
    /// Its upper end.
    pub high: f64,
}

impl PairedCell {
    fn of(t: &Paired) -> PairedCell {
        let rate = |k: usize| {
            let (low, high) = ebt_report::wilson(k, t.trials());
            Rate {
                successes: k,
                rate: k as f64 / t.trials().max(1) as f64,
                low,
                high,
            }
        };
        let (low, high) = t.newcombe();
        PairedCell {
            trials: t.trials(),
            base: rate(t.base()),
            other: rate(t.other()),
            both: t.both,
            base_only: t.base_only,
            other_only: t.other_only,
            neither: t.neither,
            difference: Difference {
                estimate: t.difference(),
                low,
                high,
            },
            mcnemar_p: t.mcnemar_p(),
            fisher_p: t.fisher_p(),
        }
    }
}

/// Reads the pairs and compares them bin by bin.
pub fn compare(request: &CompareRequest) -> Result<Comparison, Error> {
    let files = &request.files;
    if files.len() < 2 || !files.len().is_multiple_of(2) {
        return Err(Error::refused(format!(
            "`ebt compare` takes sweep results in pairs, base then other (`a.json b.json`, \
             or `a_s1.json b_s1.json a_s2.json b_s2.json` for several seeds); {} given",
            files.len()
        )));
    }
    let sweeps = (files.iter())
        .map(|f| read_comparable(f, request.max_file_bytes).and_then(|s| comparable(f, s)))
        .collect::<Result<Vec<_>, _>>()?;
    let first = &sweeps[0];
    let mut seeds = BTreeSet::new();
    let mut pairs = Vec::new();
    let mut tables: Vec<Vec<Paired>> = Vec::new();
    for (i, pair) in sweeps.chunks(2).enumerate() {
        let (base, other) = (&pair[0], &pair[1]);
        let (bf, of) = (&files[2 * i], &files[2 * i + 1]);
        pair_fits(files, &sweeps, i, &mut seeds)?;
        let table = (base.cells.iter().zip(&other.cells))
            .map(|(b, o)| pair_up(b, o))
            .collect::<Option<Vec<_>>>()
            .ok_or_else(|| {
                Error::refused(format!(
                    "`{}` and `{}` list failures of trials the other did not run: not the same \
                     trials (were they edited?)",
                    bf.display(),
                    of.display()
                ))
            })?;
        tables.push(table);
        pairs.push(FilePair {
            base: bf.display().to_string(),
            other: of.display().to_string(),
            base_skill: base.file.clone(),
            other_skill: other.file.clone(),
            seed: base.seed,
        });
    }
    let bins = (0..first.cells.len())
        .map(|c| {
            let [from, to] = first.cells[c].bounds[0];
            let per: Vec<Paired> = tables.iter().map(|t| t[c]).collect();
            let pooled = per.iter().fold(Paired::default(), |s, t| Paired {
                both: s.both + t.both,
                base_only: s.base_only + t.base_only,
                other_only: s.other_only + t.other_only,
                neither: s.neither + t.neither,
            });
            BinComparison {
                from,
                to,
                seeds: per.iter().map(PairedCell::of).collect(),
                pooled: PairedCell::of(&pooled),
            }
        })
        .collect();
    let key = first.keys[0].clone();
    Ok(Comparison {
        unit: key_unit(Path::new(&first.world), &key, request.max_file_bytes),
        key,
        pairs,
        bins,
    })
}

/// A sweep result, or a robustness study (`ebt robustness --format json`) as the
/// one-bin sweep over its joint draw that it is.
fn read_comparable(path: &Path, limit: u64) -> Result<SweepResult, Error> {
    let bytes = ebt_lang::read_file(path, limit)
        .map_err(|e| Error::refused(format!("`{}`: {e}", path.display())))?;
    match serde_json::from_slice::<crate::robustness::Robustness>(&bytes) {
        Ok(study) => study.as_sweep().map_err(|why| {
            Error::refused(format!(
                "`{}` is not a robustness study: {why}",
                path.display()
            ))
        }),
        Err(_) => read_sweep(path, limit),
    }
}

/// A sweep that can be paired: one key, every failure listed, not a shard.
fn comparable(path: &Path, sweep: SweepResult) -> Result<SweepResult, Error> {
    let refuse = |why: String| Err(Error::refused(format!("`{}` {why}", path.display())));
    if sweep.keys.len() != 1 {
        return refuse(format!(
            "is a grid over {} keys: compare sweeps over one key",
            sweep.keys.len()
        ));
    }
    if sweep.shard.is_some() {
        return refuse("is one shard of a sweep: `ebt merge` its shards first".into());
    }
    if let Some(c) = sweep.cells.iter().find(|c| c.failures_omitted > 0) {
        return refuse(format!(
            "leaves {} failures of a bin out, so its trials cannot be paired: sweep at most {} \
             trials a bin",
            c.failures_omitted,
            ebt_sim::FAILURES_KEPT
        ));
    }
    Ok(sweep)
}

/// Pair `i` (files `2i` and `2i + 1`) ran the same trials, compares what the first
/// pair compares, and has a seed of its own (added to `seeds`).
fn pair_fits(
    files: &[PathBuf],
    sweeps: &[SweepResult],
    i: usize,
    seeds: &mut BTreeSet<u64>,
) -> Result<(), Error> {
    let (first, second) = (&sweeps[0], &sweeps[1]);
    let (base, other) = (&sweeps[2 * i], &sweeps[2 * i + 1]);
    let (bf, of) = (&files[2 * i], &files[2 * i + 1]);
    same_trials(bf, base, of, other)?;
    same_bins(&files[0], first, bf, base)?;
    if (&base.file, &base.world, &other.file, &other.world)
        != (&first.file, &first.world, &second.file, &second.world)
    {
        return Err(Error::refused(format!(
            "`{}` and `{}` do not compare what `{}` and `{}` do ({} against {} on {}): \
             every pair is the same base and other with another seed, base first",
            bf.display(),
            of.display(),
            files[0].display(),
            files[1].display(),
            first.file,
            second.file,
            first.world
        )));
    }
    if !seeds.insert(base.seed) {
        return Err(Error::refused(format!(
            "`{}` and `{}` repeat seed {}, which an earlier pair has: the same trials would \
             count twice; give each pair its own seed",
            bf.display(),
            of.display(),
            base.seed
        )));
    }
    Ok(())
}

/// Base and other ran the same trials: the same key, seed, trial count and bins.
fn same_trials(bf: &Path, base: &SweepResult, of: &Path, other: &SweepResult) -> Result<(), Error> {
    let differ = |what: &str, b: String, o: String| {
        Err(Error::refused(format!(
            "`{}` and `{}` did not run the same trials: {what} {b} against {o} (a pair shares \
             the seed, the trials and the bins; only the skill or the settings differ)",
            bf.display(),
            of.display()
        )))
    };
    if base.seed != other.seed {
        return differ("seed", base.seed.to_string(), other.seed.to_string());
    }
    if base.trials != other.trials {
        return differ("trials", base.trials.to_string(), other.trials.to_string());
    }
    same_bins(bf, base, of, other)
}

/// Two sweeps vary the same key over the same bins.
fn same_bins(af: &Path, a: &SweepResult, bf: &Path, b: &SweepResult) -> Result<(), Error> {
    let edges = |s: &SweepResult| s.cells.iter().map(|c| c.bounds[0]).collect::<Vec<_>>();
    if a.keys != b.keys || edges(a) != edges(b) {
        return Err(Error::refused(format!(
            "`{}` varies `{}` over {:?}, `{}` varies `{}` over {:?}: compare the same bins",
            af.display(),
            a.keys[0],
            edges(a),
            bf.display(),
            b.keys[0],
            edges(b)
        )));
    }
    Ok(())
}

/// The paired table of one bin: the trials pair up by the failures' world seeds;
/// none when the counts cannot come from the same trials.
fn pair_up(base: &CellResult, other: &CellResult) -> Option<Paired> {
    let failed = |c: &CellResult| c.failures.iter().map(|f| f.seed).collect::<BTreeSet<u64>>();
    let (fb, fo) = (failed(base), failed(other));
    let neither = fb.intersection(&fo).count();
    let base_only = fo.difference(&fb).count();
    let other_only = fb.difference(&fo).count();
    let consistent = base.trials == other.trials
        && fb.len() == base.trials - base.successes
        && fo.len() == other.trials - other.successes;
    let both =
        (base.trials.checked_sub(neither + base_only + other_only)).filter(|_| consistent)?;
    Some(Paired {
        both,
        base_only,
        other_only,
        neither,
    })
}

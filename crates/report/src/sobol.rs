//! First-order Sobol indices from one joint random sample ("given data"): how
//! much of a pass/fail outcome's variance each drawn parameter explains alone.
//!
//! For parameter k, the trials are sorted by their value of k and cut into
//! equal-count bins; the index is the share of the outcome's variance between
//! the bins, corrected for the share chance alone puts there (the ANOVA
//! estimator: (SSB - (M - 1) SSW / (N - M)) / SST, M bins of N trials), so that
//! a parameter that does nothing scores about 0, not about (M - 1) / N. Its 95 %
//! interval is the bootstrap's (trials resampled with replacement): the 2.5 and
//! 97.5 % percentiles of the resamples' estimates, less their bias (their mean
//! less the sample's estimate). The bias is real: a resample repeats about a
//! third of the trials, repeats fall into one bin and look like signal, so at
//! 500 trials the resamples' estimates sit about 0.02 above the sample's (a
//! parameter that does nothing: raw percentiles -0.01 to 0.045, against the
//! estimator's own spread of -0.014 to 0.026 over fresh samples).
//! It estimates Var(E[Y | X_k]) / Var(Y) when the parameters are drawn
//! independently; the indices' sum is what single parameters explain, and the
//! rest is their interactions and the values the study does not draw.

use ebt_world::random::{splitmix, unit};

/// One parameter's first-order index and its 95 % bootstrap interval.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FirstOrder {
    /// The estimate (may be a little below 0 for a parameter that does nothing).
    pub index: f64,
    /// The bootstrap's 2.5 and 97.5 % percentiles, less its bias.
    pub interval: (f64, f64),
}

/// How the indices are estimated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SobolSettings {
    /// Equal-count bins per parameter.
    pub bins: usize,
    /// Bootstrap resamples.
    pub resamples: usize,
    /// The bootstrap's seed: the same sample gives the same intervals.
    pub seed: u64,
}

impl Default for SobolSettings {
    /// 10 bins, 1000 resamples.
    fn default() -> SobolSettings {
        SobolSettings {
            bins: 10,
            resamples: 1000,
            seed: 0x5EED,
        }
    }
}

/// Each parameter's first-order index over the trials `values` (one row per
/// trial, one column per parameter) with outcomes `passed`; none when the
/// outcome never varies (every trial passed, or none did) or there are fewer
/// than two trials a bin.
pub fn first_order(
    values: &[Vec<f64>],
    passed: &[bool],
    settings: SobolSettings,
) -> Option<Vec<FirstOrder>> {
    let n = passed.len();
    let keys = values.first().map_or(0, Vec::len);
    let m = settings.bins.max(2);
    if n < 2 * m || values.len() != n {
        return None;
    }
    let all: Vec<usize> = (0..n).collect();
    let estimates: Vec<f64> = (0..keys)
        .map(|k| anova_share(values, passed, &all, k, m))
        .collect::<Option<_>>()?;
    let mut boot: Vec<Vec<f64>> = vec![Vec::with_capacity(settings.resamples); keys];
    let mut pick = vec![0; n];
    for r in 0..settings.resamples {
        resample(settings.seed, r, &mut pick);
        // A resample whose outcome does not vary has no shares to split.
        for (k, b) in boot.iter_mut().enumerate() {
            if let Some(e) = anova_share(values, passed, &pick, k, m) {
                b.push(e);
            }
        }
    }
    let indices = estimates
        .iter()
        .zip(&mut boot)
        .map(|(&index, b)| FirstOrder {
            index,
            interval: debiased_percentiles(index, b),
        })
        .collect();
    Some(indices)
}

/// Resample `r` of the bootstrap seeded `seed`: `pick.len()` trials drawn with
/// replacement from as many, written into `pick`.
fn resample(seed: u64, r: usize, pick: &mut [usize]) {
    let n = pick.len();
    let s = splitmix(seed ^ splitmix(r as u64));
    for (j, p) in pick.iter_mut().enumerate() {
        *p = ((unit(s ^ splitmix(j as u64)) * n as f64) as usize).min(n - 1);
    }
}

/// The bias-corrected share of the outcome's variance between `m` equal-count
/// bins of the trials `rows` sorted by parameter `k`; none when it does not vary.
fn anova_share(
    values: &[Vec<f64>],
    passed: &[bool],
    rows: &[usize],
    k: usize,
    m: usize,
) -> Option<f64> {
    let n = rows.len();
    let y = |r: usize| f64::from(u8::from(passed[r]));
    let mean = rows.iter().map(|&r| y(r)).sum::<f64>() / n as f64;
    let sst: f64 = rows.iter().map(|&r| (y(r) - mean).powi(2)).sum();
    if sst == 0.0 {
        return None;
    }
    let mut sorted = rows.to_vec();
    sorted.sort_by(|&a, &b| values[a][k].total_cmp(&values[b][k]));
    let (mut ssb, mut ssw) = (0.0, 0.0);
    for b in 0..m {
        let bin = &sorted[b * n / m..(b + 1) * n / m];
        let count = bin.len() as f64;
        let bin_mean = bin.iter().map(|&r| y(r)).sum::<f64>() / count;
        ssb += count * (bin_mean - mean).powi(2);
        ssw += bin.iter().map(|&r| (y(r) - bin_mean).powi(2)).sum::<f64>();
    }
    let within = ssw / (n - m) as f64;
    Some((ssb - (m - 1) as f64 * within) / sst)
}

/// The 2.5 and 97.5 % percentiles (nearest rank) of the resamples' estimates
/// `boot`, shifted by their bias against the sample's `index` (the point itself
/// when no resample varied).
fn debiased_percentiles(index: f64, boot: &mut [f64]) -> (f64, f64) {
    if boot.is_empty() {
        return (index, index);
    }
    let bias = boot.iter().sum::<f64>() / boot.len() as f64 - index;
    boot.sort_by(f64::total_cmp);
    let at = |q: f64| boot[((q * boot.len() as f64).ceil() as usize).clamp(1, boot.len()) - 1];
    (at(0.025) - bias, at(0.975) - bias)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `n` trials of three parameters uniform in [0, 1), from `seed`.
    fn sample(n: usize, seed: u64) -> Vec<Vec<f64>> {
        (0..n)
            .map(|i| {
                (0..3)
                    .map(|k| unit(splitmix(seed ^ splitmix((i * 3 + k) as u64))))
                    .collect()
            })
            .collect()
    }

    #[test]
    fn a_threshold_on_one_parameter_is_all_explained_by_it() {
        let x = sample(2000, 1);
        let y: Vec<bool> = x.iter().map(|r| r[0] < 0.5).collect();
        let s = first_order(&x, &y, SobolSettings::default()).expect("the outcome varies");
        // Ten bins: one straddles the threshold, so the binned share is a little under 1.
        assert!(s[0].index > 0.85, "{:?}", s[0]);
        for other in &s[1..] {
            assert!(other.index.abs() < 0.02, "{other:?}");
            assert!(other.interval.0 <= 0.0 + 0.01, "{other:?}");
        }
    }

    #[test]
    fn two_independent_halves_match_the_closed_form() {
        // Y = 1 when x0 < 0.5 and x1 < 0.5 (p = 1/4).
        // Var Y = 3/16; E[Y | x0] is 1/2 or 0 with equal odds, variance 1/16:
        // S0 = S1 = (1/16) / (3/16) = 1/3, S2 = 0, and 1/3 left to the interaction.
        let x = sample(4000, 2);
        let y: Vec<bool> = x.iter().map(|r| r[0] < 0.5 && r[1] < 0.5).collect();
        let settings = SobolSettings {
            resamples: 300,
            ..SobolSettings::default()
        };
        let s = first_order(&x, &y, settings).expect("the outcome varies");
        for k in &s[..2] {
            assert!((k.index - 1.0 / 3.0).abs() < 0.05, "{k:?}");
            assert!(
                k.interval.0 < 1.0 / 3.0 && 1.0 / 3.0 < k.interval.1,
                "{k:?}"
            );
        }
        assert!(s[2].index.abs() < 0.02, "{:?}", s[2]);
    }

    #[test]
    fn a_coin_that_reads_no_parameter_scores_about_zero() {
        let x = sample(1000, 3);
        let y: Vec<bool> = (0..1000).map(|i| unit(splitmix(99 ^ i)) < 0.5).collect();
        let s = first_order(&x, &y, SobolSettings::default()).expect("the outcome varies");
        for k in &s {
            // Without the correction each would be about (M - 1) / N = 0.009.
            assert!(k.index.abs() < 0.01, "{k:?}");
            assert!(k.interval.0 < 0.0 && 0.0 < k.interval.1, "{k:?}");
            // About as wide as the estimator's own spread (about +-0.014 at 1000
            // trials), not shifted up by the resamples' repeats (+0.01 at 1000).
            assert!(k.interval.1 < 0.025, "{k:?}");
        }
    }

    #[test]
    fn an_outcome_that_never_varies_has_no_indices() {
        let x = sample(100, 4);
        assert_eq!(
            first_order(&x, &[true; 100], SobolSettings::default()),
            None
        );
        assert_eq!(
            first_order(&x[..10], &[true, false].repeat(5), SobolSettings::default()),
            None
        );
    }

    #[test]
    fn the_same_sample_gives_the_same_intervals() {
        let x = sample(500, 5);
        let y: Vec<bool> = x.iter().map(|r| r[1] > 0.3).collect();
        let a = first_order(&x, &y, SobolSettings::default());
        assert_eq!(a, first_order(&x, &y, SobolSettings::default()));
    }

    #[test]
    fn raw_percentiles_of_a_key_that_does_nothing_sit_high() {
        // 500 trials of a coin (p = 0.36) that reads none of the keys: the
        // estimator's own 97.5 % over fresh samples, against the bootstrap's.
        let (n, p) = (500, 0.36);
        let coin = |seed: u64| -> Vec<bool> {
            (0..n)
                .map(|i| unit(splitmix(seed ^ splitmix(i as u64 + 7))) < p)
                .collect()
        };
        let mut fresh: Vec<f64> = (0..400)
            .map(|s| {
                let x = sample(n, 1000 + s);
                let y = coin(5000 + s);
                anova_share(&x, &y, &(0..n).collect::<Vec<_>>(), 0, 10).unwrap()
            })
            .collect();
        fresh.sort_by(f64::total_cmp);
        let fresh_high = fresh[389];
        let (mut raw_high, mut debiased_high) = (0.0, 0.0);
        let samples = 6;
        for s in 0..samples {
            let (x, y) = (sample(n, 77 + s), coin(99 + s));
            let settings = SobolSettings {
                resamples: 400,
                ..SobolSettings::default()
            };
            let est = first_order(&x, &y, settings).unwrap()[0];
            debiased_high += est.interval.1 / samples as f64;
            // The raw percentiles, from the same resamples.
            let mut pick = vec![0; n];
            let mut boot: Vec<f64> = (0..400)
                .map(|r| {
                    resample(settings.seed, r, &mut pick);
                    anova_share(&x, &y, &pick, 0, 10).unwrap()
                })
                .collect();
            boot.sort_by(f64::total_cmp);
            raw_high += boot[389] / samples as f64;
        }
        assert!(
            raw_high > fresh_high + 0.01,
            "raw {raw_high} against fresh {fresh_high}"
        );
        assert!(
            (debiased_high - fresh_high).abs() < 0.01,
            "less the bias {debiased_high} against fresh {fresh_high}"
        );
    }
}

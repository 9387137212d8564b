//! The statistics a success rate is reported with: the Wilson interval of one rate,
//! and for two rates measured on the same trials (paired by seed) the interval of
//! their difference, McNemar's exact test, and Fisher's exact test of the unpaired view.

/// z of a two-sided 95 % interval.
const Z: f64 = 1.959_964;

/// The 95 % Wilson score interval of `successes` in `trials`, as rates from 0 to 1
/// (0 to 1 when there is no trial): unlike the normal approximation, it stays in
/// [0, 1] and does not shrink to a point at 0 % or 100 %.
pub fn wilson(successes: usize, trials: usize) -> (f64, f64) {
    if trials == 0 {
        return (0.0, 1.0);
    }
    let (k, n) = (successes as f64, trials as f64);
    let p = k / n;
    let centre = (p + Z * Z / (2.0 * n)) / (1.0 + Z * Z / n);
    let half = Z / (1.0 + Z * Z / n) * (p * (1.0 - p) / n + Z * Z / (4.0 * n * n)).sqrt();
    ((centre - half).max(0.0), (centre + half).min(1.0))
}

/// Two outcomes of the same trials: the paired 2x2 table, counts of trials.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Paired {
    /// Both succeeded.
    pub both: usize,
    /// Only the base succeeded.
    pub base_only: usize,
    /// Only the other succeeded.
    pub other_only: usize,
    /// Neither succeeded.
    pub neither: usize,
}

impl Paired {
    /// The trials.
    pub fn trials(&self) -> usize {
        self.both + self.base_only + self.other_only + self.neither
    }

    /// The base's successes.
    pub fn base(&self) -> usize {
        self.both + self.base_only
    }

    /// The other's successes.
    pub fn other(&self) -> usize {
        self.both + self.other_only
    }

    /// The other's rate less the base's.
    pub fn difference(&self) -> f64 {
        let n = self.trials().max(1) as f64;
        (self.other_only as f64 - self.base_only as f64) / n
    }

    /// The 95 % interval of [`difference`](Self::difference) for paired data: Newcombe's
    /// (1998) method 10, the two Wilson intervals combined with the correlation of the
    /// pairs (phi, corrected for continuity as Newcombe writes it). It stays in [-1, 1]
    /// and, unlike Wald's, does not collapse when no trial is discordant.
    pub fn newcombe(&self) -> (f64, f64) {
        let n = self.trials();
        if n == 0 {
            return (-1.0, 1.0);
        }
        let nf = n as f64;
        let (p1, p2) = (self.base() as f64 / nf, self.other() as f64 / nf);
        let (l1, u1) = wilson(self.base(), n);
        let (l2, u2) = wilson(self.other(), n);
        let phi = self.phi();
        let d = p2 - p1;
        let low = (p2 - l2).powi(2) - 2.0 * phi * (p2 - l2) * (u1 - p1) + (u1 - p1).powi(2);
        let high = (u2 - p2).powi(2) - 2.0 * phi * (u2 - p2) * (p1 - l1) + (p1 - l1).powi(2);
        (
            (d - low.max(0.0).sqrt()).max(-1.0),
            (d + high.max(0.0).sqrt()).min(1.0),
        )
    }

    /// The pairs' correlation for [`newcombe`](Self::newcombe): (ad - bc) less n/2 when
    /// above it, 0 between 0 and n/2, over the root of the margins' product; 0 when a
    /// margin is empty.
    fn phi(&self) -> f64 {
        let [a, b, c, d] =
            [self.both, self.base_only, self.other_only, self.neither].map(|x| x as f64);
        let margins = (a + b) * (c + d) * (a + c) * (b + d);
        if margins == 0.0 {
            return 0.0;
        }
        let cross = a * d - b * c;
        let half = self.trials() as f64 / 2.0;
        let corrected = if cross > half {
            cross - half
        } else if cross < 0.0 {
            cross
        } else {
            0.0
        };
        corrected / margins.sqrt()
    }

    /// McNemar's exact test, two-sided: the chance of discordant trials at least this
    /// lopsided if either side were as likely to win each, `2 P(X <= min)` with X
    /// binomial over the discordant trials at 1/2, at most 1.
    pub fn mcnemar_p(&self) -> f64 {
        let n = self.base_only + self.other_only;
        let k = self.base_only.min(self.other_only);
        let tail: f64 = (0..=k).map(|i| binomial_half(n, i)).sum();
        (2.0 * tail).min(1.0)
    }

    /// Fisher's exact test of the unpaired view (the two rates as independent samples).
    pub fn fisher_p(&self) -> f64 {
        fisher_p(self.base(), self.trials(), self.other(), self.trials())
    }
}

/// P(X = k) for X binomial over `n` trials at 1/2, through logarithms (n in the thousands).
fn binomial_half(n: usize, k: usize) -> f64 {
    (ln_choose(n, k) - n as f64 * std::f64::consts::LN_2).exp()
}

/// ln C(n, k).
fn ln_choose(n: usize, k: usize) -> f64 {
    ln_factorial(n) - ln_factorial(k) - ln_factorial(n - k)
}

/// ln n!, summed: exact enough for the counts of a sweep and free of approximations.
fn ln_factorial(n: usize) -> f64 {
    (2..=n).map(|i| (i as f64).ln()).sum()
}

/// Fisher's exact test, two-sided, of `k1` successes in `n1` against `k2` in `n2`: the
/// total chance, with the margins fixed, of every table no more likely than the one seen
/// (a relative tolerance of 1e-7 counts ties, as R's `fisher.test` does).
pub fn fisher_p(k1: usize, n1: usize, k2: usize, n2: usize) -> f64 {
    let successes = k1 + k2;
    let n = n1 + n2;
    let p = |x: usize| ln_choose(n1, x) + ln_choose(n2, successes - x) - ln_choose(n, successes);
    let lo = successes.saturating_sub(n2);
    let hi = successes.min(n1);
    let seen = p(k1);
    let total: f64 = (lo..=hi)
        .map(p)
        .filter(|&q| q <= seen + 1e-7_f64.ln_1p())
        .map(f64::exp)
        .sum();
    total.min(1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() < tol
    }

    #[test]
    fn fisher_matches_its_textbook_values() {
        // Fisher's tea tasting: 3 of 4 cups right, two-sided 0.4857.
        assert!(close(fisher_p(3, 4, 1, 4), 0.485_714, 1e-5));
        // 1 of 12 men studying against 9 of 12 women (the textbook example): 0.002759 ...
        assert!(
            close(fisher_p(1, 12, 9, 12), 0.002_759, 1e-6),
            "{}",
            fisher_p(1, 12, 9, 12)
        );
        // ... and the same table seen from the other side.
        assert!(close(fisher_p(9, 12, 1, 12), fisher_p(1, 12, 9, 12), 1e-12));
        assert!(close(fisher_p(5, 10, 5, 10), 1.0, 1e-12));
    }

    #[test]
    fn mcnemar_is_twice_the_binomial_tail() {
        // 9 discordant trials all one way: 2 / 2^9.
        let t = Paired {
            both: 50,
            base_only: 0,
            other_only: 9,
            neither: 41,
        };
        assert!(close(t.mcnemar_p(), 2.0 / 512.0, 1e-12));
        // 3 against 7: 2 * (1 + 10 + 45 + 120) / 1024.
        let t = Paired {
            both: 0,
            base_only: 3,
            other_only: 7,
            neither: 0,
        };
        assert!(close(t.mcnemar_p(), 2.0 * 176.0 / 1024.0, 1e-12));
        // No discordant trial: nothing to tell.
        assert_eq!(
            Paired {
                both: 4,
                base_only: 0,
                other_only: 0,
                neither: 6
            }
            .mcnemar_p(),
            1.0
        );
    }

    #[test]
    fn newcombes_paired_interval_brackets_the_difference() {
        for t in [
            Paired {
                both: 50,
                base_only: 0,
                other_only: 9,
                neither: 41,
            },
            Paired {
                both: 0,
                base_only: 0,
                other_only: 0,
                neither: 100,
            },
            Paired {
                both: 100,
                base_only: 0,
                other_only: 0,
                neither: 0,
            },
            Paired {
                both: 10,
                base_only: 30,
                other_only: 5,
                neither: 55,
            },
            Paired {
                both: 0,
                base_only: 0,
                other_only: 100,
                neither: 0,
            },
        ] {
            let (lo, hi) = t.newcombe();
            let d = t.difference();
            assert!(
                -1.0 <= lo && lo <= d && d <= hi && hi <= 1.0,
                "{t:?}: {lo} {d} {hi}"
            );
        }
        // All 9 discordant trials one way: the interval excludes 0, as McNemar's p < 0.05 does.
        let (lo, _) = Paired {
            both: 50,
            base_only: 0,
            other_only: 9,
            neither: 41,
        }
        .newcombe();
        assert!(lo > 0.0, "{lo}");
        // One discordant trial in 100: not distinguishable.
        let (lo, hi) = Paired {
            both: 50,
            base_only: 0,
            other_only: 1,
            neither: 49,
        }
        .newcombe();
        assert!(lo < 0.0 && hi > 0.0);
    }

    #[test]
    fn newcombes_interval_is_the_unpaired_one_when_the_pairs_are_uncorrelated() {
        // phi = 0 (ad = bc): method 10 is the square-and-add of the two Wilson intervals.
        let t = Paired {
            both: 25,
            base_only: 25,
            other_only: 25,
            neither: 25,
        };
        let (l1, u1) = wilson(t.base(), 100);
        let (l2, u2) = wilson(t.other(), 100);
        let (p1, p2) = (0.5, 0.5);
        let (lo, hi) = t.newcombe();
        assert!(close(
            lo,
            -((p2 - l2).powi(2) + (u1 - p1).powi(2)).sqrt(),
            1e-12
        ));
        assert!(close(
            hi,
            ((u2 - p2).powi(2) + (p1 - l1).powi(2)).sqrt(),
            1e-12
        ));
    }

    #[test]
    fn wilsons_interval_matches_known_values() {
        // 0 of 20: 0 to 16.1 %; 10 of 20: 29.9 to 70.1 %.
        let (lo, hi) = wilson(0, 20);
        assert!(lo == 0.0 && close(hi, 0.161_1, 1e-4));
        let (lo, hi) = wilson(10, 20);
        assert!(close(lo, 0.299_3, 1e-4) && close(hi, 0.700_7, 1e-4));
    }
}

//! Seeded draws. Every random number of a run comes from a seed through
//! SplitMix64, so a trial's world depends only on its seed: not on the order
//! threads take trials, nor on how many there are.

/// SplitMix64's finaliser: a small, well-mixed hash of a 64-bit state.
pub fn splitmix(mut x: u64) -> u64 {
    x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    x = (x ^ (x >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    x = (x ^ (x >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    x ^ (x >> 31)
}

/// A uniform draw in [0, 1) from a seed.
pub fn unit(seed: u64) -> f64 {
    (splitmix(seed) >> 11) as f64 / (1u64 << 53) as f64
}

/// The seed of the random value `name` under a run's `seed`: FNV-1a of the
/// name, mixed with the seed, so that adding a value leaves the others' draws alone.
pub fn named(seed: u64, name: &str) -> u64 {
    let h = name.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    });
    splitmix(seed ^ splitmix(h))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn named_draws_differ_by_name_and_seed() {
        assert_ne!(named(1, "a"), named(1, "b"));
        assert_ne!(named(1, "a"), named(2, "a"));
        assert_eq!(named(3, "phase"), named(3, "phase"));
    }

    #[test]
    fn unit_is_uniform() {
        let n = 20_000;
        let mut hist = [0usize; 10];
        for s in 0..n {
            hist[(unit(s) * 10.0) as usize] += 1;
        }
        for h in hist {
            assert!(
                (h as f64 - n as f64 / 10.0).abs() < 0.06 * n as f64 / 10.0,
                "{hist:?}"
            );
        }
    }
}

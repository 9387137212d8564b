//! The force sensor's noise (`robot.force_noise`): zero-mean Gaussian on each
//! axis of the sensed force, drawn anew every tick from the world's noise seed
//! and the tick's index, so that a run still depends on its seed alone.

use ebt_world::random::{splitmix, unit};
use nalgebra::Vector3;

/// The noise the tree reads on top of the sensed force at tick `index`: `sigma`
/// times three independent standard normal draws (none when `sigma` is 0).
pub(super) fn force_noise(seed: u64, index: u64, sigma: f64) -> Vector3<f64> {
    if sigma == 0.0 {
        return Vector3::zeros();
    }
    let s = splitmix(seed ^ splitmix(index));
    // In (0, 1]: the logarithm below stays finite.
    let u = |k: u64| 1.0 - unit(s ^ splitmix(k));
    // Box-Muller: each pair of uniforms gives two independent normals.
    let (r1, r2) = ((-2.0 * u(1).ln()).sqrt(), (-2.0 * u(3).ln()).sqrt());
    let (a1, a2) = (std::f64::consts::TAU * u(2), std::f64::consts::TAU * u(4));
    sigma * Vector3::new(r1 * a1.cos(), r1 * a1.sin(), r2 * a2.cos())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_exact_sensor_adds_nothing() {
        assert_eq!(force_noise(7, 3, 0.0), Vector3::zeros());
    }

    #[test]
    fn the_noise_is_zero_mean_with_the_given_deviation_on_each_axis() {
        let (n, sigma) = (40_000u64, 2.0);
        let (mut sum, mut sq, mut xy) = (Vector3::zeros(), Vector3::zeros(), 0.0);
        let mut beyond = 0;
        for i in 0..n {
            let e = force_noise(11, i, sigma);
            sum += e;
            sq += e.component_mul(&e);
            xy += e.x * e.y;
            beyond += usize::from(e.x.abs() > 2.0 * sigma);
        }
        let n = n as f64;
        for k in 0..3 {
            // Standard errors: sigma / sqrt(n) = 0.01 on the mean, about 0.007 sigma on the deviation.
            assert!((sum[k] / n).abs() < 0.04, "mean {}", sum[k] / n);
            assert!(
                ((sq[k] / n).sqrt() / sigma - 1.0).abs() < 0.03,
                "sd {}",
                (sq[k] / n).sqrt()
            );
        }
        assert!(
            (xy / n / (sigma * sigma)).abs() < 0.03,
            "x and y correlated"
        );
        // A normal's two-sided 2-sigma tail is 4.55 %.
        assert!(
            (beyond as f64 / n - 0.0455).abs() < 0.005,
            "tail {}",
            beyond as f64 / n
        );
    }

    #[test]
    fn the_noise_depends_on_the_seed_and_the_tick_only() {
        assert_eq!(force_noise(5, 9, 1.0), force_noise(5, 9, 1.0));
        assert_ne!(force_noise(5, 9, 1.0), force_noise(5, 10, 1.0));
        assert_ne!(force_noise(5, 9, 1.0), force_noise(6, 9, 1.0));
    }
}

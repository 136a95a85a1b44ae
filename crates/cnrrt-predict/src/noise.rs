//! Prediction noise for the robustness experiment (paper §4.5): the predicted corners are
//! shifted by Gaussian noise or a share of them is deleted, seeded, before the hull and the
//! three corner sets are formed.
use cnrrt_core::{Bounds, Point, SeededRng};

/// A perturbation of the predicted corners.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub enum Noise {
    /// The prediction as it is.
    #[default]
    None,
    /// Each corner moves by independent `N(0, σ²)` offsets in x and y (cells), rounded to the
    /// nearest cell centre and clamped into the map.
    Shift {
        /// Standard deviation in cells (the paper uses 2 and 4).
        sigma: f64,
    },
    /// Each corner is dropped independently with this probability (the paper: 0.3, 0.6).
    Delete {
        /// Probability of deletion, in `[0, 1]`.
        fraction: f64,
    },
}

/// A noise setting outside its range.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum NoiseError {
    /// σ negative or not finite.
    #[error("noise sigma {0} is invalid; expected a finite value >= 0 (cells)")]
    Sigma(f64),
    /// Deletion fraction outside [0, 1].
    #[error("deletion fraction {0} is invalid; expected a value in [0, 1]")]
    Fraction(f64),
}

impl Noise {
    /// Checks the parameter.
    pub fn validate(&self) -> Result<(), NoiseError> {
        match *self {
            Noise::Shift { sigma } if !(sigma.is_finite() && sigma >= 0.0) => {
                Err(NoiseError::Sigma(sigma))
            }
            Noise::Delete { fraction } if !(0.0..=1.0).contains(&fraction) => {
                Err(NoiseError::Fraction(fraction))
            }
            _ => Ok(()),
        }
    }
}

/// Applies `noise` to the predicted corners `predicted` inside `bounds`, drawing from `seed`.
/// Returns the perturbed points and, for [`Noise::Delete`], the deleted ones (they remain
/// corners, just not predicted ones, so the caller returns them to the other sets).
///
/// ```
/// use cnrrt_core::{Bounds, Point};
/// use cnrrt_predict::noise::{perturb, Noise};
/// let b = Bounds::new(Point::new(-0.5, -0.5), Point::new(99.5, 99.5)).unwrap();
/// let pts: Vec<Point> = (0..100).map(|i| Point::new(i as f64, 50.0)).collect();
/// let (kept, dropped) = perturb(&pts, Noise::Delete { fraction: 0.3 }, &b, 7).unwrap();
/// assert_eq!(kept.len() + dropped.len(), 100);
/// let (moved, _) = perturb(&pts, Noise::Shift { sigma: 2.0 }, &b, 7).unwrap();
/// assert!(moved.iter().all(|p| b.contains(p) && p.x.fract() == 0.0));
/// ```
pub fn perturb(
    predicted: &[Point],
    noise: Noise,
    bounds: &Bounds,
    seed: u64,
) -> Result<(Vec<Point>, Vec<Point>), NoiseError> {
    noise.validate()?;
    let mut rng = SeededRng::new(seed);
    match noise {
        Noise::None => Ok((predicted.to_vec(), Vec::new())),
        Noise::Delete { fraction } => {
            let (mut kept, mut dropped) = (Vec::new(), Vec::new());
            for &p in predicted {
                if rng.chance(fraction) {
                    dropped.push(p);
                } else {
                    kept.push(p);
                }
            }
            Ok((kept, dropped))
        }
        Noise::Shift { sigma } => {
            // Cell centres are integers; the last one on each axis is max - 0.5.
            let clamp = |v: f64, lo: f64, hi: f64| v.round().clamp(lo + 0.5, hi - 0.5);
            let moved = predicted
                .iter()
                .map(|p| {
                    let (dx, dy) = gaussian_pair(&mut rng);
                    Point::new(
                        clamp(p.x + sigma * dx, bounds.min.x, bounds.max.x),
                        clamp(p.y + sigma * dy, bounds.min.y, bounds.max.y),
                    )
                })
                .collect();
            Ok((moved, Vec::new()))
        }
    }
}

/// Two independent standard normal draws (Box–Muller with libm, so every platform gives the
/// same numbers for the same seed).
fn gaussian_pair(rng: &mut SeededRng) -> (f64, f64) {
    let u1 = 1.0 - rng.unit_f64(); // (0, 1]: ln is finite
    let u2 = rng.unit_f64();
    let r = libm::sqrt(-2.0 * libm::log(u1));
    let t = 2.0 * std::f64::consts::PI * u2;
    (r * libm::cos(t), r * libm::sin(t))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bounds() -> Bounds {
        Bounds::new(Point::new(-0.5, -0.5), Point::new(223.5, 223.5)).unwrap()
    }

    #[test]
    fn shift_has_the_requested_spread_and_no_bias() {
        let pts = vec![Point::new(112.0, 112.0); 20_000];
        for sigma in [2.0, 4.0] {
            let (moved, _) = perturb(&pts, Noise::Shift { sigma }, &bounds(), 1).unwrap();
            let n = moved.len() as f64;
            let mean = moved.iter().map(|p| p.x - 112.0).sum::<f64>() / n;
            let var = moved.iter().map(|p| (p.x - 112.0).powi(2)).sum::<f64>() / n;
            // Rounding to cells adds 1/12 to the variance.
            let expected = sigma * sigma + 1.0 / 12.0;
            assert!(mean.abs() < 0.1, "mean {mean}");
            assert!(
                (var / expected - 1.0).abs() < 0.05,
                "var {var} vs {expected}"
            );
        }
    }

    #[test]
    fn deletion_rate_matches_and_is_seeded() {
        let pts: Vec<Point> = (0..20_000)
            .map(|i| Point::new((i % 200) as f64, 3.0))
            .collect();
        for fraction in [0.3, 0.6] {
            let (kept, dropped) = perturb(&pts, Noise::Delete { fraction }, &bounds(), 9).unwrap();
            let rate = dropped.len() as f64 / pts.len() as f64;
            assert!((rate - fraction).abs() < 0.015, "rate {rate}");
            assert_eq!(kept.len() + dropped.len(), pts.len());
            let again = perturb(&pts, Noise::Delete { fraction }, &bounds(), 9).unwrap();
            assert_eq!(again, (kept, dropped));
        }
    }

    #[test]
    fn shifted_points_stay_on_cells_inside_the_map() {
        let pts = vec![Point::new(0.0, 223.0), Point::new(223.0, 0.0)];
        let (moved, _) = perturb(&pts, Noise::Shift { sigma: 50.0 }, &bounds(), 3).unwrap();
        for p in moved {
            assert!((0.0..=223.0).contains(&p.x) && (0.0..=223.0).contains(&p.y));
            assert_eq!((p.x.fract(), p.y.fract()), (0.0, 0.0));
        }
    }

    #[test]
    fn bad_parameters_are_errors() {
        let b = bounds();
        assert!(perturb(&[], Noise::Shift { sigma: -1.0 }, &b, 0).is_err());
        assert!(perturb(&[], Noise::Shift { sigma: f64::NAN }, &b, 0).is_err());
        assert!(perturb(&[], Noise::Delete { fraction: 1.5 }, &b, 0).is_err());
        assert!(perturb(&[], Noise::Delete { fraction: f64::NAN }, &b, 0).is_err());
    }
}

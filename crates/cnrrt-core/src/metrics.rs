//! Path metrics exactly as docs/conventions.md ("Metrics") defines them (paper §3.1), and
//! the mean ± standard deviation the results report them as.
use crate::Point;
use std::f64::consts::PI;

/// Length of a polyline: `Σ ‖p(i+1) − p(i)‖`. Zero for fewer than two points.
///
/// ```
/// use cnrrt_core::{path_length, Point};
/// let p = [Point::new(0.0, 0.0), Point::new(1.0, 0.0), Point::new(1.0, 2.0)];
/// assert_eq!(path_length(&p), 3.0);
/// assert_eq!(path_length(&[]), 0.0);
/// ```
pub fn path_length(path: &[Point]) -> f64 {
    path.windows(2)
        .map(|w| nalgebra::distance(&w[0], &w[1]))
        .sum()
}

/// Wraps an angle difference into `(−π, π]`.
///
/// ```
/// use cnrrt_core::wrap_angle;
/// use std::f64::consts::PI;
/// assert_eq!(wrap_angle(-PI), PI);
/// assert!((wrap_angle(1.5 * PI) + 0.5 * PI).abs() < 1e-12);
/// ```
pub fn wrap_angle(a: f64) -> f64 {
    let mut w = a % (2.0 * PI);
    if w <= -PI {
        w += 2.0 * PI;
    } else if w > PI {
        w -= 2.0 * PI;
    }
    w
}

/// Smoothness: `Σ |θ(i) − θ(i−1)|` over consecutive segments, each difference wrapped into
/// `(−π, π]`, `θ(i) = atan2(Δy, Δx)`. Zero-length segments are dropped first. Lower is smoother;
/// a straight path scores zero.
///
/// ```
/// use cnrrt_core::{path_smoothness, Point};
/// use std::f64::consts::FRAC_PI_2;
/// // a right-angle turn, with a repeated point that must be ignored
/// let p = [Point::new(0.0, 0.0), Point::new(1.0, 0.0), Point::new(1.0, 0.0), Point::new(1.0, 1.0)];
/// assert!((path_smoothness(&p) - FRAC_PI_2).abs() < 1e-12);
/// ```
pub fn path_smoothness(path: &[Point]) -> f64 {
    let mut total = 0.0;
    let mut previous: Option<f64> = None;
    for w in path.windows(2) {
        let d = w[1] - w[0];
        if d.x == 0.0 && d.y == 0.0 {
            continue;
        }
        let theta = libm::atan2(d.y, d.x);
        if let Some(prev) = previous {
            total += wrap_angle(theta - prev).abs();
        }
        previous = Some(theta);
    }
    total
}

/// Mean and sample standard deviation (divisor `n − 1`; 0 for one value) of `values`, as the
/// results tables report every figure; `None` when there are none.
///
/// ```
/// use cnrrt_core::mean_std;
/// assert_eq!(mean_std(&[1.0, 2.0, 3.0]), Some((2.0, 1.0)));
/// assert_eq!(mean_std(&[4.0]), Some((4.0, 0.0)));
/// assert_eq!(mean_std(&[]), None);
/// ```
pub fn mean_std(values: &[f64]) -> Option<(f64, f64)> {
    if values.is_empty() {
        return None;
    }
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let var = if values.len() > 1 {
        values.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)
    } else {
        0.0
    };
    Some((mean, var.sqrt()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    #[test]
    fn length_of_hand_computed_paths() {
        assert_eq!(path_length(&[p(1.0, 1.0)]), 0.0);
        assert_eq!(
            path_length(&[p(0.0, 0.0), p(3.0, 4.0), p(3.0, 4.0), p(6.0, 8.0)]),
            10.0
        );
        let square = [
            p(0.0, 0.0),
            p(2.0, 0.0),
            p(2.0, 2.0),
            p(0.0, 2.0),
            p(0.0, 0.0),
        ];
        assert_eq!(path_length(&square), 8.0);
    }

    #[test]
    fn smoothness_of_straight_and_turning_paths() {
        assert_eq!(
            path_smoothness(&[p(0.0, 0.0), p(1.0, 1.0), p(5.0, 5.0)]),
            0.0
        );
        assert_eq!(path_smoothness(&[p(0.0, 0.0)]), 0.0);
        assert_eq!(path_smoothness(&[p(0.0, 0.0), p(0.0, 0.0)]), 0.0);
        // square loop: four right-angle turns minus the last (3 turns between 4 segments)
        let square = [
            p(0.0, 0.0),
            p(2.0, 0.0),
            p(2.0, 2.0),
            p(0.0, 2.0),
            p(0.0, 0.0),
        ];
        assert!((path_smoothness(&square) - 1.5 * PI).abs() < 1e-12);
        // a U-turn is exactly π
        assert!((path_smoothness(&[p(0.0, 0.0), p(1.0, 0.0), p(0.0, 0.0)]) - PI).abs() < 1e-12);
    }

    #[test]
    fn smoothness_wraps_across_the_branch_cut() {
        // heading from just above −x (θ ≈ π) to just below −x (θ ≈ −π): a tiny turn, not ≈ 2π
        let path = [p(1.0, 0.0), p(0.0, 0.01), p(-1.0, 0.0)];
        let s = path_smoothness(&path);
        let expected = 2.0 * (0.01f64).atan();
        assert!((s - expected).abs() < 1e-12, "{s} vs {expected}");
    }

    #[test]
    fn smoothness_drops_zero_length_segments_between_turns() {
        let a = [p(0.0, 0.0), p(1.0, 0.0), p(2.0, 1.0)];
        let b = [
            p(0.0, 0.0),
            p(0.0, 0.0),
            p(1.0, 0.0),
            p(1.0, 0.0),
            p(2.0, 1.0),
            p(2.0, 1.0),
        ];
        assert_eq!(path_smoothness(&a), path_smoothness(&b));
        assert!((path_smoothness(&a) - std::f64::consts::FRAC_PI_4).abs() < 1e-12);
    }

    #[test]
    fn wrap_angle_range() {
        for k in -20..=20 {
            let a = k as f64 * 0.7;
            let w = wrap_angle(a);
            assert!(w > -PI && w <= PI, "{a} -> {w}");
            let turns = (a - w) / (2.0 * PI);
            assert!((turns - turns.round()).abs() < 1e-9);
        }
    }
}

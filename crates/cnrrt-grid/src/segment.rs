//! Exact supercover traversal: every cell whose closed square the closed segment touches.
use crate::OccupancyGrid;
use crate::grid::half_open_index;
use cnrrt_core::{Point, Validity};
use robust::{Coord, orient2d};

/// The smallest cell index `k` whose closed interval `[k−0.5, k+0.5]` reaches `lo`.
#[inline]
fn first_touching(lo: f64) -> i64 {
    let mut k = (lo - 0.5).ceil();
    if k - 0.5 >= lo {
        k -= 1.0;
    } else if k + 0.5 < lo {
        k += 1.0;
    }
    k as i64
}

/// The largest cell index `k` whose closed interval `[k−0.5, k+0.5]` reaches `hi`.
#[inline]
fn last_touching(hi: f64) -> i64 {
    let mut k = (hi + 0.5).floor();
    if k + 0.5 <= hi {
        k += 1.0;
    } else if k - 0.5 > hi {
        k -= 1.0;
    }
    k as i64
}

/// The minor-axis cells touched at one strip boundary: `first` for the low end of a range,
/// `last` for its high end.
#[derive(Clone, Copy)]
struct Touch {
    first: i64,
    last: i64,
}

impl Touch {
    #[inline]
    fn exact(v: f64) -> Self {
        Self {
            first: first_touching(v),
            last: last_touching(v),
        }
    }
}

/// Calls `visit(major, minor)` for every touched cell, in order along the major axis; stops
/// early when `visit` returns `false`. Returns whether the walk completed.
///
/// Coordinates are `(u, v)`: `u` the major axis (`|Δu| ≥ |Δv|`). Interior strip boundaries are
/// evaluated in floating point and, when the value lies within rounding distance of a cell
/// boundary, decided exactly with an adaptive-precision orientation predicate.
#[inline]
fn walk(a: (f64, f64), b: (f64, f64), mut visit: impl FnMut(i64, i64) -> bool) -> bool {
    let ((u0, v0), (u1, v1)) = if a.0 <= b.0 { (a, b) } else { (b, a) };
    let du = u1 - u0;
    let slope = if du > 0.0 { (v1 - v0) / du } else { 0.0 };
    let rising = v1 >= v0;
    let tol = 1e-9 * (1.0 + v0.abs() + v1.abs());
    let boundary = |ub: f64| -> Touch {
        let est = v0 + (ub - u0) * slope;
        let m = (est - 0.5).round();
        let h = m + 0.5;
        if (est - h).abs() > tol {
            return Touch::exact(est);
        }
        // orient > 0: (ub, h) lies left of (u0,v0)→(u1,v1), i.e. above the line: v(ub) < h.
        let o = orient2d(
            Coord { x: u0, y: v0 },
            Coord { x: u1, y: v1 },
            Coord { x: ub, y: h },
        );
        let m = m as i64;
        if o > 0.0 {
            Touch { first: m, last: m }
        } else if o < 0.0 {
            Touch {
                first: m + 1,
                last: m + 1,
            }
        } else {
            Touch {
                first: m,
                last: m + 1,
            }
        }
    };
    let k_first = first_touching(u0);
    let k_last = last_touching(u1);
    let mut entry = Touch::exact(v0);
    for k in k_first..=k_last {
        let exit = if k == k_last {
            Touch::exact(v1)
        } else {
            boundary(k as f64 + 0.5)
        };
        let (lo, hi) = if rising {
            (entry.first, exit.last)
        } else {
            (exit.first, entry.last)
        };
        for m in lo..=hi {
            if !visit(k, m) {
                return false;
            }
        }
        entry = exit;
    }
    true
}

/// Calls `visit(row, col)` for every cell touched by the closed segment `a→b`, stopping when it
/// returns `false`; returns whether every call returned `true`. Non-finite or huge coordinates
/// visit nothing and return `false`.
fn for_each_touched(a: &Point, b: &Point, mut visit: impl FnMut(i64, i64) -> bool) -> bool {
    let finite = [a.x, a.y, b.x, b.y]
        .iter()
        .all(|v| v.is_finite() && v.abs() < 1e12);
    if !finite {
        return false;
    }
    if (b.x - a.x).abs() >= (b.y - a.y).abs() {
        walk((a.x, a.y), (b.x, b.y), |col, row| visit(row, col))
    } else {
        walk((a.y, a.x), (b.y, b.x), visit)
    }
}

/// Every cell `(row, col)` whose closed square the closed segment `a→b` touches (SPEC.md's
/// conservative supercover), ordered along the segment's major axis. Cells may lie outside the
/// map (negative or past the edge). Empty for non-finite input.
///
/// A segment through a lattice corner touches all four cells around it:
///
/// ```
/// use cnrrt_core::Point;
/// use cnrrt_grid::segment_cells;
/// let cells = segment_cells(&Point::new(0.0, 0.0), &Point::new(1.0, 1.0));
/// assert_eq!(cells, vec![(0, 0), (1, 0), (0, 1), (1, 1)]);
/// ```
pub fn segment_cells(a: &Point, b: &Point) -> Vec<(i64, i64)> {
    let mut out = Vec::new();
    for_each_touched(a, b, |r, c| {
        out.push((r, c));
        true
    });
    out
}

impl Validity for OccupancyGrid {
    /// Inside the map and in a free cell.
    #[inline]
    fn is_valid_point(&self, p: &Point) -> bool {
        match (half_open_index(p.x), half_open_index(p.y)) {
            (Some(c), Some(r)) => !self.is_occupied(r as isize, c as isize),
            _ => false,
        }
    }

    /// Both ends valid and every cell whose closed square the closed segment touches is free.
    fn is_valid_segment(&self, a: &Point, b: &Point) -> bool {
        if !self.is_valid_point(a) || !self.is_valid_point(b) {
            return false;
        }
        for_each_touched(a, b, |r, c| !self.is_occupied(r as isize, c as isize))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    #[test]
    fn touching_helpers() {
        assert_eq!(first_touching(0.5), 0);
        assert_eq!(last_touching(0.5), 1);
        assert_eq!(first_touching(0.2), 0);
        assert_eq!(last_touching(0.2), 0);
        assert_eq!(first_touching(-0.5), -1);
        assert_eq!(last_touching(-0.5), 0);
        let tiny = -0.5 + f64::EPSILON / 4.0;
        assert!(tiny > -0.5);
        assert_eq!(first_touching(tiny), 0);
    }

    #[test]
    fn horizontal_segment_along_a_grid_line_touches_both_rows() {
        let cells = segment_cells(&p(0.0, 0.5), &p(2.0, 0.5));
        assert_eq!(cells, vec![(0, 0), (1, 0), (0, 1), (1, 1), (0, 2), (1, 2)]);
    }

    #[test]
    fn degenerate_segment_is_its_point() {
        assert_eq!(segment_cells(&p(1.0, 2.0), &p(1.0, 2.0)), vec![(2, 1)]);
        assert_eq!(segment_cells(&p(0.5, 0.5), &p(0.5, 0.5)).len(), 4);
    }

    #[test]
    fn map_edge_point_is_valid_but_no_motion_along_the_edge_is() {
        let g = OccupancyGrid::new(3, 3).unwrap();
        assert!(g.is_valid_point(&p(-0.5, 1.0)));
        assert!(!g.is_valid_segment(&p(-0.5, 1.0), &p(1.0, 1.0)));
        assert!(g.is_valid_segment(&p(-0.49, 1.0), &p(1.0, 1.0)));
        assert!(!g.is_valid_segment(&p(0.0, 0.0), &p(f64::NAN, 1.0)));
    }
}

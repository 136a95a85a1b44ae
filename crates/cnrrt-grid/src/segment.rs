//! Exact supercover traversal: every cell whose closed square the closed segment touches.
use crate::OccupancyGrid;
use crate::grid::half_open_index;
use cnrrt_core::{Point, Validity};
use robust::{Coord, orient2d};

/// `floor(x)` for `|x| < 2^62` without a libm call (x86-64 without SSE4.1 has no rounding
/// instruction, and this is the innermost loop of every collision check).
#[inline(always)]
fn floor_i64(x: f64) -> i64 {
    let t = x as i64; // truncates toward zero
    t - i64::from((t as f64) > x)
}

/// `ceil(x)` for `|x| < 2^62`.
#[inline(always)]
fn ceil_i64(x: f64) -> i64 {
    let t = x as i64;
    t + i64::from((t as f64) < x)
}

/// The integer nearest to `x` (either one at a tie), as `i64` and as `f64`, for `|x| < 2^51`:
/// adding 1.5·2^52 leaves the integer in the mantissa. Branch-free, and unlike `as i64` free
/// of saturation checks; exact IEEE arithmetic, so the same on every machine.
#[inline(always)]
fn round_to_integer(x: f64) -> (i64, f64) {
    const SHIFT: f64 = 6_755_399_441_055_744.0; // 1.5 · 2^52
    let y = x + SHIFT;
    (y.to_bits() as i64 - SHIFT.to_bits() as i64, y - SHIFT)
}

/// The smallest cell index `k` whose closed interval `[k−0.5, k+0.5]` reaches `lo`.
#[inline]
fn first_touching(lo: f64) -> i64 {
    let mut k = ceil_i64(lo - 0.5);
    // `lo − 0.5` may round; settle the boundary with exact comparisons against `lo`.
    if (k as f64) - 0.5 >= lo {
        k -= 1;
    } else if (k as f64) + 0.5 < lo {
        k += 1;
    }
    k
}

/// The largest cell index `k` whose closed interval `[k−0.5, k+0.5]` reaches `hi`.
#[inline]
fn last_touching(hi: f64) -> i64 {
    let mut k = floor_i64(hi + 0.5);
    if (k as f64) + 0.5 <= hi {
        k += 1;
    } else if (k as f64) - 0.5 > hi {
        k -= 1;
    }
    k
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

/// Calls `visit(major, lo, hi)` for every strip `major` of the major axis with the touched
/// minor-axis cells `lo..=hi`, in order along the major axis; stops early when `visit` returns
/// `false`. Returns whether the walk completed. Within one strip `hi − lo ≤ 2` (`|slope| ≤ 1`).
///
/// Coordinates are `(u, v)`: `u` the major axis (`|Δu| ≥ |Δv|`). Interior strip boundaries are
/// evaluated in floating point and, when the value lies within rounding distance of a cell
/// boundary, decided exactly with an adaptive-precision orientation predicate.
#[inline(always)]
fn walk(a: (f64, f64), b: (f64, f64), visit: impl FnMut(i64, i64, i64) -> bool) -> bool {
    let ((u0, v0), (u1, v1)) = if a.0 <= b.0 { (a, b) } else { (b, a) };
    // Monomorphised per direction so the hot loop has no direction tests.
    if v1 >= v0 {
        walk_directed::<true>((u0, v0), (u1, v1), visit)
    } else {
        walk_directed::<false>((u0, v0), (u1, v1), visit)
    }
}

/// [`walk`] for `u0 ≤ u1`, with `RISING` telling whether `v0 ≤ v1`.
#[inline(always)]
fn walk_directed<const RISING: bool>(
    (u0, v0): (f64, f64),
    (u1, v1): (f64, f64),
    mut visit: impl FnMut(i64, i64, i64) -> bool,
) -> bool {
    let du = u1 - u0;
    let slope = if du > 0.0 { (v1 - v0) / du } else { 0.0 };
    let tol = 1e-9 * (1.0 + v0.abs() + v1.abs());
    let k_first = first_touching(u0);
    let k_last = last_touching(u1);
    let range = |entry: Touch, exit: Touch| {
        if RISING {
            (entry.first, exit.last)
        } else {
            (exit.first, entry.last)
        }
    };
    // Below 0.5 − tol from the nearest integer n, `est` lies strictly inside cell n.
    let inside = 0.5 - tol;
    let mut entry = Touch::exact(v0);
    let mut ub = k_first as f64 + 0.5; // exact: integers + 0.5 far below 2^52
    for k in k_first..k_last {
        let est = v0 + (ub - u0) * slope;
        let (n, nf) = round_to_integer(est);
        let off = est - nf;
        let exit = if off.abs() < inside {
            Touch { first: n, last: n }
        } else {
            // Within rounding distance of the boundary m + 0.5: decide exactly.
            exact_boundary((u0, v0), (u1, v1), ub, if off > 0.0 { n } else { n - 1 })
        };
        let (lo, hi) = range(entry, exit);
        if !visit(k, lo, hi) {
            return false;
        }
        entry = exit;
        ub += 1.0;
    }
    let (lo, hi) = range(entry, Touch::exact(v1));
    visit(k_last, lo, hi)
}

/// The minor-axis cells the line `a→b` touches at `u = ub`, when its value there lies within
/// rounding distance of the cell boundary `m + 0.5`: decided with an exact orientation test.
#[cold]
#[inline(never)]
fn exact_boundary(a: (f64, f64), b: (f64, f64), ub: f64, m: i64) -> Touch {
    let h = m as f64 + 0.5;
    // orient > 0: (ub, h) lies left of a→b (a.u < b.u), i.e. above the line: v(ub) < h.
    let o = orient2d(
        Coord { x: a.0, y: a.1 },
        Coord { x: b.0, y: b.1 },
        Coord { x: ub, y: h },
    );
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
}

/// The strips of the closed segment `a→b`: `visit(major, lo, hi)` as [`walk`] calls it, with
/// `x_major` telling whether the major axis is `x` (strips are columns, `lo..=hi` rows) or `y`
/// (strips are rows, `lo..=hi` columns). Non-finite or huge coordinates visit nothing and
/// return `false`.
#[inline]
fn for_each_strip(a: &Point, b: &Point, visit: impl FnMut(bool, i64, i64, i64) -> bool) -> bool {
    let finite = [a.x, a.y, b.x, b.y]
        .iter()
        .all(|v| v.is_finite() && v.abs() < 1e12);
    if !finite {
        return false;
    }
    let mut visit = visit;
    if (b.x - a.x).abs() >= (b.y - a.y).abs() {
        walk((a.x, a.y), (b.x, b.y), |k, lo, hi| visit(true, k, lo, hi))
    } else {
        walk((a.y, a.x), (b.y, b.x), |k, lo, hi| visit(false, k, lo, hi))
    }
}

/// Calls `visit(row, col)` for every cell touched by the closed segment `a→b`, stopping when it
/// returns `false`; returns whether every call returned `true`.
fn for_each_touched(a: &Point, b: &Point, mut visit: impl FnMut(i64, i64) -> bool) -> bool {
    for_each_strip(a, b, |x_major, k, lo, hi| {
        (lo..=hi).all(|m| if x_major { visit(m, k) } else { visit(k, m) })
    })
}

/// Every cell `(row, col)` whose closed square the closed segment `a→b` touches (the
/// conservative supercover of docs/conventions.md "The validity rule"), ordered along the
/// segment's major axis. Cells may lie outside the map (negative or past the edge). Empty for
/// non-finite input.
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
        // The touched cells' bounding box is the endpoints' touched cells' box, and the
        // extreme rows and columns are touched by an endpoint itself: outside the map there
        // means a touched outside cell. Inside it, the walk needs no bounds tests.
        let (w, h) = (self.width() as i64, self.height() as i64);
        let (col_lo, col_hi) = (first_touching(a.x.min(b.x)), last_touching(a.x.max(b.x)));
        let (row_lo, row_hi) = (first_touching(a.y.min(b.y)), last_touching(a.y.max(b.y)));
        if col_lo < 0 || row_lo < 0 || col_hi >= w || row_hi >= h {
            return false;
        }
        let cells = self.cells();
        if (b.x - a.x).abs() >= (b.y - a.y).abs() {
            walk((a.x, a.y), (b.x, b.y), |col, lo, hi| {
                strip_is_free(cells, col, w, lo, hi)
            })
        } else {
            walk((a.y, a.x), (b.y, b.x), |row, lo, hi| {
                strip_is_free(cells, row * w, 1, lo, hi)
            })
        }
    }
}

/// Whether cells `base + m · stride` for `m` in `lo..=hi` are all free. Away from exact
/// lattice ties a strip holds one or two cells (`|slope| ≤ 1`), tested without a loop: this is
/// the planners' innermost check.
#[inline(always)]
fn strip_is_free(cells: &[bool], base: i64, stride: i64, lo: i64, hi: i64) -> bool {
    let at = |m: i64| cells[(base + m * stride) as usize];
    if hi - lo > 1 {
        return (lo..=hi).all(|m| !at(m));
    }
    !(at(lo) | at(hi))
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

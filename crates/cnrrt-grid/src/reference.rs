//! Slow, obviously-correct versions of the validity rule, for tests and for checking a path
//! produced by any planner (also someone else's): every cell of the segment's bounding box
//! is tested against the segment directly.
use crate::OccupancyGrid;
use cnrrt_core::Point;
use robust::{Coord, orient2d};

/// Whether the closed segment `a→b` touches the closed square of cell `(row, col)`:
/// separating-axis test with the exact orientation predicate (the square's axes, then the
/// segment's normal).
///
/// ```
/// use cnrrt_core::Point;
/// use cnrrt_grid::reference::segment_touches_cell;
/// let (a, b) = (Point::new(0.0, 0.0), Point::new(1.0, 1.0));
/// assert!(segment_touches_cell(&a, &b, 0, 1)); // through the lattice corner (0.5, 0.5)
/// assert!(!segment_touches_cell(&a, &b, 0, 2));
/// ```
pub fn segment_touches_cell(a: &Point, b: &Point, row: i64, col: i64) -> bool {
    let (lx, hx) = (col as f64 - 0.5, col as f64 + 0.5);
    let (ly, hy) = (row as f64 - 0.5, row as f64 + 0.5);
    if a.x.max(b.x) < lx || a.x.min(b.x) > hx || a.y.max(b.y) < ly || a.y.min(b.y) > hy {
        return false;
    }
    let side = |x: f64, y: f64| {
        let o = orient2d(
            Coord { x: a.x, y: a.y },
            Coord { x: b.x, y: b.y },
            Coord { x, y },
        );
        if o > 0.0 {
            1
        } else if o < 0.0 {
            -1
        } else {
            0
        }
    };
    let s = [side(lx, ly), side(lx, hy), side(hx, ly), side(hx, hy)];
    !(s.iter().all(|&v| v > 0) || s.iter().all(|&v| v < 0))
}

/// The point rule of docs/conventions.md ("The validity rule") by definition: inside the
/// map's half-open extent and in a free cell.
pub fn is_valid_point_brute_force(grid: &OccupancyGrid, p: &Point) -> bool {
    let (w, h) = (grid.width() as f64, grid.height() as f64);
    if !(p.x >= -0.5 && p.x < w - 0.5 && p.y >= -0.5 && p.y < h - 0.5) {
        return false;
    }
    // The cell whose half-open square [c−0.5, c+0.5) holds p.
    let c = (p.x + 0.5).floor() as usize;
    let r = (p.y + 0.5).floor() as usize;
    grid.get(r, c) == Some(false)
}

/// The segment rule of docs/conventions.md ("The validity rule") by definition: both ends
/// valid, and every cell whose closed square the closed segment touches is inside the map
/// and free.
///
/// ```
/// use cnrrt_core::{Point, Validity};
/// use cnrrt_grid::{reference::is_valid_segment_brute_force, OccupancyGrid};
/// let g = OccupancyGrid::from_ascii("...\n.#.\n...").unwrap();
/// let (a, b) = (Point::new(0.0, 0.0), Point::new(2.0, 0.0));
/// assert_eq!(is_valid_segment_brute_force(&g, &a, &b), g.is_valid_segment(&a, &b));
/// ```
pub fn is_valid_segment_brute_force(grid: &OccupancyGrid, a: &Point, b: &Point) -> bool {
    if !is_valid_point_brute_force(grid, a) || !is_valid_point_brute_force(grid, b) {
        return false;
    }
    let c0 = (a.x.min(b.x) - 1.0).floor() as i64;
    let c1 = (a.x.max(b.x) + 1.0).ceil() as i64;
    let r0 = (a.y.min(b.y) - 1.0).floor() as i64;
    let r1 = (a.y.max(b.y) + 1.0).ceil() as i64;
    for r in r0..=r1 {
        for c in c0..=c1 {
            if segment_touches_cell(a, b, r, c) && grid.is_occupied(r as isize, c as isize) {
                return false;
            }
        }
    }
    true
}

/// Every consecutive segment of `path` valid by [`is_valid_segment_brute_force`] (a single
/// point: valid by the point rule; empty: invalid).
pub fn is_valid_path_brute_force(grid: &OccupancyGrid, path: &[Point]) -> bool {
    match path {
        [] => false,
        [p] => is_valid_point_brute_force(grid, p),
        _ => path
            .windows(2)
            .all(|w| is_valid_segment_brute_force(grid, &w[0], &w[1])),
    }
}

//! The 3×3 convex-corner rule (paper §3.3, docs/conventions.md "Convex corners").
use cnrrt_core::Point;
use cnrrt_grid::OccupancyGrid;
use serde::{Deserialize, Serialize};

/// A grid cell, `(row, col)`, row 0 at the top.
///
/// ```
/// use cnrrt_corners::Cell;
/// let c = Cell { row: 3, col: 5 };
/// assert_eq!((c.point().x, c.point().y), (5.0, 3.0)); // x is the column (docs/conventions.md)
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub struct Cell {
    /// Row index (y).
    pub row: usize,
    /// Column index (x).
    pub col: usize,
}

impl Cell {
    /// The cell's centre in the coordinates of docs/conventions.md: `(x = col, y = row)`.
    pub fn point(&self) -> Point {
        Point::new(self.col as f64, self.row as f64)
    }
}

/// Whether cell `(row, col)` is a convex corner of `grid`: free, with exactly one occupied
/// cell among its 8 neighbours, cells outside the map counting as occupied. `false` for a cell
/// outside the map. The one-cell definition; [`convex_corners`] computes all of them at once.
///
/// ```
/// use cnrrt_corners::is_convex_corner;
/// use cnrrt_grid::OccupancyGrid;
/// let g = OccupancyGrid::from_ascii("......\n......\n..##..\n..##..\n......\n......").unwrap();
/// assert!(is_convex_corner(&g, 1, 1));  // diagonal to the block: sees one occupied cell
/// assert!(!is_convex_corner(&g, 1, 2)); // above the block: sees two
/// assert!(!is_convex_corner(&g, 0, 0)); // map corner: sees five outside cells
/// assert!(!is_convex_corner(&g, 2, 2)); // occupied
/// ```
pub fn is_convex_corner(grid: &OccupancyGrid, row: usize, col: usize) -> bool {
    if grid.get(row, col) != Some(false) {
        return false;
    }
    let (r, c) = (row as isize, col as isize);
    let mut occupied = 0;
    for dr in -1..=1 {
        for dc in -1..=1 {
            if (dr, dc) != (0, 0) && grid.is_occupied(r + dr, c + dc) {
                occupied += 1;
            }
        }
    }
    occupied == 1
}

/// Every convex corner of `grid` (which should be the inflated planning grid), in row-major
/// order.
///
/// ```
/// use cnrrt_corners::{convex_corners, Cell};
/// use cnrrt_grid::OccupancyGrid;
/// // An isolated 2×2 block: its four diagonal outside cells are the corners.
/// let g = OccupancyGrid::from_ascii("......\n......\n..##..\n..##..\n......\n......").unwrap();
/// let corners = convex_corners(&g);
/// assert_eq!(corners, vec![
///     Cell { row: 1, col: 1 }, Cell { row: 1, col: 4 },
///     Cell { row: 4, col: 1 }, Cell { row: 4, col: 4 },
/// ]);
/// ```
pub fn convex_corners(grid: &OccupancyGrid) -> Vec<Cell> {
    let mut out = Vec::new();
    convex_corners_into(grid, &mut out);
    out
}

/// [`convex_corners`] into a caller's buffer (cleared first), so repeated queries allocate
/// nothing once the buffer has grown.
///
/// One pass: each row's horizontal 3-sums of occupancy (outside = occupied) are computed once
/// and kept for the next two rows; a cell's neighbour count is the sum of the three rows'
/// 3-sums minus its own occupancy.
///
/// ```
/// use cnrrt_corners::convex_corners_into;
/// use cnrrt_grid::OccupancyGrid;
/// let mut buf = Vec::new();
/// convex_corners_into(&OccupancyGrid::new(4, 4).unwrap(), &mut buf);
/// assert!(buf.is_empty()); // an empty map's border cells see 3 or 5 outside cells
/// ```
pub fn convex_corners_into(grid: &OccupancyGrid, out: &mut Vec<Cell>) {
    out.clear();
    let (w, h) = (grid.width(), grid.height());
    let cells = grid.cells();
    // sums[k][c]: occupied cells among columns c−1..=c+1 of a row, for three rolling rows.
    let outside = vec![3u8; w];
    let mut above = outside.clone();
    let mut here = vec![0u8; w];
    let mut below = vec![0u8; w];
    row_sums(&cells[..w], &mut here);
    for r in 0..h {
        if r + 1 < h {
            row_sums(&cells[(r + 1) * w..(r + 2) * w], &mut below);
        } else {
            below.copy_from_slice(&outside);
        }
        let row = &cells[r * w..(r + 1) * w];
        for (c, (((&occ, &a), &m), &b)) in row.iter().zip(&above).zip(&here).zip(&below).enumerate()
        {
            // A free cell contributes 0 to its own row sum, so a + m + b counts its neighbours.
            if !occ && a + m + b == 1 {
                out.push(Cell { row: r, col: c });
            }
        }
        std::mem::swap(&mut above, &mut here);
        std::mem::swap(&mut here, &mut below);
    }
}

/// `sums[c]` = occupied cells among `row[c−1..=c+1]`, outside the row counting as occupied.
fn row_sums(row: &[bool], sums: &mut [u8]) {
    let w = row.len();
    let at = |c: usize| u8::from(row[c]);
    if w == 1 {
        sums[0] = 2 + at(0);
        return;
    }
    sums[0] = 1 + at(0) + at(1);
    for (s, win) in sums[1..w - 1].iter_mut().zip(row.windows(3)) {
        *s = u8::from(win[0]) + u8::from(win[1]) + u8::from(win[2]);
    }
    sums[w - 1] = at(w - 2) + at(w - 1) + 1;
}

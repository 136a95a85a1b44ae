//! Octile distance fields: shortest 8-connected walks through free cells.
use crate::{OccupancyGrid, UNREACHED};

/// The cost of a straight (edge-to-edge) step in [`grid_octile_field`].
pub const OCTILE_STRAIGHT: u32 = 70;

/// The cost of a diagonal (corner-to-corner) step in [`grid_octile_field`]: 99 / 70 is √2
/// within 0.01 %, in integers, so every platform finds the same field.
pub const OCTILE_DIAGONAL: u32 = 99;

/// The least cost of an 8-connected walk through free cells from cell `from` (`(row, col)`)
/// to every cell, row-major, a straight step costing [`OCTILE_STRAIGHT`] and a diagonal one
/// [`OCTILE_DIAGONAL`]; [`UNREACHED`] for the cells no such walk reaches (occupied ones
/// included).
///
/// A diagonal step needs both cells it passes between to be free, as a segment through the
/// shared corner touches all four (the supercover rule, docs/conventions.md). The walk is
/// then a far closer stand-in for a Euclidean path than [`grid_step_field`](crate::grid_step_field)'s
/// 4-connected one: on an axis-aligned street grid every staircase between two crossings
/// ties at the same 4-connected length, while the octile one prefers the diagonal band.
/// As there, `from` is the walk's first cell even when it is occupied, and outside the map
/// nothing is reached. Dial's bucket queue over the integer costs: linear time in the cells
/// and the largest cost. Costs are summed in 64 bits; one that 32 bits cannot hold (only on a
/// map of tens of millions of cells whose cheapest walk runs through most of them, such as a
/// single row) is returned as `UNREACHED − 1`.
///
/// ```
/// use cnrrt_grid::{OccupancyGrid, UNREACHED, grid_octile_field, OCTILE_DIAGONAL, OCTILE_STRAIGHT};
/// let g = OccupancyGrid::from_ascii("...\n.#.\n...").unwrap();
/// let cost = grid_octile_field(&g, (0, 0));
/// assert_eq!(cost[1], OCTILE_STRAIGHT);
/// assert_eq!(cost[4], UNREACHED); // occupied
/// // Round the obstacle: two straight steps, then diagonals are blocked by it.
/// assert_eq!(cost[8], 4 * OCTILE_STRAIGHT);
/// let open = OccupancyGrid::from_ascii("...\n...\n...").unwrap();
/// assert_eq!(grid_octile_field(&open, (0, 0))[8], 2 * OCTILE_DIAGONAL);
/// ```
pub fn grid_octile_field(grid: &OccupancyGrid, from: (usize, usize)) -> Vec<u32> {
    let (w, h) = (grid.width(), grid.height());
    if from.0 >= h || from.1 >= w {
        return vec![UNREACHED; w * h];
    }
    // A copy one cell larger on every side whose border is occupied, so a neighbour needs
    // no bounds check.
    let pw = w + 2;
    let mut free = vec![false; pw * (h + 2)];
    for (r, row) in grid.cells().chunks_exact(w).enumerate() {
        let out = &mut free[(r + 1) * pw + 1..(r + 1) * pw + 1 + w];
        for (o, &occupied) in out.iter_mut().zip(row) {
            *o = !occupied;
        }
    }
    let start = (from.0 + 1) * pw + from.1 + 1;
    let mut cost = vec![u64::MAX; free.len()];
    cost[start] = 0;
    // Every step costs less than the number of buckets, so bucket `d % BUCKETS` holds only
    // cells at cost `d` while it is read (stale entries, improved later, are skipped).
    const BUCKETS: usize = OCTILE_DIAGONAL as usize + 1;
    let mut buckets: Vec<Vec<u32>> = vec![Vec::new(); BUCKETS];
    buckets[0].push(start as u32);
    let mut pending = 1usize;
    let mut d = 0u64;
    let straight = [1, pw as isize, -1, -(pw as isize)];
    while pending > 0 {
        let slot = (d % BUCKETS as u64) as usize;
        let cells = std::mem::take(&mut buckets[slot]);
        pending -= cells.len();
        for &i in &cells {
            let i = i as usize;
            if cost[i] != d {
                continue;
            }
            let mut relax = |j: usize, step: u32, buckets: &mut Vec<Vec<u32>>| {
                let c = d + u64::from(step);
                if c < cost[j] {
                    cost[j] = c;
                    buckets[(c % BUCKETS as u64) as usize].push(j as u32);
                    pending += 1;
                }
            };
            for &o in &straight {
                let j = i.wrapping_add_signed(o);
                if free[j] {
                    relax(j, OCTILE_STRAIGHT, &mut buckets);
                }
            }
            for (a, b) in [(0, 1), (1, 2), (2, 3), (3, 0)] {
                let (oa, ob) = (straight[a], straight[b]);
                let (ja, jb) = (i.wrapping_add_signed(oa), i.wrapping_add_signed(ob));
                let j = ja.wrapping_add_signed(ob);
                if free[j] && free[ja] && free[jb] {
                    relax(j, OCTILE_DIAGONAL, &mut buckets);
                }
            }
        }
        let mut cells = cells;
        cells.clear();
        if buckets[slot].is_empty() {
            buckets[slot] = cells; // keep the allocation
        }
        d += 1;
    }
    let mut field = Vec::with_capacity(w * h);
    for r in 0..h {
        field.extend(
            cost[(r + 1) * pw + 1..(r + 1) * pw + 1 + w]
                .iter()
                .map(|&c| match c {
                    u64::MAX => UNREACHED,
                    c => u32::try_from(c).unwrap_or(UNREACHED - 1).min(UNREACHED - 1),
                }),
        );
    }
    field
}

//! LTA*'s per-query heuristic: a grid distance from the goal, scaled down to a lower bound
//! of any valid path's length, from one linear fill of the grid.
use crate::nodes::distance;
use cnrrt_core::Point;
use cnrrt_grid::OccupancyGrid;

/// Reusable buffers of the grid fill: a query allocates nothing once its thread has run one
/// of the same size (fresh large allocations cost page faults on every query).
#[derive(Default)]
struct FillScratch {
    dist: Vec<u32>,
    buckets: [Vec<u32>; 8],
}

thread_local! {
    static FILL_SCRATCH: std::cell::RefCell<FillScratch> = std::cell::RefCell::default();
}

/// The heuristic of every point in `points` ([`heuristic`]), from one grid fill: the grid
/// distance from the goal's cell, in fifths of a cell, over 8-connected moves between free
/// cells, 5 along an axis and 7 on a diagonal, diagonals allowed whenever the target is free
/// (a relaxation of the validity rule, docs/conventions.md). Dial's bucket queue, linear in
/// the cells it settles.
///
/// The fill stops once `stop_at`'s cell is settled, at distance `F`: every cell not settled
/// then is at least `F` away and reads as `F` (a valid lower bound, still consistent — see
/// [`heuristic`]). `None` when `stop_at` cannot reach the goal.
pub(crate) fn grid_heuristics(
    grid: &OccupancyGrid,
    points: &[Point],
    goal: &Point,
    stop_at: &Point,
) -> Option<Vec<f64>> {
    FILL_SCRATCH.with(|scratch| {
        let mut scratch = scratch.borrow_mut();
        let FillScratch { dist, buckets } = &mut *scratch;
        let f = grid_fill(grid, goal, stop_at, dist, buckets)?;
        let pw = grid.width() + 2;
        Some(
            points
                .iter()
                .map(|p| {
                    let d = grid
                        .cell_of(p)
                        .map_or(0, |(r, c)| dist[(r + 1) * pw + c + 1].min(f));
                    heuristic(p, goal, d)
                })
                .collect(),
        )
    })
}

/// The fill behind [`grid_heuristics`] into `dist` (the grid with a one-cell border, row
/// pitch `width + 2`); returns `F`, the distance at which `stop_at` settled.
fn grid_fill(
    grid: &OccupancyGrid,
    goal: &Point,
    stop_at: &Point,
    dist: &mut Vec<u32>,
    buckets: &mut [Vec<u32>; 8],
) -> Option<u32> {
    let (w, h) = (grid.width(), grid.height());
    let (pw, ph) = (w + 2, h + 2);
    // Occupied cells and a one-cell border get distance 0, which no relaxation can lower:
    // one load and one comparison per neighbour, and no bounds tests beyond the slice's.
    let padded = |p: &Point| grid.cell_of(p).map(|(r, c)| (r + 1) * pw + c + 1);
    let (goal_i, stop_i) = (padded(goal)?, padded(stop_at)?);
    dist.clear();
    dist.resize(pw * ph, 0);
    for (r, row) in grid.cells().chunks_exact(w).enumerate() {
        for (d, &occ) in dist[(r + 1) * pw + 1..(r + 1) * pw + 1 + w]
            .iter_mut()
            .zip(row)
        {
            *d = if occ { 0 } else { u32::MAX };
        }
    }
    let steps: [(isize, u32); 8] = [
        (-(pw as isize), 5),
        (pw as isize, 5),
        (-1, 5),
        (1, 5),
        (-(pw as isize) - 1, 7),
        (-(pw as isize) + 1, 7),
        (pw as isize - 1, 7),
        (pw as isize + 1, 7),
    ];
    for b in buckets.iter_mut() {
        b.clear();
    }
    dist[goal_i] = 0;
    buckets[0].push(goal_i as u32);
    let mut pending = 1usize;
    let mut d = 0u32;
    while pending > 0 {
        let slot = (d % 8) as usize;
        // Relaxations from distance d land in slots d + 5 and d + 7, never in d's own: the
        // bucket can be taken whole and handed back empty (keeping its allocation).
        let mut current = std::mem::take(&mut buckets[slot]);
        pending -= current.len();
        for &i in &current {
            let i = i as usize;
            if dist[i] != d {
                continue; // stale
            }
            if i == stop_i {
                current.clear();
                buckets[slot] = current;
                return Some(d);
            }
            for (off, cost) in steps {
                let j = (i as isize + off) as usize;
                let nd = d + cost;
                if nd < dist[j] {
                    dist[j] = nd;
                    buckets[(nd % 8) as usize].push(j as u32);
                    pending += 1;
                }
            }
        }
        current.clear();
        buckets[slot] = current;
        d += 1;
    }
    None
}

/// An admissible, consistent estimate of the corner-path distance from `p` to the goal:
/// the larger of the straight line and the grid distance scaled down to a lower bound.
///
/// Why the grid distance bounds any valid path from below: along a valid segment, the cells
/// holding its points at each major-axis cell centre are touched (so free) and form an
/// 8-connected chain whose cost, `5·|Δmajor| + 2·|Δminor|`, is at most `5 · 1.0771` times the
/// segment's length (the worst ratio `(1 + 0.4 r)/√(1 + r²)`, at `r = 0.4`). Chains of
/// consecutive segments join at cell centres; endpoints off a cell centre cost at most
/// `√2 / 2` each, hence the `√2` subtracted. Capping every distance at the same `F` keeps
/// `h(u) ≤ |uw| + h(w)` on every edge, so A* stays exact.
fn heuristic(p: &Point, goal: &Point, grid_distance: u32) -> f64 {
    let straight = distance(p, goal);
    straight.max(f64::from(grid_distance) / (5.0 * 1.0771) - std::f64::consts::SQRT_2)
}

//! LTA* (Zafar et al., *Autonomous Robots* 2021) on one query: two lazy A* passes over the
//! corners, with the per-query grid heuristic of [`crate::heuristic`].
use crate::grid_path::fallback;
use crate::heuristic::grid_heuristics;
use crate::nodes::{GOAL, Nodes, START, distance, nodes};
use crate::path::{NO_PARENT, trace};
use crate::queue::Entry;
use crate::reject::{certainly_blocked, is_integral, segment_enters_square};
use crate::solution::{LtaSolution, complete, taut};
use crate::turn::turn_is_supported;
use cnrrt_core::{ConfigError, Point, Problem, Validity};
use cnrrt_corners::{Cell, convex_corners};
use cnrrt_grid::OccupancyGrid;
use std::collections::BinaryHeap;
use std::time::Instant;

/// LTA* on `grid` (the inflated planning grid): corners extracted here (their time is part
/// of the result's `elapsed`), then [`lta_star_with_corners`]. For several queries on one
/// map, [`crate::PreparedLta`] prepares the map once and answers each query faster.
///
/// An unreachable goal returns a [`cnrrt_core::Solution`] without a path after the search
/// has run out of nodes; a start or goal that is not valid is an error.
///
/// ```
/// use cnrrt_core::{Point, Problem};
/// use cnrrt_grid::OccupancyGrid;
/// let grid = OccupancyGrid::from_fn(20, 20, |r, c| c == 10 && r < 15).unwrap();
/// let p = Problem::new(Point::new(5.0, 5.0), Point::new(15.0, 5.0), grid.bounds()).unwrap();
/// let s = cnrrt_lta::lta_star(&grid, &p).unwrap();
/// assert_eq!(s.waypoints(), &[Point::new(9.0, 15.0), Point::new(11.0, 15.0)]);
/// ```
pub fn lta_star(grid: &OccupancyGrid, problem: &Problem) -> Result<LtaSolution, ConfigError> {
    let started = Instant::now();
    let corners = convex_corners(grid);
    let mut s = lta_star_with_corners(grid, &corners, problem)?;
    s.solution.elapsed = started.elapsed();
    Ok(s)
}

/// LTA* with precomputed corners (`convex_corners` of the same grid).
///
/// Both passes below are A* searches that check an edge's segment only when they pop it
/// (lazily) and try the goal from every expanded node; their heuristic is the larger of the
/// straight-line distance and a grid distance from the goal scaled down to a lower bound
/// (one linear fill of the grid, which also settles an unreachable goal at once):
///
/// 1. *Tangent pass* (fast, not exact on its own): weighted (`f = g + 1.25h`) and expanding a
///    node `c` reached from `u` only toward corners `w` where the turn `u → c → w` wraps
///    around `c`'s own obstacle cell — the local-tangent rule. It first looks only for paths
///    shorter than `h(start) + 8`, then `1.15·h(start) + 8`, then any: a budget lets an
///    expansion skip every block of corners that cannot hold a successor within it. Its path
///    gives a bound `U`.
/// 2. *Exact pass*: plain A* over every corner, pushing only entries with `f < U`. The first
///    valid pop is optimal (the heuristic is consistent); if nothing beats `U`, the tangent
///    pass's path is optimal.
///
/// The tangent rule alone misses optimal paths that bend at a corner whose turn is held by
/// a *different* nearby obstacle (the 3×3 rule sees only one neighbour): the exact pass is
/// what makes the answer equal to the full visibility graph's on every problem.
///
/// ```
/// use cnrrt_core::{Point, Problem};
/// use cnrrt_corners::convex_corners;
/// use cnrrt_grid::OccupancyGrid;
/// let grid = OccupancyGrid::from_fn(20, 20, |r, c| c == 10 && r < 15).unwrap();
/// let corners = convex_corners(&grid);
/// let p = Problem::new(Point::new(5.0, 5.0), Point::new(15.0, 5.0), grid.bounds()).unwrap();
/// let s = cnrrt_lta::lta_star_with_corners(&grid, &corners, &p).unwrap();
/// assert_eq!(s.corners, corners.len());
/// ```
pub fn lta_star_with_corners(
    grid: &OccupancyGrid,
    corners: &[Cell],
    problem: &Problem,
) -> Result<LtaSolution, ConfigError> {
    let started = Instant::now();
    let Nodes { points, obstacle } = nodes(grid, corners, problem)?;
    let n = points.len();
    let goal = problem.goal;
    let answer = |solution| LtaSolution {
        solution,
        corners: n - 2,
        grid_fallback: false,
    };
    if problem.start == goal {
        return Ok(answer(complete(vec![problem.start, goal], 0, started)));
    }
    // The grid-distance heuristic: a linear fill from the goal that stops at the start, and
    // settles an unreachable goal at once.
    let Some(h) = grid_heuristics(grid, &points, &goal, &problem.start) else {
        return Ok(answer(complete(Vec::new(), 0, started)));
    };
    let buckets = Buckets::new(&points, &h, grid.width(), grid.height());
    let search = Search {
        grid,
        points: &points,
        obstacle: &obstacle,
        h: &h,
        buckets: &buckets,
    };
    let mut expanded = 0;
    // The tangent pass looks only for paths within a small multiple of the lower bound at
    // the start (an infinite budget would scan every corner at every expansion), widening
    // the budget when no path is that short.
    let tangent = TANGENT_BUDGETS
        .iter()
        .map(|k| k * h[START as usize] + 8.0)
        .chain([f64::INFINITY])
        .find_map(|budget| search.run(TANGENT_WEIGHT, true, budget, &mut expanded));
    let bound = tangent.as_ref().map_or(f64::INFINITY, |(len, _)| *len);
    let exact = search.run(1.0, false, bound, &mut expanded);
    Ok(match exact.or(tangent) {
        Some((_, parent)) => {
            let path: Vec<Point> = trace(GOAL, n, |v| parent[v as usize])
                .into_iter()
                .map(|v| points[v as usize])
                .collect();
            answer(taut(grid, &path, expanded, started))
        }
        // No corner path, though the fill reached the start: a passage without corners, or
        // (the fill relaxes diagonals) no path at all. The grid search decides.
        None => fallback(grid, &problem.start, &goal, expanded, n - 2, started),
    })
}

/// The tangent pass's heuristic weight: greedier passes end sooner but with a looser bound
/// for the exact pass; 1.25 gave the least total time on the fixture problems (1.0 to 10
/// tried, docs/results/README.md).
const TANGENT_WEIGHT: f64 = 1.25;

/// The tangent pass's budgets before an unlimited one, as multiples of the start's
/// heuristic (plus 8 cells).
const TANGENT_BUDGETS: [f64; 2] = [1.0, 1.15];

/// The data both LTA* passes share.
struct Search<'a> {
    grid: &'a OccupancyGrid,
    points: &'a [Point],
    obstacle: &'a [(f64, f64)],
    h: &'a [f64],
    buckets: &'a Buckets,
}

/// Corners filed by square blocks of the map, so an expansion can skip whole blocks that
/// cannot hold a successor inside the current bound.
struct Buckets {
    /// `(x_min, y_min, x_max, y_max)` of each block's cell centres, the smallest heuristic of
    /// its corners, and its corner ids.
    blocks: Vec<([f64; 4], f64, Vec<u32>)>,
}

/// Cells per block side.
const BLOCK: usize = 16;

impl Buckets {
    fn new(points: &[Point], h: &[f64], width: usize, height: usize) -> Self {
        let (bw, bh) = (width.div_ceil(BLOCK), height.div_ceil(BLOCK));
        let mut blocks: Vec<([f64; 4], f64, Vec<u32>)> = (0..bw * bh)
            .map(|i| {
                let (bx, by) = ((i % bw) * BLOCK, (i / bw) * BLOCK);
                let b = [
                    bx as f64,
                    by as f64,
                    (bx + BLOCK - 1) as f64,
                    (by + BLOCK - 1) as f64,
                ];
                (b, f64::INFINITY, Vec::new())
            })
            .collect();
        for (id, p) in points.iter().enumerate().skip(2) {
            let (bx, by) = (
                (p.x.max(0.0) as usize / BLOCK).min(bw - 1),
                (p.y.max(0.0) as usize / BLOCK).min(bh - 1),
            );
            let block = &mut blocks[by * bw + bx];
            block.1 = block.1.min(h[id]);
            block.2.push(id as u32);
        }
        blocks.retain(|(_, _, ids)| !ids.is_empty());
        Self { blocks }
    }
}

/// Distance from `p` to the axis-aligned box `b`.
fn box_distance(p: &Point, b: &[f64; 4]) -> f64 {
    let dx = (b[0] - p.x).max(p.x - b[2]).max(0.0);
    let dy = (b[1] - p.y).max(p.y - b[3]).max(0.0);
    (dx * dx + dy * dy).sqrt()
}

impl Search<'_> {
    /// One lazy A* pass: `f = g + weight·h`, successors restricted to supported turns when
    /// `tangent`, entries with `g + h ≥ bound` never pushed. Returns the goal's cost and the
    /// parent links when the goal is reached.
    fn run(
        &self,
        weight: f64,
        tangent: bool,
        bound: f64,
        expanded: &mut usize,
    ) -> Option<(f64, Vec<u32>)> {
        let (points, h) = (self.points, self.h);
        let n = points.len();
        let goal = points[GOAL as usize];
        let mut closed = vec![false; n];
        let mut parent = vec![NO_PARENT; n];
        let mut open = BinaryHeap::new();
        open.push(Entry {
            f: weight * h[0],
            g: 0.0,
            node: START,
            parent: NO_PARENT,
        });
        // The incumbent: the best path found so far, through a closed node that sees the goal.
        let mut best = bound;
        let mut best_parent = NO_PARENT;
        while let Some(e) = open.pop() {
            // Plain A*: nothing left can beat the incumbent. Weighted: any incumbent will do.
            if best_parent != NO_PARENT && (weight > 1.0 || e.f >= best) {
                break;
            }
            let v = e.node as usize;
            if closed[v] {
                continue;
            }
            if e.parent != NO_PARENT
                && !self
                    .grid
                    .is_valid_segment(&points[e.parent as usize], &points[v])
            {
                continue;
            }
            closed[v] = true;
            parent[v] = e.parent;
            *expanded += 1;
            let c = points[v];
            // The goal, eagerly: one check, and a tighter bound for everything after.
            let to_goal = e.g + distance(&c, &goal);
            if to_goal < best && self.grid.is_valid_segment(&c, &goal) {
                best = to_goal;
                best_parent = e.node;
            }
            let integral = is_integral(&c);
            let incoming = (tangent && e.parent != NO_PARENT).then(|| {
                let u = points[e.parent as usize];
                (c.x - u.x, c.y - u.y)
            });
            let budget = best - e.g;
            // A successor w needs |cw| + h(w) < budget; a block whose distance to c plus its
            // smallest h already passes the budget holds none.
            let blocks = self
                .buckets
                .blocks
                .iter()
                .filter(|(b, min_h, _)| box_distance(&c, b) + min_h < budget);
            for &w in blocks.flat_map(|(_, _, ids)| ids) {
                let wi = w as usize;
                if closed[wi] || wi == v {
                    continue;
                }
                let q = points[wi];
                let b = (q.x - c.x, q.y - c.y);
                let (d2, room) = (b.0 * b.0 + b.1 * b.1, budget - h[wi]);
                // d + h(w) < budget without the square root, for the many that fail it.
                if room <= 0.0 || d2 >= room * room {
                    continue;
                }
                let d = d2.sqrt();
                // Segments through either end's own obstacle cell are invalid: drop them
                // before they cost a heap entry and a check.
                if v >= 2 && segment_enters_square(b, self.obstacle[v]) {
                    continue;
                }
                if segment_enters_square((-b.0, -b.1), self.obstacle[wi]) {
                    continue;
                }
                if let Some(a) = incoming
                    && !turn_is_supported(a, b, self.obstacle[v])
                {
                    continue;
                }
                if certainly_blocked(self.grid, &c, b, d, integral) {
                    continue;
                }
                let g = e.g + d;
                open.push(Entry {
                    f: g + weight * h[wi],
                    g,
                    node: w,
                    parent: e.node,
                });
            }
        }
        if best_parent == NO_PARENT {
            return None;
        }
        parent[GOAL as usize] = best_parent;
        Some((best, parent))
    }
}

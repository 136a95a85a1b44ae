//! The visibility graph over convex corners, and LTA*.
use cnrrt_core::{ConfigError, Point, Problem, Solution, StopReason, Validity, shortcut_path};
use cnrrt_corners::{Cell, convex_corners};
use cnrrt_grid::OccupancyGrid;
use std::cmp::Ordering;
use std::collections::BinaryHeap;
use std::time::Instant;

/// A search result: the common [`Solution`] (iterations = nodes expanded) and the optimal
/// path's intermediate waypoints.
#[derive(Clone, Debug, PartialEq)]
pub struct LtaSolution {
    /// Path, length, smoothness, nodes expanded, time.
    pub solution: Solution,
    /// Corners in the graph (start and goal excluded).
    pub corners: usize,
    /// Whether the path came from the grid fallback: the corners did not connect start and
    /// goal (a passage one or two cells wide has no convex corner), so the path follows the
    /// shortest 8-connected grid path under the validity rule (docs/conventions.md), made
    /// taut. Its waypoints are cell centres, not all of them corners, and it is not the
    /// corner-path optimum (there is none). `false` whenever the corners suffice.
    pub grid_fallback: bool,
}

impl LtaSolution {
    /// The optimal path's intermediate waypoints, start and goal excluded (empty when the
    /// path is a straight segment or there is no path): the training labels of the
    /// waypoint-region model.
    ///
    /// ```
    /// use cnrrt_core::{Point, Problem};
    /// use cnrrt_grid::OccupancyGrid;
    /// let g = OccupancyGrid::from_fn(20, 20, |r, c| (5..15).contains(&r) && (8..12).contains(&c)).unwrap();
    /// let p = Problem::new(Point::new(10.0, 1.0), Point::new(10.0, 18.0), g.bounds()).unwrap();
    /// let s = cnrrt_lta::lta_star(&g, &p).unwrap();
    /// assert_eq!(s.waypoints().len(), 2); // around one side of the block
    /// ```
    pub fn waypoints(&self) -> &[Point] {
        let p = &self.solution.path;
        if p.len() <= 2 {
            &[]
        } else {
            &p[1..p.len() - 1]
        }
    }
}

/// Start and goal checked on `grid`; the corners other than start and goal as graph nodes.
struct Nodes {
    /// 0 = start, 1 = goal, then corners.
    points: Vec<Point>,
    /// For corners: the offset `(dx, dy)` of their one occupied neighbour.
    obstacle: Vec<(f64, f64)>,
}

const START: u32 = 0;
const GOAL: u32 = 1;

fn nodes(grid: &OccupancyGrid, corners: &[Cell], problem: &Problem) -> Result<Nodes, ConfigError> {
    problem.check_valid(grid)?;
    let mut points = vec![problem.start, problem.goal];
    let mut obstacle = vec![(0.0, 0.0), (0.0, 0.0)];
    for c in corners {
        let p = c.point();
        if p == problem.start || p == problem.goal {
            continue;
        }
        let Some(offset) = occupied_neighbour(grid, *c) else {
            continue; // not a corner of this grid: ignore rather than trust it
        };
        points.push(p);
        obstacle.push(offset);
    }
    Ok(Nodes { points, obstacle })
}

fn occupied_neighbour(grid: &OccupancyGrid, c: Cell) -> Option<(f64, f64)> {
    let mut found = None;
    for dr in -1isize..=1 {
        for dc in -1isize..=1 {
            if (dr, dc) != (0, 0) && grid.is_occupied(c.row as isize + dr, c.col as isize + dc) {
                if found.is_some() {
                    return None;
                }
                found = Some((dc as f64, dr as f64));
            }
        }
    }
    found
}

fn cross(a: (f64, f64), b: (f64, f64)) -> f64 {
    a.0 * b.1 - a.1 * b.0
}

/// Slack in the turn test, in favour of keeping a successor: pruning too little only costs
/// time, pruning too much would cost optimality.
const SLACK: f64 = 1e-9;

/// Whether a path arriving at a corner with direction `a` and leaving with direction `b`
/// wraps around the corner's obstacle cell (centred at offset `m`, closed unit square): the
/// square meets the wedge of the turn, between `−a` and `b`. A straight continuation is
/// allowed (the corner is then superfluous, and removed from the final path).
fn turn_is_supported(a: (f64, f64), b: (f64, f64), m: (f64, f64)) -> bool {
    let turn = cross(a, b);
    let scale = (a.0.abs() + a.1.abs()) * (b.0.abs() + b.1.abs());
    if turn.abs() <= SLACK * scale {
        return true;
    }
    let s = turn.signum();
    let in_wedge = |v: (f64, f64)| {
        s * cross(a, v) >= -SLACK * (a.0.abs() + a.1.abs())
            && s * cross(b, v) >= -SLACK * (b.0.abs() + b.1.abs())
    };
    let corners = [
        (m.0 - 0.5, m.1 - 0.5),
        (m.0 - 0.5, m.1 + 0.5),
        (m.0 + 0.5, m.1 - 0.5),
        (m.0 + 0.5, m.1 + 0.5),
    ];
    if corners.iter().any(|&v| in_wedge(v)) {
        return true;
    }
    // No square corner in the wedge: they meet only if a wedge ray crosses the square.
    ray_meets_square(b, m) || ray_meets_square((-a.0, -a.1), m)
}

/// Whether the segment `t·d`, `0 ≤ t ≤ 1`, passes through the interior of the unit square
/// centred at `m` (shrunk by a hair: a segment that only grazes the boundary is left to the
/// exact check, so this never rejects a valid edge).
fn segment_enters_square(d: (f64, f64), m: (f64, f64)) -> bool {
    let eps = 1e-7;
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    for (di, mi) in [(d.0, m.0), (d.1, m.1)] {
        let (a, b) = (mi - 0.5 + eps, mi + 0.5 - eps);
        if di == 0.0 {
            if !(a < 0.0 && 0.0 < b) {
                return false;
            }
        } else {
            let (t0, t1) = ((a / di).min(b / di), (a / di).max(b / di));
            lo = lo.max(t0);
            hi = hi.min(t1);
        }
    }
    lo < hi
}

/// Whether the ray `t·d`, `t ≥ 0`, meets the closed unit square centred at `m` (slab test).
fn ray_meets_square(d: (f64, f64), m: (f64, f64)) -> bool {
    let (mut lo, mut hi) = (0.0f64, f64::INFINITY);
    for (di, mi) in [(d.0, m.0), (d.1, m.1)] {
        let (a, b) = (mi - 0.5 - SLACK, mi + 0.5 + SLACK);
        if di == 0.0 {
            if !(a..=b).contains(&0.0) {
                return false;
            }
        } else {
            let (t0, t1) = ((a / di).min(b / di), (a / di).max(b / di));
            lo = lo.max(t0);
            hi = hi.min(t1);
        }
    }
    lo <= hi
}

/// An open-list entry: `f = g + h`, smallest first; ties to the larger `g`, then to lower
/// node and parent ids, so the search order is the same on every machine.
#[derive(Clone, Copy, PartialEq)]
struct Entry {
    f: f64,
    g: f64,
    node: u32,
    parent: u32,
}

impl Eq for Entry {}

impl Ord for Entry {
    fn cmp(&self, o: &Self) -> Ordering {
        o.f.total_cmp(&self.f)
            .then(self.g.total_cmp(&o.g))
            .then(o.node.cmp(&self.node))
            .then(o.parent.cmp(&self.parent))
    }
}

impl PartialOrd for Entry {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

/// The path from the start to the goal by `parent` links.
fn path_of(points: &[Point], parent: &[u32]) -> Vec<Point> {
    let mut path = Vec::new();
    let mut n = GOAL;
    while n != u32::MAX {
        path.push(points[n as usize]);
        n = parent[n as usize];
    }
    path.reverse();
    path
}

/// The path from the start to `node` by `parent` links, made taut (collinear waypoints
/// removed: they add no length).
fn finish(
    grid: &OccupancyGrid,
    points: &[Point],
    parent: &[u32],
    expanded: usize,
    started: Instant,
) -> Solution {
    let taut = shortcut_path(&path_of(points, parent), grid);
    let mut s = Solution::from_path(taut, expanded, started.elapsed());
    s.stop_reason = StopReason::SearchComplete;
    s
}

/// LTA* on `grid` (the inflated planning grid): corners extracted here (their time is part
/// of the result's `elapsed`), then [`lta_star_with_corners`].
///
/// An unreachable goal returns a [`Solution`] without a path after the search has run out of
/// nodes; a start or goal that is not valid is an error.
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
pub fn lta_star_with_corners(
    grid: &OccupancyGrid,
    corners: &[Cell],
    problem: &Problem,
) -> Result<LtaSolution, ConfigError> {
    let started = Instant::now();
    let Nodes { points, obstacle } = nodes(grid, corners, problem)?;
    let n = points.len();
    let goal = problem.goal;
    if problem.start == goal {
        let mut s = Solution::from_path(vec![problem.start, goal], 0, started.elapsed());
        s.stop_reason = StopReason::SearchComplete;
        return Ok(LtaSolution {
            solution: s,
            corners: n - 2,
            grid_fallback: false,
        });
    }
    // The grid-distance heuristic: a linear fill from the goal that stops at the start, and
    // settles an unreachable goal at once.
    let Some(h) = grid_heuristics(grid, &points, &goal, &problem.start) else {
        let mut s = Solution::no_path(0, started.elapsed());
        s.stop_reason = StopReason::SearchComplete;
        return Ok(LtaSolution {
            solution: s,
            corners: n - 2,
            grid_fallback: false,
        });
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
    let mut grid_fallback = false;
    let solution = match exact.or(tangent) {
        Some((_, parent)) => finish(grid, &points, &parent, expanded, started),
        // No corner path, though the fill reached the start: a passage without corners, or
        // (the fill relaxes diagonals) no path at all. The grid search decides.
        None => match grid_path(grid, &problem.start, &goal, &mut expanded) {
            Some(path) => {
                grid_fallback = true;
                let mut s =
                    Solution::from_path(shortcut_path(&path, grid), expanded, started.elapsed());
                s.stop_reason = StopReason::SearchComplete;
                s
            }
            None => {
                let mut s = Solution::no_path(expanded, started.elapsed());
                s.stop_reason = StopReason::SearchComplete;
                s
            }
        },
    };
    Ok(LtaSolution {
        solution,
        corners: n - 2,
        grid_fallback,
    })
}

/// The shortest path from `start` to `goal` through cell centres, moving between
/// 8-neighbours along segments valid under the validity rule (docs/conventions.md): an axis
/// move needs the target cell free, a diagonal move all four cells of its 2×2 block (the
/// segment crosses their common lattice corner). Each end joins its own cell's centre by a
/// valid segment, or there is no path. A* with the octile heuristic; `expanded` counts the
/// cells expanded.
///
/// Complete: two free cells are joined by a valid path exactly when they are edge-connected
/// through free cells (`cnrrt_grid::Regions`), and axis moves alone follow any such chain.
fn grid_path(
    grid: &OccupancyGrid,
    start: &Point,
    goal: &Point,
    expanded: &mut usize,
) -> Option<Vec<Point>> {
    let (s, g) = (grid.cell_of(start)?, grid.cell_of(goal)?);
    let centre = |(r, c): (usize, usize)| OccupancyGrid::cell_center(r, c);
    if !grid.is_valid_segment(start, &centre(s)) || !grid.is_valid_segment(&centre(g), goal) {
        return None;
    }
    let (w, h) = (grid.width(), grid.height());
    let index = |(r, c): (usize, usize)| r * w + c;
    let octile = |(r, c): (usize, usize)| {
        let (dr, dc) = (r.abs_diff(g.0) as f64, c.abs_diff(g.1) as f64);
        dr.max(dc) + (std::f64::consts::SQRT_2 - 1.0) * dr.min(dc)
    };
    let free = |r: isize, c: isize| !grid.is_occupied(r, c);
    let mut cost = vec![f64::INFINITY; w * h];
    let mut parent = vec![u32::MAX; w * h];
    let mut open = BinaryHeap::new();
    cost[index(s)] = 0.0;
    open.push(Entry {
        f: octile(s),
        g: 0.0,
        node: index(s) as u32,
        parent: u32::MAX,
    });
    while let Some(e) = open.pop() {
        let i = e.node as usize;
        if e.g > cost[i] {
            continue;
        }
        let (r, c) = (i / w, i % w);
        if (r, c) == g {
            let mut cells = vec![centre((r, c))];
            let mut k = parent[i];
            while k != u32::MAX {
                cells.push(centre((k as usize / w, k as usize % w)));
                k = parent[k as usize];
            }
            cells.reverse();
            let mut path = vec![*start];
            path.extend(cells);
            path.push(*goal);
            path.dedup();
            if path.len() == 1 {
                path.push(*goal);
            }
            return Some(path);
        }
        *expanded += 1;
        let (ri, ci) = (r as isize, c as isize);
        for (dr, dc) in [
            (-1, 0),
            (1, 0),
            (0, -1),
            (0, 1),
            (-1, -1),
            (-1, 1),
            (1, -1),
            (1, 1),
        ] {
            let (nr, nc) = (ri + dr, ci + dc);
            let diagonal = dr != 0 && dc != 0;
            if !free(nr, nc) || (diagonal && !(free(ri + dr, ci) && free(ri, ci + dc))) {
                continue;
            }
            let j = nr as usize * w + nc as usize;
            let step = if diagonal {
                std::f64::consts::SQRT_2
            } else {
                1.0
            };
            let next = e.g + step;
            if next < cost[j] {
                cost[j] = next;
                parent[j] = i as u32;
                open.push(Entry {
                    f: next + octile((nr as usize, nc as usize)),
                    g: next,
                    node: j as u32,
                    parent: i as u32,
                });
            }
        }
    }
    None
}

/// The tangent pass's heuristic weight: greedier passes end sooner but with a looser bound
/// for the exact pass; 1.25 gave the least total time on the fixture problems (1.0 to 10
/// tried, docs/results/README.md).
const TANGENT_WEIGHT: f64 = 1.25;

/// The tangent pass's budgets before an unlimited one, as multiples of the start's
/// heuristic (plus 8 cells).
const TANGENT_BUDGETS: [f64; 2] = [1.0, 1.15];

/// Cells between the probe points of [`Search::certainly_blocked`].
const PROBE_SPACING: f64 = 4.0;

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
fn grid_heuristics(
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
    let straight = nalgebra_distance(p, goal);
    straight.max(f64::from(grid_distance) / (5.0 * 1.0771) - std::f64::consts::SQRT_2)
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
    /// Whether one of a few evenly spaced points of the segment `c → c + b` (one every
    /// [`PROBE_SPACING`] cells) lies in an occupied cell: then the segment touches that cell
    /// and is invalid. A cheap, exact rejection (it never rejects a valid segment); what it
    /// misses the full check catches.
    ///
    /// Between two cell centres (integer coordinates) a probe's exact position has a
    /// denominator of at most 8, so it lies on a cell boundary — where it touches both cells,
    /// either of which proves the segment invalid — or at least 1/16 from one: rounding cannot
    /// move it into a cell the segment does not touch. From an arbitrary start (`integral`
    /// false) a probe within rounding distance of a boundary is skipped instead.
    fn certainly_blocked(&self, c: &Point, b: (f64, f64), length: f64, integral: bool) -> bool {
        let (w, h) = (self.grid.width(), self.grid.height());
        let cells = self.grid.cells();
        let probes = ((length / PROBE_SPACING) as usize).clamp(1, 7);
        let step = 1.0 / (probes + 1) as f64;
        (1..=probes).any(|k| {
            let t = k as f64 * step;
            // Points of a segment between valid points lie in [−0.5, size − 0.5): + 0.5 and
            // truncation is the floor (no libm call in this hot loop), and the index is in range.
            let (x, y) = (c.x + t * b.0 + 0.5, c.y + t * b.1 + 0.5);
            let (col, row) = (x as usize, y as usize);
            let near_edge = |v: f64, k: usize| !(1e-9..=1.0 - 1e-9).contains(&(v - k as f64));
            if !integral && (near_edge(x, col) || near_edge(y, row)) {
                return false;
            }
            row < h && col < w && cells[row * w + col]
        })
    }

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
        let mut parent = vec![u32::MAX; n];
        let mut open = BinaryHeap::new();
        open.push(Entry {
            f: weight * h[0],
            g: 0.0,
            node: START,
            parent: u32::MAX,
        });
        // The incumbent: the best path found so far, through a closed node that sees the goal.
        let mut best = bound;
        let mut best_parent = u32::MAX;
        while let Some(e) = open.pop() {
            // Plain A*: nothing left can beat the incumbent. Weighted: any incumbent will do.
            if best_parent != u32::MAX && (weight > 1.0 || e.f >= best) {
                break;
            }
            let v = e.node as usize;
            if closed[v] {
                continue;
            }
            if e.parent != u32::MAX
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
            let to_goal = e.g + nalgebra_distance(&c, &goal);
            if to_goal < best && self.grid.is_valid_segment(&c, &goal) {
                best = to_goal;
                best_parent = e.node;
            }
            let integral = c.x == c.x.trunc() && c.y == c.y.trunc();
            let incoming = (tangent && e.parent != u32::MAX).then(|| {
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
                if self.certainly_blocked(&c, b, d, integral) {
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
        if best_parent == u32::MAX {
            return None;
        }
        parent[GOAL as usize] = best_parent;
        Some((best, parent))
    }
}

fn nalgebra_distance(a: &Point, b: &Point) -> f64 {
    (a - b).norm()
}

/// The full visibility graph: every corner plus start and goal, an edge between every pair
/// whose segment is valid under the validity rule (docs/conventions.md), weighted by
/// Euclidean length.
///
/// Building it costs one segment check per pair of nodes (quadratic): it is the reference
/// LTA* is tested against, and a tool for small maps.
#[derive(Clone, Debug, PartialEq)]
pub struct VisibilityGraph {
    points: Vec<Point>,
    adjacency: Vec<Vec<(u32, f64)>>,
}

impl VisibilityGraph {
    /// The graph of `grid`'s convex corners, start and goal.
    pub fn new(grid: &OccupancyGrid, problem: &Problem) -> Result<Self, ConfigError> {
        Self::with_corners(grid, &convex_corners(grid), problem)
    }

    /// The graph over given corners.
    pub fn with_corners(
        grid: &OccupancyGrid,
        corners: &[Cell],
        problem: &Problem,
    ) -> Result<Self, ConfigError> {
        let Nodes { points, .. } = nodes(grid, corners, problem)?;
        let n = points.len();
        let mut adjacency = vec![Vec::new(); n];
        for i in 0..n {
            for j in i + 1..n {
                if grid.is_valid_segment(&points[i], &points[j]) {
                    let d = nalgebra_distance(&points[i], &points[j]);
                    adjacency[i].push((j as u32, d));
                    adjacency[j].push((i as u32, d));
                }
            }
        }
        Ok(Self { points, adjacency })
    }

    /// Nodes: start, goal, then the corners.
    pub fn points(&self) -> &[Point] {
        &self.points
    }

    /// Edges out of node `i` as `(neighbour, length)`.
    pub fn edges(&self, i: usize) -> &[(u32, f64)] {
        self.adjacency.get(i).map_or(&[], Vec::as_slice)
    }

    /// The number of edges.
    pub fn edge_count(&self) -> usize {
        self.adjacency.iter().map(Vec::len).sum::<usize>() / 2
    }

    /// A* from start to goal over the graph (Euclidean heuristic); the path as stored, not
    /// made taut, so a test can compare it with LTA*'s independently.
    pub fn shortest_path(&self) -> LtaSolution {
        let started = Instant::now();
        let n = self.points.len();
        let goal = self.points[GOAL as usize];
        let mut g = vec![f64::INFINITY; n];
        let mut parent = vec![u32::MAX; n];
        let mut closed = vec![false; n];
        let mut open = BinaryHeap::new();
        g[0] = 0.0;
        open.push(Entry {
            f: nalgebra_distance(&self.points[0], &goal),
            g: 0.0,
            node: START,
            parent: u32::MAX,
        });
        let mut expanded = 0;
        while let Some(e) = open.pop() {
            let v = e.node as usize;
            if closed[v] || e.g > g[v] {
                continue;
            }
            closed[v] = true;
            if e.node == GOAL || self.points[0] == goal {
                let mut path = Vec::new();
                let mut k = GOAL;
                while k != u32::MAX && path.len() <= n {
                    path.push(self.points[k as usize]);
                    k = parent[k as usize];
                }
                if self.points[0] == goal {
                    path = vec![goal, goal];
                }
                path.reverse();
                let mut s = Solution::from_path(path, expanded, started.elapsed());
                s.stop_reason = StopReason::SearchComplete;
                return LtaSolution {
                    solution: s,
                    corners: n - 2,
                    grid_fallback: false,
                };
            }
            expanded += 1;
            for &(w, d) in &self.adjacency[v] {
                let cand = e.g + d;
                if cand < g[w as usize] {
                    g[w as usize] = cand;
                    parent[w as usize] = e.node;
                    let f = cand + nalgebra_distance(&self.points[w as usize], &goal);
                    open.push(Entry {
                        f,
                        g: cand,
                        node: w,
                        parent: e.node,
                    });
                }
            }
        }
        let mut s = Solution::no_path(expanded, started.elapsed());
        s.stop_reason = StopReason::SearchComplete;
        LtaSolution {
            solution: s,
            corners: n - 2,
            grid_fallback: false,
        }
    }
}

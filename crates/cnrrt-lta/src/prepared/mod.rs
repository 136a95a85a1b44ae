//! A map prepared once for many LTA* queries ([`PreparedLta`]).
mod graph;
mod landmarks;
mod scratch;

use crate::grid_path::fallback;
use crate::lta::lta_star_with_corners;
use crate::nodes::distance;
use crate::path::trace;
use crate::queue::Entry;
use crate::solution::{LtaSolution, complete, taut};
use cnrrt_core::{ConfigError, Point, Problem, Validity};
use cnrrt_corners::{Cell, convex_corners};
use cnrrt_grid::{OccupancyGrid, Regions};
use graph::{CornerGraph, CornerSet};
use landmarks::Landmarks;
use scratch::{Pool, Scratch};
use std::fmt;
use std::time::Instant;

/// Landmarks per map: more tighten the heuristic and cost a Dijkstra run each at
/// preparation and a few operations per heuristic evaluation.
const LANDMARKS: usize = 8;

/// Above this many corners the graph is not built (its preparation is quadratic: about 3.5 s
/// for Berlin_0_1024's 9 920 corners on one core) and queries run one-shot LTA* instead.
const MAX_GRAPH_CORNERS: usize = 40_000;

/// Above this many directed edges (4 bytes each, 256 MB; Berlin_0_1024 has 3.6 M) the graph
/// is dropped, as above.
const MAX_GRAPH_EDGES: usize = 1 << 26;

/// A map prepared for exact corner-path queries: the inflated grid, its convex corners, the
/// corners' full visibility graph, exact corner-path distances from a few landmark corners,
/// the grid's connected regions, and search buffers — everything a query can reuse.
///
/// [`PreparedLta::search`] answers a query as [`crate::lta_star`] does — same length, same
/// errors, same grid fallback — without the per-query corner extraction, grid fill and lazy
/// segment checks: it checks only the segments from the start and the goal to the corners,
/// then runs A* over the prepared graph with a landmark (ALT) heuristic (the bounds and why
/// they are admissible: `src/prepared/landmarks.rs`). Preparation costs one segment check
/// per pair of corners (quadratic, spread over the available cores); a map with more than
/// 40 000 corners, or a graph of more than 2²⁶ directed edges, is prepared without the graph
/// and its queries run [`crate::lta_star_with_corners`] on the stored corners.
///
/// `Send + Sync`: one prepared map serves queries from many threads at once (each query
/// takes its own buffers from a pool).
///
/// ```
/// use cnrrt_core::{Point, Problem};
/// use cnrrt_grid::OccupancyGrid;
/// use cnrrt_lta::{PreparedLta, lta_star};
/// let grid = OccupancyGrid::from_fn(40, 30, |r, c| (c == 12 && r < 20) || (c == 26 && r > 9)).unwrap();
/// let map = PreparedLta::new(grid.clone());
/// for (start, goal) in [((3.0, 3.0), (36.0, 26.0)), ((36.0, 3.0), (3.0, 26.0))] {
///     let p = Problem::new(Point::new(start.0, start.1), Point::new(goal.0, goal.1), grid.bounds()).unwrap();
///     let prepared = map.search(&p).unwrap();
///     let one_shot = lta_star(&grid, &p).unwrap();
///     assert!((prepared.solution.length - one_shot.solution.length).abs() < 1e-9);
/// }
/// ```
pub struct PreparedLta {
    grid: OccupancyGrid,
    corners: Vec<Cell>,
    set: CornerSet,
    regions: Regions,
    /// `None` for a map too large for the graph (queries then run one-shot LTA*).
    graph: Option<(CornerGraph, Landmarks)>,
    pool: Pool,
}

// One prepared map is meant to be shared between threads.
const _: fn() = || {
    fn send_sync<T: Send + Sync>() {}
    send_sync::<PreparedLta>();
};

impl fmt::Debug for PreparedLta {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("PreparedLta")
            .field("width", &self.grid.width())
            .field("height", &self.grid.height())
            .field("corners", &self.corners.len())
            .field("edges", &self.edge_count())
            .field(
                "landmarks",
                &self.graph.as_ref().map_or(0, |(_, l)| l.count()),
            )
            .finish()
    }
}

impl PreparedLta {
    /// Prepares `grid` (the inflated planning grid): corners, their visibility graph,
    /// landmark distances and regions. Never fails; its cost is quadratic in the corners
    /// (see the type's documentation).
    ///
    /// ```
    /// use cnrrt_grid::OccupancyGrid;
    /// let grid = OccupancyGrid::from_fn(10, 10, |r, c| (4..6).contains(&r) && (4..6).contains(&c)).unwrap();
    /// let map = cnrrt_lta::PreparedLta::new(grid);
    /// assert_eq!(map.corners().len(), 4);
    /// assert_eq!(map.edge_count(), 4); // each corner sees the two beside it, not the opposite one
    /// ```
    pub fn new(grid: OccupancyGrid) -> Self {
        let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
        Self::with_limits(grid, threads, MAX_GRAPH_CORNERS, MAX_GRAPH_EDGES)
    }

    /// `grid` prepared without the corner graph: the corners and regions only, so it costs
    /// about one query's corner extraction, and [`PreparedLta::search`] runs one-shot LTA* on
    /// the stored corners (the same answers, at one-shot speed). For a map that will answer
    /// one query or a handful: the graph pays back only after tens of queries
    /// (docs/decisions.md, "LTA* on a prepared map").
    ///
    /// ```
    /// use cnrrt_core::{Point, Problem};
    /// use cnrrt_grid::OccupancyGrid;
    /// use cnrrt_lta::PreparedLta;
    /// let grid = OccupancyGrid::from_fn(20, 12, |r, c| c == 10 && r < 9).unwrap();
    /// let light = PreparedLta::without_graph(grid.clone());
    /// assert_eq!(light.edge_count(), 0);
    /// let p = Problem::new(Point::new(5.0, 2.0), Point::new(15.0, 2.0), grid.bounds()).unwrap();
    /// let full = PreparedLta::new(grid).search(&p).unwrap();
    /// assert_eq!(light.search(&p).unwrap().solution.path, full.solution.path);
    /// ```
    pub fn without_graph(grid: OccupancyGrid) -> Self {
        Self::with_limits(grid, 1, 0, 0)
    }

    /// [`PreparedLta::new`] with explicit thread count and graph limits.
    fn with_limits(
        grid: OccupancyGrid,
        threads: usize,
        max_corners: usize,
        max_edges: usize,
    ) -> Self {
        let corners = convex_corners(&grid);
        let regions = Regions::new(&grid);
        let set = CornerSet::new(&grid, &corners, &regions);
        // Small maps are not worth a thread start.
        let threads = if corners.len() < 512 {
            1
        } else {
            threads.clamp(1, 16)
        };
        let graph = (corners.len() <= max_corners && max_edges > 0)
            .then(|| CornerGraph::build(&grid, &set, threads, max_edges))
            .flatten()
            .map(|g| {
                let l = Landmarks::select(&g, &set, LANDMARKS);
                (g, l)
            });
        Self {
            grid,
            corners,
            set,
            regions,
            graph,
            pool: Pool::new(),
        }
    }

    /// The grid this map was prepared from.
    ///
    /// ```
    /// use cnrrt_grid::OccupancyGrid;
    /// let map = cnrrt_lta::PreparedLta::new(OccupancyGrid::new(8, 6).unwrap());
    /// assert_eq!((map.grid().width(), map.grid().height()), (8, 6));
    /// ```
    pub fn grid(&self) -> &OccupancyGrid {
        &self.grid
    }

    /// The grid's convex corners (`cnrrt_corners::convex_corners`, row-major).
    ///
    /// ```
    /// use cnrrt_corners::convex_corners;
    /// use cnrrt_grid::OccupancyGrid;
    /// let grid = OccupancyGrid::from_fn(9, 9, |r, c| r == 4 && c == 4).unwrap();
    /// let map = cnrrt_lta::PreparedLta::new(grid.clone());
    /// assert_eq!(map.corners(), convex_corners(&grid).as_slice());
    /// ```
    pub fn corners(&self) -> &[Cell] {
        &self.corners
    }

    /// The number of edges of the prepared corner graph (pairs of corners that see each
    /// other); 0 when the map was prepared without the graph.
    ///
    /// ```
    /// use cnrrt_grid::OccupancyGrid;
    /// // A 2×2 block: four corners, each seeing the two beside it.
    /// let block = OccupancyGrid::from_fn(10, 10, |r, c| (4..6).contains(&r) && (4..6).contains(&c));
    /// let map = cnrrt_lta::PreparedLta::new(block.unwrap());
    /// assert_eq!(map.edge_count(), 4);
    /// assert_eq!(cnrrt_lta::PreparedLta::new(OccupancyGrid::new(5, 5).unwrap()).edge_count(), 0);
    /// ```
    pub fn edge_count(&self) -> usize {
        self.graph.as_ref().map_or(0, |(g, _)| g.edge_count())
    }

    /// The shortest corner path for `problem`: the same answer as
    /// [`crate::lta_star`]`(self.grid(), problem)` — the same length (the optimum over corner
    /// paths), the grid fallback when the corners do not connect start and goal, no path
    /// when there is none, and an error when the start or the goal is not valid.
    /// `iterations` counts the nodes expanded; `elapsed` is the query alone (the
    /// preparation is not in it).
    ///
    /// ```
    /// use cnrrt_core::{Point, Problem};
    /// use cnrrt_grid::OccupancyGrid;
    /// let grid = OccupancyGrid::from_fn(20, 12, |r, c| c == 10 && r < 9).unwrap();
    /// let map = cnrrt_lta::PreparedLta::new(grid.clone());
    /// let around = Problem::new(Point::new(5.0, 2.0), Point::new(15.0, 2.0), grid.bounds()).unwrap();
    /// let s = map.search(&around).unwrap();
    /// assert_eq!(s.waypoints(), &[Point::new(9.0, 9.0), Point::new(11.0, 9.0)]);
    /// // A start inside the wall is an error, as for `lta_star`.
    /// let bad = Problem::new(Point::new(10.0, 2.0), Point::new(15.0, 2.0), grid.bounds()).unwrap();
    /// assert!(map.search(&bad).is_err());
    /// ```
    pub fn search(&self, problem: &Problem) -> Result<LtaSolution, ConfigError> {
        let started = Instant::now();
        let Some((graph, landmarks)) = &self.graph else {
            return lta_star_with_corners(&self.grid, &self.corners, problem);
        };
        problem.check_valid(&self.grid)?;
        let (start, goal) = (problem.start, problem.goal);
        let corners = self.corners.len() - self.corners_at(&start, &goal);
        let answer = |solution| LtaSolution {
            solution,
            corners,
            grid_fallback: false,
        };
        if start == goal {
            return Ok(answer(complete(vec![start, goal], 0, started)));
        }
        // Both are valid points, so both have a cell and a region.
        let region = |p: &Point| self.grid.cell_of(p).and_then(|c| self.regions.label(c));
        let (Some(region), Some(goal_region)) = (region(&start), region(&goal)) else {
            return Ok(answer(complete(Vec::new(), 0, started)));
        };
        // Different regions: no valid path at all (docs/conventions.md), no search needed.
        if region != goal_region {
            return Ok(answer(complete(Vec::new(), 0, started)));
        }
        if self.grid.is_valid_segment(&start, &goal) {
            return Ok(answer(complete(vec![start, goal], 1, started)));
        }
        let mut scratch = self.pool.take();
        let (path, expanded) = self.astar(graph, landmarks, &mut scratch, &start, &goal, region);
        self.pool.give(scratch);
        Ok(match path {
            Some(path) => answer(taut(&self.grid, &path, expanded, started)),
            None => fallback(&self.grid, &start, &goal, expanded, corners, started),
        })
    }

    /// How many corners lie exactly at `start` or `goal` (merged into them, not counted).
    fn corners_at(&self, start: &Point, goal: &Point) -> usize {
        let at = |p: &Point| {
            self.grid.cell_of(p).is_some_and(|(row, col)| {
                let c = Cell { row, col };
                c.point() == *p && self.corners.binary_search(&c).is_ok()
            })
        };
        usize::from(at(start)) + usize::from(at(goal) && start != goal)
    }

    /// A* from `start` to `goal` (distinct, valid, in `region`, not in sight of each other)
    /// over the corners: the start's and goal's edges checked here, the corners' prepared.
    /// Returns the path (untaut) if the corners connect them, and the nodes expanded.
    fn astar(
        &self,
        graph: &CornerGraph,
        landmarks: &Landmarks,
        s: &mut Scratch,
        start: &Point,
        goal: &Point,
        region: usize,
    ) -> (Option<Vec<Point>>, usize) {
        let points = &self.set.points;
        let n = points.len() as u32;
        let (goal_id, start_id) = (n, n + 1);
        s.begin(n as usize + 2);
        // The corners that see the goal: the search's last edges, and the landmark bounds.
        for u in 0..n {
            if self.set.sees(&self.grid, goal, region, u) {
                s.sees_goal.push(u);
                s.node(u).sees_goal = true;
            }
        }
        if s.sees_goal.is_empty() {
            return (None, 0);
        }
        let bounds = landmarks.goal_bounds(points, &s.sees_goal, goal);
        let h = |v: u32| distance(&points[v as usize], goal).max(landmarks.bound(v, &bounds));
        // Relaxes the edge into corner `w` (or the goal, whose heuristic is 0).
        let relax = |s: &mut Scratch, w: u32, g: f64, parent: u32| {
            let node = s.node(w);
            if node.closed || g >= node.g {
                return;
            }
            node.g = g;
            node.parent = parent;
            if node.h.is_nan() {
                node.h = if w == goal_id { 0.0 } else { h(w) };
            }
            let f = g + node.h;
            s.open.push(Entry {
                f,
                g,
                node: w,
                parent,
            });
        };
        s.node(start_id).closed = true;
        let mut expanded = 1;
        for u in 0..n {
            if self.set.sees(&self.grid, start, region, u) {
                relax(s, u, distance(start, &points[u as usize]), start_id);
            }
        }
        while let Some(e) = s.open.pop() {
            if e.node == goal_id {
                let at = |v: u32| match v {
                    v if v == start_id => *start,
                    v if v == goal_id => *goal,
                    v => points[v as usize],
                };
                let mut path: Vec<Point> = trace(goal_id, n as usize + 2, |v| s.parent(v))
                    .into_iter()
                    .map(at)
                    .collect();
                path.dedup(); // a start or goal on a corner meets it at distance 0
                return (Some(path), expanded);
            }
            let node = s.node(e.node);
            if node.closed || e.g > node.g {
                continue;
            }
            node.closed = true;
            let sees_goal = node.sees_goal;
            expanded += 1;
            let p = points[e.node as usize];
            if sees_goal {
                relax(s, goal_id, e.g + distance(&p, goal), e.node);
            }
            for &w in graph.neighbours(e.node) {
                relax(s, w, e.g + distance(&p, &points[w as usize]), e.node);
            }
        }
        (None, expanded)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid() -> OccupancyGrid {
        OccupancyGrid::from_fn(60, 40, |r, c| {
            (c % 12 == 5 && r % 17 < 12) || ((10..14).contains(&r) && (20..40).contains(&c))
        })
        .unwrap()
    }

    #[test]
    fn the_graph_is_the_same_on_any_number_of_threads() {
        // 144 small blocks, 576 corners: enough for the threads to start.
        let blocks = || {
            OccupancyGrid::from_fn(100, 100, |r, c| {
                (2..4).contains(&(r % 8)) && (2..4).contains(&(c % 8))
            })
            .unwrap()
        };
        let one = PreparedLta::with_limits(blocks(), 1, usize::MAX, usize::MAX);
        let three = PreparedLta::with_limits(blocks(), 3, usize::MAX, usize::MAX);
        assert!(one.corners.len() >= 512);
        let (Some((a, _)), Some((b, _))) = (&one.graph, &three.graph) else {
            panic!("no graph");
        };
        assert!(a.edge_count() > 0);
        for u in 0..one.corners.len() as u32 {
            assert_eq!(a.neighbours(u), b.neighbours(u));
        }
    }

    #[test]
    fn a_map_over_the_graph_limits_answers_by_one_shot_lta_star() {
        let full = PreparedLta::with_limits(grid(), 1, usize::MAX, usize::MAX);
        let too_many_corners = PreparedLta::with_limits(grid(), 1, 3, usize::MAX);
        let too_many_edges = PreparedLta::with_limits(grid(), 2, usize::MAX, 10);
        assert!(full.graph.is_some());
        assert!(too_many_corners.graph.is_none() && too_many_edges.graph.is_none());
        assert_eq!(too_many_edges.edge_count(), 0);
        let p = Problem::new(
            Point::new(1.0, 1.0),
            Point::new(58.0, 38.0),
            full.grid.bounds(),
        )
        .unwrap();
        let reference = lta_star_with_corners(&full.grid, &full.corners, &p).unwrap();
        for map in [&too_many_corners, &too_many_edges] {
            let s = map.search(&p).unwrap();
            assert_eq!(s.solution.path, reference.solution.path);
        }
        let s = full.search(&p).unwrap();
        assert!((s.solution.length - reference.solution.length).abs() < 1e-9);
    }
}

//! The full visibility graph over the corners, start and goal: the reference every faster
//! search of this crate is tested against.
use crate::nodes::{GOAL, Nodes, START, distance, nodes};
use crate::path::{NO_PARENT, trace};
use crate::queue::Entry;
use crate::solution::{LtaSolution, complete};
use cnrrt_core::{ConfigError, Point, Problem, Validity};
use cnrrt_corners::{Cell, convex_corners};
use cnrrt_grid::OccupancyGrid;
use std::collections::BinaryHeap;
use std::time::Instant;

/// The full visibility graph: every corner plus start and goal, an edge between every pair
/// whose segment is valid under the validity rule (docs/conventions.md), weighted by
/// Euclidean length.
///
/// Building it costs one segment check per pair of nodes (quadratic): it is the reference
/// LTA* is tested against, and a tool for small maps.
///
/// ```
/// use cnrrt_core::{Point, Problem};
/// use cnrrt_grid::OccupancyGrid;
/// use cnrrt_lta::VisibilityGraph;
/// // One block in the middle: the four corners diagonal to it, start and goal.
/// let grid = OccupancyGrid::from_fn(9, 9, |r, c| (3..6).contains(&r) && (3..6).contains(&c)).unwrap();
/// let p = Problem::new(Point::new(1.0, 4.0), Point::new(7.0, 4.0), grid.bounds()).unwrap();
/// let graph = VisibilityGraph::new(&grid, &p).unwrap();
/// assert_eq!(graph.points().len(), 2 + 4);
/// let best = graph.shortest_path();
/// assert_eq!(best.waypoints().len(), 2); // over or under the block
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct VisibilityGraph {
    points: Vec<Point>,
    adjacency: Vec<Vec<(u32, f64)>>,
}

impl VisibilityGraph {
    /// The graph of `grid`'s convex corners, start and goal; an error when the start or the
    /// goal is not valid.
    ///
    /// ```
    /// use cnrrt_core::{Point, Problem};
    /// use cnrrt_grid::OccupancyGrid;
    /// let grid = OccupancyGrid::from_fn(9, 9, |r, c| r == 4 && c == 4).unwrap();
    /// let inside = Problem::new(Point::new(4.0, 4.0), Point::new(7.0, 4.0), grid.bounds()).unwrap();
    /// assert!(cnrrt_lta::VisibilityGraph::new(&grid, &inside).is_err());
    /// ```
    pub fn new(grid: &OccupancyGrid, problem: &Problem) -> Result<Self, ConfigError> {
        Self::with_corners(grid, &convex_corners(grid), problem)
    }

    /// The graph over given corners (`convex_corners` of the same grid; cells that are not
    /// corners of `grid` are left out).
    ///
    /// ```
    /// use cnrrt_core::{Point, Problem};
    /// use cnrrt_corners::convex_corners;
    /// use cnrrt_grid::OccupancyGrid;
    /// let grid = OccupancyGrid::from_fn(9, 9, |r, c| r == 4 && c == 4).unwrap();
    /// let p = Problem::new(Point::new(1.0, 1.0), Point::new(7.0, 7.0), grid.bounds()).unwrap();
    /// let g = cnrrt_lta::VisibilityGraph::with_corners(&grid, &convex_corners(&grid), &p).unwrap();
    /// assert_eq!(g.points().len(), 2 + 8); // all eight neighbours of the one obstacle cell
    /// ```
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
                    let d = distance(&points[i], &points[j]);
                    adjacency[i].push((j as u32, d));
                    adjacency[j].push((i as u32, d));
                }
            }
        }
        Ok(Self { points, adjacency })
    }

    /// Nodes: start, goal, then the corners.
    ///
    /// ```
    /// use cnrrt_core::{Point, Problem};
    /// use cnrrt_grid::OccupancyGrid;
    /// let grid = OccupancyGrid::new(5, 5).unwrap();
    /// let p = Problem::new(Point::new(1.0, 1.0), Point::new(3.0, 3.0), grid.bounds()).unwrap();
    /// let g = cnrrt_lta::VisibilityGraph::new(&grid, &p).unwrap();
    /// assert_eq!(g.points(), &[p.start, p.goal]); // an empty map has no corners
    /// ```
    pub fn points(&self) -> &[Point] {
        &self.points
    }

    /// Edges out of node `i` as `(neighbour, length)`; none for a node that does not exist.
    ///
    /// ```
    /// use cnrrt_core::{Point, Problem};
    /// use cnrrt_grid::OccupancyGrid;
    /// let grid = OccupancyGrid::new(5, 5).unwrap();
    /// let p = Problem::new(Point::new(1.0, 1.0), Point::new(4.0, 4.0), grid.bounds()).unwrap();
    /// let g = cnrrt_lta::VisibilityGraph::new(&grid, &p).unwrap();
    /// assert_eq!(g.edges(0), &[(1, 18f64.sqrt())]);
    /// assert!(g.edges(7).is_empty());
    /// ```
    pub fn edges(&self, i: usize) -> &[(u32, f64)] {
        self.adjacency.get(i).map_or(&[], Vec::as_slice)
    }

    /// The number of edges.
    ///
    /// ```
    /// use cnrrt_core::{Point, Problem};
    /// use cnrrt_grid::OccupancyGrid;
    /// let grid = OccupancyGrid::new(5, 5).unwrap();
    /// let p = Problem::new(Point::new(1.0, 1.0), Point::new(3.0, 3.0), grid.bounds()).unwrap();
    /// assert_eq!(cnrrt_lta::VisibilityGraph::new(&grid, &p).unwrap().edge_count(), 1);
    /// ```
    pub fn edge_count(&self) -> usize {
        self.adjacency.iter().map(Vec::len).sum::<usize>() / 2
    }

    /// A* from start to goal over the graph (Euclidean heuristic); the path as stored, not
    /// made taut, so a test can compare it with LTA*'s independently.
    ///
    /// ```
    /// use cnrrt_core::{Point, Problem};
    /// use cnrrt_grid::OccupancyGrid;
    /// // A sealed wall: no path.
    /// let grid = OccupancyGrid::from_fn(9, 9, |_, c| c == 4).unwrap();
    /// let p = Problem::new(Point::new(1.0, 1.0), Point::new(7.0, 1.0), grid.bounds()).unwrap();
    /// let s = cnrrt_lta::VisibilityGraph::new(&grid, &p).unwrap().shortest_path();
    /// assert!(!s.solution.is_success());
    /// ```
    pub fn shortest_path(&self) -> LtaSolution {
        let started = Instant::now();
        let n = self.points.len();
        let goal = self.points[GOAL as usize];
        let mut g = vec![f64::INFINITY; n];
        let mut parent = vec![NO_PARENT; n];
        let mut closed = vec![false; n];
        let mut open = BinaryHeap::new();
        g[0] = 0.0;
        open.push(Entry {
            f: distance(&self.points[0], &goal),
            g: 0.0,
            node: START,
            parent: NO_PARENT,
        });
        let mut expanded = 0;
        while let Some(e) = open.pop() {
            let v = e.node as usize;
            if closed[v] || e.g > g[v] {
                continue;
            }
            closed[v] = true;
            if e.node == GOAL || self.points[0] == goal {
                let mut path: Vec<Point> = trace(GOAL, n, |k| parent[k as usize])
                    .into_iter()
                    .map(|k| self.points[k as usize])
                    .collect();
                if self.points[0] == goal {
                    path = vec![goal, goal];
                }
                return LtaSolution {
                    solution: complete(path, expanded, started),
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
                    let f = cand + distance(&self.points[w as usize], &goal);
                    open.push(Entry {
                        f,
                        g: cand,
                        node: w,
                        parent: e.node,
                    });
                }
            }
        }
        LtaSolution {
            solution: complete(Vec::new(), expanded, started),
            corners: n - 2,
            grid_fallback: false,
        }
    }
}

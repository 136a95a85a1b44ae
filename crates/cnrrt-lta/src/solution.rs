//! The result every search of this crate returns.
use cnrrt_core::{Point, Solution, StopReason, shortcut_path};
use cnrrt_grid::OccupancyGrid;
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

/// The finished search's solution: `path` (empty for none), marked complete — an exact
/// search's answer is the optimum, or proof that there is no path.
pub(crate) fn complete(path: Vec<Point>, expanded: usize, started: Instant) -> Solution {
    Solution::from_path(path, expanded, started.elapsed())
        .with_stop_reason(StopReason::SearchComplete)
}

/// A corner path made taut (collinear and superfluous waypoints removed: an optimal path
/// keeps its length) and marked complete.
pub(crate) fn taut(
    grid: &OccupancyGrid,
    path: &[Point],
    expanded: usize,
    started: Instant,
) -> Solution {
    complete(shortcut_path(path, grid), expanded, started)
}

//! Graph nodes: start and goal checked on the grid, then the corners, each with the offset
//! of its one occupied neighbour.
use cnrrt_core::{ConfigError, Point, Problem};
use cnrrt_corners::Cell;
use cnrrt_grid::OccupancyGrid;

/// Start and goal checked on `grid`; the corners other than start and goal as graph nodes.
pub(crate) struct Nodes {
    /// 0 = start, 1 = goal, then corners.
    pub(crate) points: Vec<Point>,
    /// For corners: the offset `(dx, dy)` of their one occupied neighbour.
    pub(crate) obstacle: Vec<(f64, f64)>,
}

/// The start's id in [`Nodes`].
pub(crate) const START: u32 = 0;
/// The goal's id in [`Nodes`].
pub(crate) const GOAL: u32 = 1;

/// The nodes of `problem` on `grid`; an error when the start or the goal is not valid.
pub(crate) fn nodes(
    grid: &OccupancyGrid,
    corners: &[Cell],
    problem: &Problem,
) -> Result<Nodes, ConfigError> {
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

/// The offset `(dx, dy)` of the one occupied cell among `c`'s 8 neighbours; `None` unless
/// there is not exactly one (then `c` is not a convex corner).
pub(crate) fn occupied_neighbour(grid: &OccupancyGrid, c: Cell) -> Option<(f64, f64)> {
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

/// Euclidean distance, the edge weight of every graph here.
pub(crate) fn distance(a: &Point, b: &Point) -> f64 {
    (a - b).norm()
}

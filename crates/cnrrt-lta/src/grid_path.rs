//! The grid fallback: the shortest path through cell centres when the corners do not
//! connect start and goal (a passage one or two cells wide has no convex corner).
use crate::path::{NO_PARENT, trace};
use crate::queue::Entry;
use crate::solution::{LtaSolution, complete};
use cnrrt_core::{Point, Validity, shortcut_path};
use cnrrt_grid::OccupancyGrid;
use std::collections::BinaryHeap;
use std::time::Instant;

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
    let mut parent = vec![NO_PARENT; w * h];
    let mut open = BinaryHeap::new();
    cost[index(s)] = 0.0;
    open.push(Entry {
        f: octile(s),
        g: 0.0,
        node: index(s) as u32,
        parent: NO_PARENT,
    });
    while let Some(e) = open.pop() {
        let i = e.node as usize;
        if e.g > cost[i] {
            continue;
        }
        let (r, c) = (i / w, i % w);
        if (r, c) == g {
            let cells = trace(i as u32, w * h, |k| parent[k as usize]);
            let mut path = vec![*start];
            path.extend(
                cells
                    .into_iter()
                    .map(|k| centre((k as usize / w, k as usize % w))),
            );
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

/// The answer when the corners do not connect start and goal: the grid path made taut
/// (flagged [`LtaSolution::grid_fallback`]), or no path when there is none. `expanded`
/// counts the nodes the corner search expanded before; the grid cells are added.
pub(crate) fn fallback(
    grid: &OccupancyGrid,
    start: &Point,
    goal: &Point,
    mut expanded: usize,
    corners: usize,
    started: Instant,
) -> LtaSolution {
    let path = grid_path(grid, start, goal, &mut expanded);
    let grid_fallback = path.is_some();
    let path = path.map_or_else(Vec::new, |p| shortcut_path(&p, grid));
    LtaSolution {
        solution: complete(path, expanded, started),
        corners,
        grid_fallback,
    }
}

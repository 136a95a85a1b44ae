//! Which free cells can reach which under the validity rule (docs/conventions.md).
use crate::OccupancyGrid;

/// Labels of the free cells' connected regions under the validity rule
/// (docs/conventions.md), row-major; `None` for occupied cells.
///
/// Two free cells are joined by a valid path exactly when they are 4-connected through free
/// cells: a valid path's supercover is a chain of free cells, and when it crosses a lattice
/// corner it touches all four cells around it, so consecutive touched cells always share an
/// edge or are bridged by one; conversely the segment between edge-adjacent free cell centres
/// touches only those two cells. So this is a plain 4-connected flood fill.
///
/// ```
/// use cnrrt_grid::{OccupancyGrid, Regions};
/// // Two free cells touching only at a corner are *not* connected: the diagonal segment
/// // passes through the lattice corner and touches both occupied cells.
/// let g = OccupancyGrid::from_ascii(".#\n#.").unwrap();
/// let regions = Regions::new(&g);
/// assert_eq!(regions.count(), 2);
/// assert!(!regions.connected((0, 0), (1, 1)));
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Regions {
    width: usize,
    labels: Vec<u32>,
    sizes: Vec<usize>,
}

const NONE: u32 = u32::MAX;

impl Regions {
    /// Flood-fills the free cells of `grid`: linear time, one label per cell.
    pub fn new(grid: &OccupancyGrid) -> Self {
        let (w, h) = (grid.width(), grid.height());
        let cells = grid.cells();
        let mut labels = vec![NONE; w * h];
        let mut sizes = Vec::new();
        let mut stack = Vec::new();
        for seed in 0..w * h {
            if cells[seed] || labels[seed] != NONE {
                continue;
            }
            let label = sizes.len() as u32;
            labels[seed] = label;
            stack.push(seed);
            let mut size = 0;
            while let Some(i) = stack.pop() {
                size += 1;
                let (r, c) = (i / w, i % w);
                let mut visit = |j: usize| {
                    if !cells[j] && labels[j] == NONE {
                        labels[j] = label;
                        stack.push(j);
                    }
                };
                if c > 0 {
                    visit(i - 1);
                }
                if c + 1 < w {
                    visit(i + 1);
                }
                if r > 0 {
                    visit(i - w);
                }
                if r + 1 < h {
                    visit(i + w);
                }
            }
            sizes.push(size);
        }
        Self {
            width: w,
            labels,
            sizes,
        }
    }

    /// The number of regions.
    pub fn count(&self) -> usize {
        self.sizes.len()
    }

    /// The region of cell `(row, col)`; `None` when it is occupied or outside the map.
    pub fn label(&self, (row, col): (usize, usize)) -> Option<usize> {
        if col >= self.width {
            return None;
        }
        match self.labels.get(row * self.width + col) {
            Some(&l) if l != NONE => Some(l as usize),
            _ => None,
        }
    }

    /// Free cells in region `label` (0 for an unknown label).
    pub fn size(&self, label: usize) -> usize {
        self.sizes.get(label).copied().unwrap_or(0)
    }

    /// The region with the most cells (the first such), `None` on a full map.
    pub fn largest(&self) -> Option<usize> {
        (0..self.sizes.len()).max_by_key(|&l| (self.sizes[l], std::cmp::Reverse(l)))
    }

    /// Whether a valid path joins the centres of two cells (both free, same region).
    pub fn connected(&self, a: (usize, usize), b: (usize, usize)) -> bool {
        matches!((self.label(a), self.label(b)), (Some(x), Some(y)) if x == y)
    }
}

/// The fewest edge-to-edge steps through free cells from cell `from` to cell `to`
/// (`(row, col)`), `None` when either is occupied or outside the map, or no valid path joins
/// them (the rule of [`Regions`]).
///
/// An A* search with the Manhattan distance as its heuristic, which is exact for 4-connected
/// unit steps and consistent, so the first time `to` is reached its count is the fewest. A
/// step toward `to` keeps the estimate and a step away adds 2, so two stacks serve as the
/// priority queue. On open ground it walks almost straight there; through a maze, or when
/// `to` cannot be reached, it visits at most every free cell once (linear time and memory).
///
/// The count bounds the shortest valid path's length from above by at most `√2` (a
/// 4-connected walk is at most `√2` times longer than the segment it follows), so it
/// estimates how far a query really goes on a map of walls, where the straight start–goal
/// distance does not.
///
/// ```
/// use cnrrt_grid::{OccupancyGrid, grid_steps};
/// // A wall with a gap at its right end: the walk goes round it.
/// let g = OccupancyGrid::from_ascii("....\n###.\n....").unwrap();
/// assert_eq!(grid_steps(&g, (0, 0), (2, 0)), Some(8));
/// assert_eq!(grid_steps(&g, (0, 0), (1, 0)), None); // occupied
/// ```
pub fn grid_steps(grid: &OccupancyGrid, from: (usize, usize), to: (usize, usize)) -> Option<usize> {
    let (w, h) = (grid.width(), grid.height());
    let cells = grid.cells();
    let free = |(r, c): (usize, usize)| r < h && c < w && !cells[r * w + c];
    if !free(from) || !free(to) {
        return None;
    }
    let target = to.0 * w + to.1;
    let estimate = |i: usize| ((i / w).abs_diff(to.0) + (i % w).abs_diff(to.1)) as u32;
    // `steps[i]`: the fewest steps to cell i found so far. `now` holds cells whose
    // steps + estimate equals the current bound, `later` those at the bound + 2 (a step away
    // from `to`); within one bound the newest cell goes first, which follows a free line.
    let mut steps = vec![NONE; w * h];
    let (mut now, mut later) = (Vec::new(), Vec::new());
    let start = from.0 * w + from.1;
    steps[start] = 0;
    now.push(start as u32);
    loop {
        while let Some(i) = now.pop() {
            let i = i as usize;
            if i == target {
                return Some(steps[i] as usize);
            }
            let d = steps[i] + 1;
            let e = estimate(i);
            let (r, c) = (i / w, i % w);
            let neighbours = [
                (c > 0).then(|| i - 1),
                (c + 1 < w).then(|| i + 1),
                (r > 0).then(|| i - w),
                (r + 1 < h).then(|| i + w),
            ];
            for j in neighbours.into_iter().flatten() {
                if !cells[j] && d < steps[j] {
                    steps[j] = d;
                    // The estimate falls by one toward `to` and rises by one away from it.
                    if estimate(j) < e {
                        now.push(j as u32);
                    } else {
                        later.push(j as u32);
                    }
                }
            }
        }
        if later.is_empty() {
            return None;
        }
        std::mem::swap(&mut now, &mut later);
    }
}

/// The count [`grid_step_field`] gives a cell that no walk reaches.
pub const UNREACHED: u32 = u32::MAX;

/// The fewest edge-to-edge steps through free cells from cell `from` (`(row, col)`) to every
/// cell, row-major; [`UNREACHED`] for the cells no such walk reaches (occupied ones included).
///
/// A breadth-first search over the 4-connected free cells, the rule of [`Regions`]: linear
/// time and memory. `from` itself is the walk's first cell even when it is occupied, so a
/// start that a coarser copy of the map covers still spreads into the free cells beside it;
/// outside the map, nothing is reached.
///
/// ```
/// use cnrrt_grid::{OccupancyGrid, UNREACHED, grid_step_field};
/// let g = OccupancyGrid::from_ascii("....\n###.\n....").unwrap();
/// let steps = grid_step_field(&g, (0, 0));
/// assert_eq!(steps[2 * 4], 8); // round the wall's gap, as grid_steps finds
/// assert_eq!(steps[4], UNREACHED); // occupied
/// ```
pub fn grid_step_field(grid: &OccupancyGrid, from: (usize, usize)) -> Vec<u32> {
    let (w, h) = (grid.width(), grid.height());
    if from.0 >= h || from.1 >= w {
        return vec![UNREACHED; w * h];
    }
    // The search runs on a copy one cell larger on every side whose border and occupied cells
    // hold BLOCKED, so a neighbour needs no bounds check, no column arithmetic and one
    // comparison: only cells still at NONE are free and unvisited (the walk channel at 224²:
    // 0.41–0.50 against 0.55 ms with index-checked neighbours and one queue of every cell).
    const BLOCKED: u32 = u32::MAX - 1;
    let pw = w + 2;
    let mut padded = vec![BLOCKED; pw * (h + 2)];
    for (r, row) in grid.cells().chunks_exact(w).enumerate() {
        let out = &mut padded[(r + 1) * pw + 1..(r + 1) * pw + 1 + w];
        for (o, &occupied) in out.iter_mut().zip(row) {
            if !occupied {
                *o = NONE;
            }
        }
    }
    let start = (from.0 + 1) * pw + from.1 + 1;
    padded[start] = 0;
    // Level by level: the cells `d` steps away, then those one more. Two frontiers of a few
    // thousand cells stay in cache, where one queue of every cell would be megabytes.
    let (mut now, mut next) = (vec![start as u32], Vec::new());
    let mut d = 0;
    while !now.is_empty() {
        d += 1;
        for &i in &now {
            let i = i as usize;
            for j in [i - 1, i + 1, i - pw, i + pw] {
                if padded[j] == NONE {
                    padded[j] = d;
                    next.push(j as u32);
                }
            }
        }
        std::mem::swap(&mut now, &mut next);
        next.clear();
    }
    let mut steps = Vec::with_capacity(w * h);
    for r in 0..h {
        let row = &padded[(r + 1) * pw + 1..(r + 1) * pw + 1 + w];
        steps.extend(
            row.iter()
                .map(|&s| if s >= BLOCKED { UNREACHED } else { s }),
        );
    }
    steps
}

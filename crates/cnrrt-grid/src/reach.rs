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

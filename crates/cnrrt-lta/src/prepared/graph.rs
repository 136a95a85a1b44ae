//! The corners of a prepared map and their visibility graph: an edge between two corners
//! wherever the segment is valid under the validity rule (docs/conventions.md) — the same
//! edges [`crate::VisibilityGraph`] builds per query and LTA* checks lazily.
use crate::nodes::occupied_neighbour;
use crate::reject::{certainly_blocked, is_integral, segment_enters_square};
use cnrrt_core::{Point, Validity};
use cnrrt_corners::Cell;
use cnrrt_grid::{OccupancyGrid, Regions};
use std::sync::atomic::{AtomicUsize, Ordering};

/// The corners as graph nodes: centre, offset of the one occupied neighbour, region.
pub(super) struct CornerSet {
    pub(super) points: Vec<Point>,
    obstacle: Vec<(f64, f64)>,
    region: Vec<usize>,
}

impl CornerSet {
    /// `corners` of `grid` (all of them convex corners), labelled by `regions`.
    pub(super) fn new(grid: &OccupancyGrid, corners: &[Cell], regions: &Regions) -> Self {
        let mut set = CornerSet {
            points: Vec::with_capacity(corners.len()),
            obstacle: Vec::with_capacity(corners.len()),
            region: Vec::with_capacity(corners.len()),
        };
        for c in corners {
            // `convex_corners` of this grid: a free cell with exactly one occupied
            // neighbour, so neither lookup can miss; a miss would only keep the corner out
            // of every edge.
            set.points.push(c.point());
            set.obstacle
                .push(occupied_neighbour(grid, *c).unwrap_or((f64::NAN, f64::NAN)));
            set.region
                .push(regions.label((c.row, c.col)).unwrap_or(usize::MAX));
        }
        set
    }

    /// The number of corners.
    pub(super) fn len(&self) -> usize {
        self.points.len()
    }

    /// Whether the segment from `p` (a valid point in region `region`) to corner `u` is
    /// valid. Exact: the cheap tests only reject segments the rule rejects — a corner in
    /// another region (a valid segment joins 4-connected free cells), a segment through
    /// the corner's own obstacle cell, an occupied probe point — and the rest is checked.
    pub(super) fn sees(&self, grid: &OccupancyGrid, p: &Point, region: usize, u: u32) -> bool {
        let u = u as usize;
        if self.region[u] != region || self.obstacle[u].0.is_nan() {
            return false;
        }
        let q = &self.points[u];
        let b = (q.x - p.x, q.y - p.y);
        if segment_enters_square((-b.0, -b.1), self.obstacle[u]) {
            return false;
        }
        let length = (b.0 * b.0 + b.1 * b.1).sqrt();
        !certainly_blocked(grid, p, b, length, is_integral(p)) && grid.is_valid_segment(p, q)
    }

    /// Whether corners `i < j` see each other: [`CornerSet::sees`] plus `i`'s own obstacle.
    fn see_each_other(&self, grid: &OccupancyGrid, i: usize, j: usize) -> bool {
        let (p, q) = (&self.points[i], &self.points[j]);
        let b = (q.x - p.x, q.y - p.y);
        !self.obstacle[i].0.is_nan()
            && !segment_enters_square(b, self.obstacle[i])
            && self.sees(grid, p, self.region[i], j as u32)
    }
}

/// Rows of the upper triangle as computed by one thread: `(i, the corners j > i that i sees)`.
type Rows = Vec<(usize, Vec<u32>)>;

/// The corners' visibility graph, compressed: `targets[offsets[u]..offsets[u + 1]]` are the
/// corners `u` sees, in increasing order. Lengths are recomputed from the points (the same
/// `f64` every other search uses), which halves the memory.
pub(super) struct CornerGraph {
    offsets: Vec<usize>,
    targets: Vec<u32>,
}

impl CornerGraph {
    /// Every valid pair of `corners` on `grid`: one check per pair (quadratic, split over
    /// `threads` threads by interleaved rows, so each gets a similar share). `None` when
    /// the graph would hold more than `edge_limit` edges (directed, counted twice).
    pub(super) fn build(
        grid: &OccupancyGrid,
        corners: &CornerSet,
        threads: usize,
        edge_limit: usize,
    ) -> Option<Self> {
        let n = corners.len();
        let total = AtomicUsize::new(0);
        let row = |i: usize| -> Vec<u32> {
            (i + 1..n)
                .filter(|&j| corners.see_each_other(grid, i, j))
                .map(|j| j as u32)
                .collect()
        };
        // Rows of one thread, or `None` once the shared count passes the limit.
        let rows_of = |t: usize| -> Option<Rows> {
            let mut out = Vec::new();
            for i in (t..n).step_by(threads) {
                let r = row(i);
                if total.fetch_add(2 * r.len(), Ordering::Relaxed) + 2 * r.len() > edge_limit {
                    return None;
                }
                out.push((i, r));
            }
            Some(out)
        };
        let parts: Vec<Option<Rows>> = if threads <= 1 {
            vec![rows_of(0)]
        } else {
            std::thread::scope(|s| {
                let handles: Vec<_> = (0..threads).map(|t| s.spawn(move || rows_of(t))).collect();
                // Should a thread panic, the map is prepared without the graph rather than failing.
                handles
                    .into_iter()
                    .map(|h| h.join().ok().flatten())
                    .collect()
            })
        };
        let mut upper: Vec<Vec<u32>> = vec![Vec::new(); n];
        for part in parts {
            for (i, r) in part? {
                upper[i] = r;
            }
        }
        // Both directions, each list in increasing order: the lower neighbours (added while
        // walking the rows in order) come before the upper ones.
        let mut degree = vec![0usize; n];
        for (i, r) in upper.iter().enumerate() {
            degree[i] += r.len();
            for &j in r {
                degree[j as usize] += 1;
            }
        }
        let mut offsets = Vec::with_capacity(n + 1);
        offsets.push(0);
        for d in &degree {
            offsets.push(offsets.last().copied().unwrap_or(0) + d);
        }
        let mut targets = vec![0u32; offsets[n]];
        let mut fill: Vec<usize> = offsets[..n].to_vec();
        for (i, r) in upper.iter().enumerate() {
            for &j in r {
                targets[fill[j as usize]] = i as u32;
                fill[j as usize] += 1;
            }
        }
        for (i, r) in upper.iter().enumerate() {
            targets[fill[i]..fill[i] + r.len()].copy_from_slice(r);
        }
        Some(Self { offsets, targets })
    }

    /// The corners `u` sees.
    pub(super) fn neighbours(&self, u: u32) -> &[u32] {
        let u = u as usize;
        match (self.offsets.get(u), self.offsets.get(u + 1)) {
            (Some(&a), Some(&b)) => &self.targets[a..b],
            _ => &[],
        }
    }

    /// The number of corners.
    pub(super) fn len(&self) -> usize {
        self.offsets.len() - 1
    }

    /// The number of (undirected) edges.
    pub(super) fn edge_count(&self) -> usize {
        self.targets.len() / 2
    }
}

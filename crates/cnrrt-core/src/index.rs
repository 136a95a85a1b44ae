//! The tree's spatial index: nearest and near queries without scanning every node.
use crate::{Bounds, Point};
use rstar::RTree;
use rstar::primitives::GeomWithData;

type Entry = GeomWithData<[f64; 2], u32>;

const NONE: u32 = u32::MAX;

/// Average nodes per bucket before the buckets are halved.
const PER_BUCKET: usize = 4;

/// Up to this many nodes, a nearest query reads every node (see `Buckets::nearest`).
const LINEAR_NEAREST: usize = 256;

/// Most buckets a [`NodeIndex`] allocates before it prefers the R-tree.
const MAX_BUCKETS: usize = 1 << 22;

/// Where the planner finds nodes near a point.
///
/// On bounded problems (every map) it is a uniform bucket grid, the neighbour radius to start
/// with and halved whenever buckets average more than four nodes: a near query reads the 3×3 buckets around the point, a nearest query grows
/// rings of buckets until no closer node can exist, and an insertion is two stores — about
/// 3× faster than an R-tree for RRT*'s one-insert-per-query pattern (`benches/planners.rs`).
/// When the bounds are huge compared with the radius it falls back to an `rstar` R-tree.
/// Both answer identically: near sets are sorted by node id, and nearest ties go to the
/// lowest id, so the planner's result does not depend on which index it used.
pub(crate) enum NodeIndex {
    Buckets(Buckets),
    RTree(Box<RTree<Entry>>),
}

pub(crate) struct Buckets {
    min: [f64; 2],
    inv: f64,
    size: f64,
    cols: usize,
    rows: usize,
    heads: Vec<u32>,
    next: Vec<u32>,
    points: Vec<[f64; 2]>,
}

impl NodeIndex {
    pub(crate) fn new(bounds: &Bounds, radius: f64, capacity: usize) -> Self {
        let cols = (bounds.width() / radius).ceil().max(1.0);
        let rows = (bounds.height() / radius).ceil().max(1.0);
        if cols * rows > MAX_BUCKETS as f64 {
            return NodeIndex::RTree(Box::new(RTree::new()));
        }
        let (cols, rows) = (cols as usize, rows as usize);
        NodeIndex::Buckets(Buckets {
            min: [bounds.min.x, bounds.min.y],
            inv: 1.0 / radius,
            size: radius,
            cols,
            rows,
            heads: vec![NONE; cols * rows],
            next: Vec::with_capacity(capacity),
            points: Vec::with_capacity(capacity),
        })
    }

    /// Adds node `id` (ids arrive in order 0, 1, 2, …).
    pub(crate) fn insert(&mut self, id: u32, p: &Point) {
        match self {
            NodeIndex::Buckets(b) => {
                let cell = b.bucket_of(p);
                b.next.push(b.heads[cell]);
                b.heads[cell] = id;
                b.points.push([p.x, p.y]);
                // Keep buckets small as the tree densifies: halve them (an O(n) rebuild,
                // amortised like a growing vector) once they average PER_BUCKET nodes.
                if b.points.len() > PER_BUCKET * b.heads.len() && 4 * b.heads.len() <= MAX_BUCKETS {
                    b.split();
                }
            }
            NodeIndex::RTree(t) => t.insert(Entry::new([p.x, p.y], id)),
        }
    }

    /// The node closest to `p` (lowest id among equals); `None` when empty.
    pub(crate) fn nearest(&self, p: &Point) -> Option<u32> {
        match self {
            NodeIndex::Buckets(b) => b.nearest(p),
            NodeIndex::RTree(t) => {
                let mut it = t.nearest_neighbor_iter_with_distance_2([p.x, p.y]);
                let (first, d) = it.next()?;
                let mut best = first.data;
                for (e, d2) in it {
                    if d2 > d {
                        break;
                    }
                    best = best.min(e.data);
                }
                Some(best)
            }
        }
    }

    /// Nodes within `r` of `p` (`r` at most the radius the index was built with), by id.
    pub(crate) fn near(&self, p: &Point, r: f64, out: &mut Vec<u32>) {
        out.clear();
        match self {
            NodeIndex::Buckets(b) => b.near(p, r, out),
            NodeIndex::RTree(t) => {
                out.extend(t.locate_within_distance([p.x, p.y], r * r).map(|e| e.data))
            }
        }
        out.sort_unstable();
    }
}

impl Buckets {
    /// Halves the bucket size and re-files every node.
    fn split(&mut self) {
        self.size /= 2.0;
        self.inv *= 2.0;
        self.cols *= 2;
        self.rows *= 2;
        self.heads = vec![NONE; self.cols * self.rows];
        for (id, q) in self.points.iter().enumerate() {
            let cell = self.coord(q[1], self.min[1], self.rows) * self.cols
                + self.coord(q[0], self.min[0], self.cols);
            self.next[id] = self.heads[cell];
            self.heads[cell] = id as u32;
        }
    }

    fn coord(&self, v: f64, min: f64, n: usize) -> usize {
        let k = ((v - min) * self.inv).floor();
        if k <= 0.0 { 0 } else { (k as usize).min(n - 1) }
    }

    fn bucket_of(&self, p: &Point) -> usize {
        self.coord(p.y, self.min[1], self.rows) * self.cols
            + self.coord(p.x, self.min[0], self.cols)
    }

    fn near(&self, p: &Point, r: f64, out: &mut Vec<u32>) {
        let r2 = r * r;
        let (c0, c1) = (
            self.coord(p.x - r, self.min[0], self.cols),
            self.coord(p.x + r, self.min[0], self.cols),
        );
        let (r0, r1) = (
            self.coord(p.y - r, self.min[1], self.rows),
            self.coord(p.y + r, self.min[1], self.rows),
        );
        for row in r0..=r1 {
            for col in c0..=c1 {
                let mut id = self.heads[row * self.cols + col];
                while id != NONE {
                    let q = self.points[id as usize];
                    let (dx, dy) = (q[0] - p.x, q[1] - p.y);
                    if dx * dx + dy * dy <= r2 {
                        out.push(id);
                    }
                    id = self.next[id as usize];
                }
            }
        }
    }

    fn nearest(&self, p: &Point) -> Option<u32> {
        if self.points.is_empty() {
            return None;
        }
        // A young tree is sparse: its nearest node is many empty rings away, and reading
        // its few contiguous points is cheaper than walking those rings.
        if self.points.len() <= LINEAR_NEAREST {
            let mut best = (f64::INFINITY, 0u32);
            for (id, q) in self.points.iter().enumerate() {
                let (dx, dy) = (q[0] - p.x, q[1] - p.y);
                let d2 = dx * dx + dy * dy;
                if d2 < best.0 {
                    best = (d2, id as u32);
                }
            }
            return Some(best.1);
        }
        let (bc, br) = (
            self.coord(p.x, self.min[0], self.cols),
            self.coord(p.y, self.min[1], self.rows),
        );
        let mut best: Option<(f64, u32)> = None;
        let max_ring = self.cols.max(self.rows);
        for ring in 0..=max_ring {
            // Every node in ring `ring + 1` or beyond is at least `ring · size` away.
            if let Some((d2, _)) = best {
                let reach = ring as f64 * self.size - self.size;
                if reach > 0.0 && reach * reach > d2 {
                    break;
                }
            }
            let (r0, r1) = (br as isize - ring as isize, br as isize + ring as isize);
            let (c0, c1) = (bc as isize - ring as isize, bc as isize + ring as isize);
            for row in r0..=r1 {
                if row < 0 || row >= self.rows as isize {
                    continue;
                }
                let edge_row = row == r0 || row == r1;
                let mut col = c0;
                while col <= c1 {
                    if col >= 0 && col < self.cols as isize {
                        let mut id = self.heads[row as usize * self.cols + col as usize];
                        while id != NONE {
                            let q = self.points[id as usize];
                            let (dx, dy) = (q[0] - p.x, q[1] - p.y);
                            let d2 = dx * dx + dy * dy;
                            let better = match best {
                                None => true,
                                Some((bd, bid)) => d2 < bd || (d2 == bd && id < bid),
                            };
                            if better {
                                best = Some((d2, id));
                            }
                            id = self.next[id as usize];
                        }
                    }
                    // Inner rows only need the ring's two end columns.
                    col = if edge_row || col == c1 { col + 1 } else { c1 };
                }
            }
        }
        best.map(|(_, id)| id)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::SeededRng;

    /// Both index kinds against a linear scan, on random points including exact ties.
    #[test]
    fn buckets_and_rtree_agree_with_a_linear_scan() {
        let bounds = Bounds::new(Point::new(-0.5, -0.5), Point::new(99.5, 59.5)).unwrap();
        let mut rng = SeededRng::new(5);
        let mut buckets = NodeIndex::new(&bounds, 7.0, 0);
        let mut tree = NodeIndex::RTree(Box::new(RTree::new()));
        assert!(matches!(buckets, NodeIndex::Buckets(_)));
        let mut points = Vec::new();
        let (mut a, mut b) = (Vec::new(), Vec::new());
        for id in 0..600u32 {
            // Half the points on the integer lattice, so distance ties happen.
            let p = if id % 2 == 0 {
                Point::new(rng.index(100) as f64 - 0.5 + 0.5, rng.index(60) as f64)
            } else {
                Point::new(rng.uniform(-0.5, 99.5), rng.uniform(-0.5, 59.5))
            };
            buckets.insert(id, &p);
            tree.insert(id, &p);
            points.push(p);
            for _ in 0..3 {
                let q = if rng.chance(0.5) {
                    Point::new(rng.index(100) as f64, rng.index(60) as f64)
                } else {
                    Point::new(rng.uniform(-0.5, 99.5), rng.uniform(-0.5, 59.5))
                };
                let expected = (0..points.len() as u32)
                    .min_by(|&i, &j| {
                        let (di, dj) = (
                            (points[i as usize] - q).norm_squared(),
                            (points[j as usize] - q).norm_squared(),
                        );
                        di.total_cmp(&dj).then(i.cmp(&j))
                    })
                    .unwrap();
                assert_eq!(buckets.nearest(&q), Some(expected));
                assert_eq!(tree.nearest(&q), Some(expected));
                let r = rng.uniform(0.0, 7.0);
                let mut want: Vec<u32> = (0..points.len() as u32)
                    .filter(|&i| (points[i as usize] - q).norm_squared() <= r * r)
                    .collect();
                want.sort_unstable();
                buckets.near(&q, r, &mut a);
                tree.near(&q, r, &mut b);
                assert_eq!(a, want);
                assert_eq!(b, want);
            }
        }
    }

    #[test]
    fn huge_bounds_use_the_rtree() {
        let bounds = Bounds::new(Point::new(0.0, 0.0), Point::new(1e9, 1e9)).unwrap();
        let mut idx = NodeIndex::new(&bounds, 1.0, 0);
        assert!(matches!(idx, NodeIndex::RTree(_)));
        assert_eq!(idx.nearest(&Point::new(1.0, 1.0)), None);
        idx.insert(0, &Point::new(5.0, 5.0));
        assert_eq!(idx.nearest(&Point::new(1.0, 1.0)), Some(0));
    }
}

//! The corner sets the Convex-Neural sampler draws from (paper §3.6.1).
use crate::Cell;
use cnrrt_core::{Point, Problem};
use parry2d::math::Vector2;
use robust::{Coord, orient2d};

fn orient(a: &Point, b: &Point, c: &Point) -> f64 {
    orient2d(
        Coord { x: a.x, y: a.y },
        Coord { x: b.x, y: b.y },
        Coord { x: c.x, y: c.y },
    )
}

/// The closed convex hull of a finite point set, with exact membership.
///
/// Vertices are in counter-clockwise order (in a y-up frame; the grid's y points down,
/// docs/conventions.md "Coordinates", so they appear clockwise on screen), with no three
/// collinear. Fewer than three non-collinear input points give a degenerate hull: one vertex
/// (a point) or two (a segment), and [`contains`](Self::contains) then means "on that point
/// or segment".
///
/// ```
/// use cnrrt_core::Point;
/// use cnrrt_corners::ConvexHull;
/// let pts = [Point::new(0.0, 0.0), Point::new(4.0, 0.0), Point::new(0.0, 4.0), Point::new(1.0, 1.0)];
/// let hull = ConvexHull::new(&pts);
/// assert_eq!(hull.vertices().len(), 3);
/// assert!(hull.contains(&Point::new(2.0, 2.0)));  // on an edge: the hull is closed
/// assert!(!hull.contains(&Point::new(2.0, 2.1)));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct ConvexHull {
    vertices: Vec<Point>,
}

impl ConvexHull {
    /// The hull of `points` (non-finite points are ignored; an empty set gives an empty hull
    /// that contains nothing).
    ///
    /// parry2d's quickhull picks the vertices; because it works in `f32`, its answer is
    /// checked with exact predicates on the original `f64` points (strictly convex, every
    /// point inside) and replaced by an exact monotone chain when the check fails.
    pub fn new(points: &[Point]) -> Self {
        let mut pts: Vec<Point> = points
            .iter()
            .copied()
            .filter(|p| p.x.is_finite() && p.y.is_finite())
            .collect();
        pts.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
        pts.dedup();
        if let Some(hull) = parry_hull(&pts) {
            return hull;
        }
        Self {
            vertices: monotone_chain(&pts),
        }
    }

    /// The vertices, counter-clockwise in a y-up frame.
    pub fn vertices(&self) -> &[Point] {
        &self.vertices
    }

    /// Whether `p` lies in the closed hull (boundary included), decided exactly.
    pub fn contains(&self, p: &Point) -> bool {
        let v = &self.vertices;
        match v.len() {
            0 => false,
            1 => v[0] == *p,
            2 => on_segment(&v[0], &v[1], p),
            n => (0..n).all(|i| orient(&v[i], &v[(i + 1) % n], p) >= 0.0),
        }
    }

    /// The enclosed area (0 for a degenerate hull).
    pub fn area(&self) -> f64 {
        let v = &self.vertices;
        let n = v.len();
        if n < 3 {
            return 0.0;
        }
        0.5 * (0..n)
            .map(|i| {
                let (a, b) = (v[i], v[(i + 1) % n]);
                a.x * b.y - b.x * a.y
            })
            .sum::<f64>()
    }

    /// Whether the hull has no interior (fewer than three vertices).
    pub fn is_degenerate(&self) -> bool {
        self.vertices.len() < 3
    }

    /// Whether `vertices` is a strictly convex counter-clockwise polygon containing `points`.
    fn is_exact_hull_of(vertices: &[Point], points: &[Point]) -> bool {
        let n = vertices.len();
        if n < 3 {
            return false;
        }
        let convex = (0..n)
            .all(|i| orient(&vertices[i], &vertices[(i + 1) % n], &vertices[(i + 2) % n]) > 0.0);
        let hull = Self {
            vertices: vertices.to_vec(),
        };
        convex && points.iter().all(|p| hull.contains(p))
    }
}

fn on_segment(a: &Point, b: &Point, p: &Point) -> bool {
    orient(a, b, p) == 0.0
        && p.x >= a.x.min(b.x)
        && p.x <= a.x.max(b.x)
        && p.y >= a.y.min(b.y)
        && p.y <= a.y.max(b.y)
}

/// parry2d's hull of sorted, distinct `pts`, when the input is not degenerate in `f32` and
/// the answer passes the exact check.
fn parry_hull(pts: &[Point]) -> Option<ConvexHull> {
    if pts.len() < 3 {
        return None;
    }
    let narrow: Vec<Vector2> = pts
        .iter()
        .map(|p| Vector2::new(p.x as f32, p.y as f32))
        .collect();
    // parry asserts on a cloud with one distinct point; and a collinear cloud has no polygon.
    let first = narrow[0];
    if narrow.iter().all(|q| *q == first) {
        return None;
    }
    let (a, b) = (pts[0], pts[pts.len() - 1]);
    if pts.iter().all(|p| orient(&a, &b, p) == 0.0) {
        return None;
    }
    let idx = parry2d::transformation::convex_hull_idx(&narrow);
    let vertices: Vec<Point> = idx
        .into_iter()
        .filter_map(|i| pts.get(i).copied())
        .collect();
    ConvexHull::is_exact_hull_of(&vertices, pts).then_some(ConvexHull { vertices })
}

/// Andrew's monotone chain on sorted, distinct points with exact orientation; collinear
/// points are dropped.
fn monotone_chain(pts: &[Point]) -> Vec<Point> {
    if pts.len() <= 2 {
        return pts.to_vec();
    }
    let mut hull: Vec<Point> = Vec::with_capacity(2 * pts.len());
    for pass in 0..2 {
        let start = hull.len();
        let ordered: Box<dyn Iterator<Item = &Point>> = if pass == 0 {
            Box::new(pts.iter())
        } else {
            Box::new(pts.iter().rev())
        };
        for p in ordered {
            while hull.len() >= start + 2
                && orient(&hull[hull.len() - 2], &hull[hull.len() - 1], p) <= 0.0
            {
                hull.pop();
            }
            hull.push(*p);
        }
        hull.pop(); // the last point starts the other chain
    }
    if hull.len() == 2 && hull[0] == hull[1] {
        hull.pop();
    }
    hull
}

/// The three corner sets of Convex-Neural RRT* (paper §3.6.1) and the hull that separates
/// them. Every corner is in exactly one set.
#[derive(Clone, Debug, PartialEq)]
pub struct CornerPartition {
    /// `C_p`: corners inside the predicted mask.
    pub predicted: Vec<Point>,
    /// `C_ri`: the other corners inside the closed hull `H_c`.
    pub inside: Vec<Point>,
    /// `C_ro`: the corners outside `H_c`.
    pub outside: Vec<Point>,
    /// `H_c`: the convex hull of `C_p ∪ {start, goal}`.
    pub hull: ConvexHull,
}

/// Splits `corners` by a predicted mask into `C_p`, `C_ri` and `C_ro` around the hull
/// `H_c = hull(C_p ∪ {start, goal})`; `in_mask(cell)` says whether a corner lies in the
/// predicted region. Each set keeps the order of `corners`.
///
/// With fewer than two predicted corners the hull degenerates (two predicted corners
/// collinear with start and goal, too): with none it is the segment from start to goal, so
/// `C_ri` holds only corners exactly on that segment and nearly every corner is in `C_ro`.
/// The sampler, not the partition, decides what to draw when a set is empty (see
/// `docs/decisions.md`).
///
/// ```
/// use cnrrt_core::{Bounds, Point, Problem};
/// use cnrrt_corners::{partition_corners, Cell};
/// let corners = [Cell { row: 5, col: 5 }, Cell { row: 2, col: 8 }, Cell { row: 9, col: 1 }];
/// let bounds = Bounds::new(Point::new(-0.5, -0.5), Point::new(9.5, 9.5)).unwrap();
/// let problem = Problem::new(Point::new(0.0, 0.0), Point::new(9.0, 0.0), bounds).unwrap();
/// // The mask covers (2, 8): the hull is the triangle start, goal, (8, 2).
/// let parts = partition_corners(&corners, |c| c == Cell { row: 2, col: 8 }, &problem);
/// assert_eq!(parts.predicted, vec![Point::new(8.0, 2.0)]);
/// assert!(parts.inside.is_empty());
/// assert_eq!(parts.outside, vec![Point::new(5.0, 5.0), Point::new(1.0, 9.0)]);
/// ```
pub fn partition_corners(
    corners: &[Cell],
    mut in_mask: impl FnMut(Cell) -> bool,
    problem: &Problem,
) -> CornerPartition {
    let mut predicted = Vec::new();
    let mut rest = Vec::new();
    for &cell in corners {
        if in_mask(cell) {
            predicted.push(cell.point());
        } else {
            rest.push(cell.point());
        }
    }
    partition_points(predicted, rest, problem)
}

/// The partition for an already chosen predicted set: `H_c = hull(predicted ∪ {start, goal})`
/// splits `rest` into `C_ri` and `C_ro`. [`partition_corners`] calls it; so does the
/// robustness experiment after it perturbs the predicted corners (paper §4.5).
///
/// ```
/// use cnrrt_core::{Bounds, Point, Problem};
/// use cnrrt_corners::partition_points;
/// let bounds = Bounds::new(Point::new(-0.5, -0.5), Point::new(9.5, 9.5)).unwrap();
/// let problem = Problem::new(Point::new(0.0, 0.0), Point::new(9.0, 0.0), bounds).unwrap();
/// let parts = partition_points(vec![Point::new(4.0, 6.0)], vec![Point::new(4.0, 2.0), Point::new(4.0, 8.0)], &problem);
/// assert_eq!(parts.inside, vec![Point::new(4.0, 2.0)]);
/// assert_eq!(parts.outside, vec![Point::new(4.0, 8.0)]);
/// ```
pub fn partition_points(
    predicted: Vec<Point>,
    rest: Vec<Point>,
    problem: &Problem,
) -> CornerPartition {
    let mut spanning = predicted.clone();
    spanning.push(problem.start);
    spanning.push(problem.goal);
    let hull = ConvexHull::new(&spanning);
    let (inside, outside) = rest.into_iter().partition(|p| hull.contains(p));
    CornerPartition {
        predicted,
        inside,
        outside,
        hull,
    }
}

impl From<CornerPartition> for cnrrt_core::CornerSets {
    /// The point sets the Convex-Neural sampler ([`cnrrt_core::ConvexHybrid`]) draws from.
    fn from(p: CornerPartition) -> Self {
        cnrrt_core::CornerSets {
            predicted: p.predicted,
            inside: p.inside,
            outside: p.outside,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    #[test]
    fn degenerate_hulls() {
        assert!(ConvexHull::new(&[]).vertices().is_empty());
        assert!(!ConvexHull::new(&[]).contains(&p(0.0, 0.0)));
        let one = ConvexHull::new(&[p(1.0, 1.0), p(1.0, 1.0)]);
        assert_eq!(one.vertices(), &[p(1.0, 1.0)]);
        assert!(one.contains(&p(1.0, 1.0)) && !one.contains(&p(1.0, 1.5)));
        let seg = ConvexHull::new(&[p(0.0, 0.0), p(2.0, 2.0), p(1.0, 1.0), p(4.0, 4.0)]);
        assert_eq!(seg.vertices().len(), 2);
        assert!(seg.contains(&p(3.0, 3.0)));
        assert!(!seg.contains(&p(5.0, 5.0)));
        assert!(!seg.contains(&p(1.0, 1.0 + 1e-12)));
        assert!(seg.is_degenerate());
    }

    #[test]
    fn square_with_collinear_and_interior_points() {
        let pts = [
            p(0.0, 0.0),
            p(2.0, 0.0),
            p(4.0, 0.0),
            p(4.0, 4.0),
            p(0.0, 4.0),
            p(1.0, 3.0),
        ];
        let hull = ConvexHull::new(&pts);
        assert_eq!(hull.vertices().len(), 4);
        assert_eq!(hull.area(), 16.0);
        assert!(pts.iter().all(|q| hull.contains(q)));
    }

    #[test]
    fn monotone_chain_agrees_with_parry_path() {
        let pts = [
            p(0.0, 0.0),
            p(5.0, 1.0),
            p(3.0, 7.0),
            p(-1.0, 4.0),
            p(2.0, 2.0),
        ];
        let mut sorted = pts.to_vec();
        sorted.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
        let exact = monotone_chain(&sorted);
        let hull = ConvexHull::new(&pts);
        assert_eq!(hull.vertices().len(), exact.len());
        assert!(exact.iter().all(|v| hull.vertices().contains(v)));
        assert!((hull.area() - ConvexHull { vertices: exact }.area()).abs() < 1e-12);
    }
}

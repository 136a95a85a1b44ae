use crate::Point;

/// The one question every planner asks of the world: is a point, or a straight motion, valid?
///
/// Implemented by `cnrrt_grid::OccupancyGrid` for grid maps; implement it for analytic shapes or
/// your own costmap and every planner in the workspace plans on it.
///
/// ```
/// use cnrrt_core::{Point, Validity};
/// /// Free everywhere except the disc of radius 1 around the origin.
/// struct NoDisc;
/// impl Validity for NoDisc {
///     fn is_valid_point(&self, p: &Point) -> bool { p.coords.norm() > 1.0 }
///     fn is_valid_segment(&self, a: &Point, b: &Point) -> bool {
///         // distance from the origin to the segment
///         let ab = b - a;
///         let t = (-(a.coords.dot(&ab)) / ab.norm_squared().max(f64::MIN_POSITIVE)).clamp(0.0, 1.0);
///         (a.coords + ab * t).norm() > 1.0
///     }
/// }
/// assert!(NoDisc.is_valid_segment(&Point::new(-2.0, 2.0), &Point::new(2.0, 2.0)));
/// assert!(!NoDisc.is_valid_segment(&Point::new(-2.0, 0.0), &Point::new(2.0, 0.0)));
/// ```
pub trait Validity {
    /// Whether `p` is a valid (collision-free, in-bounds) configuration.
    fn is_valid_point(&self, p: &Point) -> bool;

    /// Whether the straight motion from `a` to `b` is valid, endpoints included.
    fn is_valid_segment(&self, a: &Point, b: &Point) -> bool;

    /// Whether every consecutive segment of `path` is valid (a single point counts as a
    /// degenerate path; an empty path is not valid).
    fn is_valid_path(&self, path: &[Point]) -> bool {
        match path {
            [] => false,
            [p] => self.is_valid_point(p),
            _ => path.windows(2).all(|w| self.is_valid_segment(&w[0], &w[1])),
        }
    }
}

impl<T: Validity + ?Sized> Validity for &T {
    fn is_valid_point(&self, p: &Point) -> bool {
        (**self).is_valid_point(p)
    }
    fn is_valid_segment(&self, a: &Point, b: &Point) -> bool {
        (**self).is_valid_segment(a, b)
    }
}

impl<T: Validity + ?Sized> Validity for Box<T> {
    fn is_valid_point(&self, p: &Point) -> bool {
        (**self).is_valid_point(p)
    }
    fn is_valid_segment(&self, a: &Point, b: &Point) -> bool {
        (**self).is_valid_segment(a, b)
    }
}

impl<T: Validity + ?Sized> Validity for std::sync::Arc<T> {
    fn is_valid_point(&self, p: &Point) -> bool {
        (**self).is_valid_point(p)
    }
    fn is_valid_segment(&self, a: &Point, b: &Point) -> bool {
        (**self).is_valid_segment(a, b)
    }
}

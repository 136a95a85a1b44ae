use thiserror::Error;

/// A point in the plane, `x` along columns and `y` along rows for grid maps
/// (docs/conventions.md "Coordinates").
pub type Point = nalgebra::Point2<f64>;

/// An axis-aligned rectangle `[min.x, max.x) × [min.y, max.y)` that bounds the planning space.
///
/// Samplers draw from it; it says nothing about obstacles (that is [`crate::Validity`]'s job).
///
/// ```
/// use cnrrt_core::{Bounds, Point};
/// let b = Bounds::new(Point::new(-0.5, -0.5), Point::new(9.5, 4.5)).unwrap();
/// assert_eq!(b.width(), 10.0);
/// assert!(b.contains(&Point::new(0.0, 0.0)));
/// assert!(!b.contains(&Point::new(9.5, 0.0)));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Bounds {
    /// The lowest corner (inclusive).
    pub min: Point,
    /// The highest corner (exclusive).
    pub max: Point,
}

impl Bounds {
    /// Builds bounds, refusing non-finite corners and empty extents.
    pub fn new(min: Point, max: Point) -> Result<Self, ProblemError> {
        let finite =
            min.x.is_finite() && min.y.is_finite() && max.x.is_finite() && max.y.is_finite();
        if !finite || min.x >= max.x || min.y >= max.y {
            return Err(ProblemError::InvalidBounds {
                min: [min.x, min.y],
                max: [max.x, max.y],
            });
        }
        Ok(Self { min, max })
    }

    /// Extent along `x`.
    pub fn width(&self) -> f64 {
        self.max.x - self.min.x
    }

    /// Extent along `y`.
    pub fn height(&self) -> f64 {
        self.max.y - self.min.y
    }

    /// Whether `p` lies in the half-open rectangle.
    pub fn contains(&self, p: &Point) -> bool {
        p.x >= self.min.x && p.x < self.max.x && p.y >= self.min.y && p.y < self.max.y
    }
}

/// A single-query planning problem: go from `start` to `goal` inside `bounds`.
///
/// ```
/// use cnrrt_core::{Bounds, Point, Problem};
/// let bounds = Bounds::new(Point::new(0.0, 0.0), Point::new(10.0, 10.0)).unwrap();
/// let p = Problem::new(Point::new(1.0, 1.0), Point::new(9.0, 9.0), bounds).unwrap();
/// assert!((p.straight_line_distance() - 8.0 * 2f64.sqrt()).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Problem {
    /// Where the path begins (its first point, exactly).
    pub start: Point,
    /// Where the path ends (its last point, exactly).
    pub goal: Point,
    /// The region samplers draw from.
    pub bounds: Bounds,
}

impl Problem {
    /// Builds a problem, refusing non-finite coordinates and endpoints outside the bounds.
    ///
    /// Whether start and goal are *collision-free* is a question for the validity checker and
    /// is asked by the planners.
    pub fn new(start: Point, goal: Point, bounds: Bounds) -> Result<Self, ProblemError> {
        for (which, p) in [("start", start), ("goal", goal)] {
            if !(p.x.is_finite() && p.y.is_finite()) {
                return Err(ProblemError::NonFinite {
                    which,
                    point: [p.x, p.y],
                });
            }
            if !bounds.contains(&p) {
                return Err(ProblemError::OutOfBounds {
                    which,
                    point: [p.x, p.y],
                    min: [bounds.min.x, bounds.min.y],
                    max: [bounds.max.x, bounds.max.y],
                });
            }
        }
        Ok(Self {
            start,
            goal,
            bounds,
        })
    }

    /// Checks that start and goal are valid points of `validity`: the first that is not is
    /// [`ProblemError::InCollision`], naming it.
    ///
    /// ```
    /// use cnrrt_core::{Bounds, Point, Problem, Validity};
    /// struct LeftHalf;
    /// impl Validity for LeftHalf {
    ///     fn is_valid_point(&self, p: &Point) -> bool { p.x < 5.0 }
    ///     fn is_valid_segment(&self, a: &Point, b: &Point) -> bool { a.x < 5.0 && b.x < 5.0 }
    /// }
    /// let b = Bounds::new(Point::new(0.0, 0.0), Point::new(10.0, 10.0)).unwrap();
    /// let p = Problem::new(Point::new(1.0, 1.0), Point::new(8.0, 1.0), b).unwrap();
    /// assert!(p.check_valid(&LeftHalf).unwrap_err().to_string().contains("goal"));
    /// ```
    pub fn check_valid<V: crate::Validity + ?Sized>(
        &self,
        validity: &V,
    ) -> Result<(), ProblemError> {
        for (which, p) in [("start", self.start), ("goal", self.goal)] {
            if !validity.is_valid_point(&p) {
                return Err(ProblemError::InCollision {
                    which,
                    point: [p.x, p.y],
                });
            }
        }
        Ok(())
    }

    /// Euclidean distance from start to goal: a lower bound on every path's length.
    pub fn straight_line_distance(&self) -> f64 {
        nalgebra::distance(&self.start, &self.goal)
    }
}

/// A problem that cannot be posed.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum ProblemError {
    /// The bounds are empty or not finite: pass `min < max` on both axes.
    #[error(
        "bounds min {min:?} max {max:?} are empty or not finite; expected finite min < max on both axes"
    )]
    InvalidBounds {
        /// The lower corner given.
        min: [f64; 2],
        /// The upper corner given.
        max: [f64; 2],
    },
    /// A coordinate is NaN or infinite: pass finite numbers.
    #[error("{which} {point:?} is not finite; expected finite x,y")]
    NonFinite {
        /// `"start"` or `"goal"`.
        which: &'static str,
        /// The point given.
        point: [f64; 2],
    },
    /// An endpoint lies outside the bounds: move it inside the map.
    #[error(
        "{which} {point:?} lies outside the map [{min:?}, {max:?}); expected a point inside it"
    )]
    OutOfBounds {
        /// `"start"` or `"goal"`.
        which: &'static str,
        /// The point given.
        point: [f64; 2],
        /// The lower corner of the bounds.
        min: [f64; 2],
        /// The upper corner of the bounds.
        max: [f64; 2],
    },
    /// An endpoint is in collision: move it to free space.
    #[error(
        "{which} {point:?} is in an occupied cell (an obstacle, or its safety margin on an inflated grid); expected a free point"
    )]
    InCollision {
        /// `"start"` or `"goal"`.
        which: &'static str,
        /// The point given.
        point: [f64; 2],
    },
    /// An endpoint is free on the map as given but within the safety margin of an obstacle:
    /// move it farther from obstacles or plan with a smaller margin.
    #[error(
        "{which} {point:?} lies inside the safety margin ({margin} cells) of an obstacle; expected a point farther from obstacles, or a smaller margin"
    )]
    InMargin {
        /// `"start"` or `"goal"`.
        which: &'static str,
        /// The point given.
        point: [f64; 2],
        /// The margin in cells.
        margin: f64,
    },
}

//! A map made ready once for many queries: the inflated grid, its convex corners and LTA*'s
//! per-map structures, shared by every planner and every thread.
use crate::PlanError;
use crate::core::{Point, Problem, ProblemError, Validity};
use crate::corners::Cell;
use crate::grid::OccupancyGrid;
use crate::lta::PreparedLta;
use std::time::{Duration, Instant};

/// A start and a goal in the coordinates of docs/conventions.md (`x` along the columns, `y`
/// along the rows, in cells). [`PreparedMap::problem`] checks it against a map.
///
/// ```
/// use cnrrt::{Query, core::Point};
/// let q = Query::new(Point::new(1.0, 2.0), Point::new(30.0, 4.0));
/// assert_eq!(Query::from_xy([1.0, 2.0], [30.0, 4.0]), q);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Query {
    /// Where the path starts.
    pub start: Point,
    /// Where the path ends.
    pub goal: Point,
}

impl Query {
    /// A query from `start` to `goal`.
    pub fn new(start: Point, goal: Point) -> Self {
        Self { start, goal }
    }

    /// A query from `[x, y]` pairs, as files and the command line write points.
    pub fn from_xy(start: [f64; 2], goal: [f64; 2]) -> Self {
        Self::new(Point::new(start[0], start[1]), Point::new(goal[0], goal[1]))
    }
}

/// A map prepared for planning: the raw grid, the planning grid (the raw grid inflated by the
/// margin), its convex corners and LTA*'s per-map structures, built once by
/// [`PreparedMap::new`]. Every planner answers queries on it through [`PreparedMap::plan`], so
/// a robot that plans again and again on one map pays for inflation and corner extraction
/// once. It is `Send + Sync`: one prepared map serves many threads.
///
/// ```
/// use cnrrt::{Guidance, PlanOptions, PlannerKind, PreparedMap, Query, grid::OccupancyGrid};
/// let raw = OccupancyGrid::from_fn(60, 40, |r, c| (25..35).contains(&c) && r < 30).unwrap();
/// let map = PreparedMap::new(raw, 1.0).unwrap();
/// let query = Query::from_xy([5.0, 5.0], [55.0, 5.0]);
/// let plan = map.plan(PlannerKind::LtaStar, &query, Guidance::None, &PlanOptions::default()).unwrap();
/// assert!(plan.solution.is_success());
/// assert!(!map.corners().is_empty() && map.prepare_time() > std::time::Duration::ZERO);
/// ```
#[derive(Debug)]
pub struct PreparedMap {
    raw: OccupancyGrid,
    margin: f64,
    lta: PreparedLta,
    prepare_time: Duration,
}

const _: () = {
    const fn shared<T: Send + Sync>() {}
    shared::<PreparedMap>();
};

/// How much of a map [`PreparedMap::with_preparation`] prepares.
///
/// ```
/// use cnrrt::{Preparation, PreparedMap, grid::OccupancyGrid};
/// assert_eq!(Preparation::default(), Preparation::Full);
/// let raw = OccupancyGrid::from_fn(40, 30, |r, c| (15..25).contains(&c) && r < 20).unwrap();
/// let light = PreparedMap::with_preparation(raw.clone(), 1.0, Preparation::Light).unwrap();
/// assert_eq!(light.lta().edge_count(), 0);
/// assert!(PreparedMap::new(raw, 1.0).unwrap().lta().edge_count() > 0);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Preparation {
    /// Everything worth reusing, LTA*'s corner visibility graph and landmark distances
    /// included: for a map that answers many queries (its cost is quadratic in the corners,
    /// about 16 ms on a 224² fixture and 1.7 s on a 1024² street map; docs/decisions.md).
    #[default]
    Full,
    /// The inflated grid and the corners only; LTA* then runs its one-shot search on them.
    /// For one query or a handful (`cnrrt plan`): the same answers, no quadratic step.
    Light,
}

impl PreparedMap {
    /// Inflates `raw` by `margin` cells (`r_c`), extracts the convex corners and prepares
    /// LTA* fully ([`Preparation::Full`]). A margin that is negative or not finite is a
    /// [`PlanError::Grid`].
    pub fn new(raw: OccupancyGrid, margin: f64) -> Result<Self, PlanError> {
        Self::with_preparation(raw, margin, Preparation::Full)
    }

    /// [`PreparedMap::new`], preparing as much as `preparation` says.
    pub fn with_preparation(
        raw: OccupancyGrid,
        margin: f64,
        preparation: Preparation,
    ) -> Result<Self, PlanError> {
        let started = Instant::now();
        let planning = raw.inflate(margin)?;
        let lta = match preparation {
            Preparation::Full => PreparedLta::new(planning),
            Preparation::Light => PreparedLta::without_graph(planning),
        };
        Ok(Self {
            raw,
            margin,
            lta,
            prepare_time: started.elapsed(),
        })
    }

    /// The map as loaded.
    pub fn raw(&self) -> &OccupancyGrid {
        &self.raw
    }

    /// The raw map inflated by the margin: the grid every planner checks against.
    pub fn planning(&self) -> &OccupancyGrid {
        self.lta.grid()
    }

    /// The safety margin `r_c` in cells.
    pub fn margin(&self) -> f64 {
        self.margin
    }

    /// The convex corners of [`PreparedMap::planning`] (the 3×3 rule of docs/conventions.md).
    pub fn corners(&self) -> &[Cell] {
        self.lta.corners()
    }

    /// Whether a valid path can join `problem`'s start and goal on the planning grid: both
    /// points valid and their cells joined through free cells
    /// ([`crate::grid::grid_steps`]; exact under the validity rule, see
    /// [`crate::grid::Regions`]). Tens of microseconds on a 224² map when they are joined;
    /// when they are not, one pass over the start's free region.
    ///
    /// ```
    /// use cnrrt::{PreparedMap, Query, grid::OccupancyGrid};
    /// let map = PreparedMap::new(OccupancyGrid::from_ascii("..#..\n..#..").unwrap(), 0.0).unwrap();
    /// let across = map.problem(&Query::from_xy([0.0, 0.0], [4.0, 1.0])).unwrap();
    /// let beside = map.problem(&Query::from_xy([0.0, 0.0], [1.0, 1.0])).unwrap();
    /// assert!(!map.reaches(&across) && map.reaches(&beside));
    /// ```
    pub fn reaches(&self, problem: &Problem) -> bool {
        crate::profile::walk_steps(self.planning(), problem).is_some()
    }

    /// LTA*'s per-map structures ([`PreparedLta::search`] answers a [`Problem`] directly).
    pub fn lta(&self) -> &PreparedLta {
        &self.lta
    }

    /// How long [`PreparedMap::new`] took: inflation, corners and LTA*'s preparation.
    pub fn prepare_time(&self) -> Duration {
        self.prepare_time
    }

    /// `query` checked on this map: start and goal finite, inside the map and free on the
    /// planning grid. A point free on the raw map but not on the planning grid is reported
    /// as lying in the margin, so the caller knows to move it or lower the margin.
    ///
    /// ```
    /// use cnrrt::{PreparedMap, Query, grid::OccupancyGrid};
    /// let raw = OccupancyGrid::from_ascii("......\n..##..\n......").unwrap();
    /// let map = PreparedMap::new(raw, 0.0).unwrap();
    /// assert!(map.problem(&Query::from_xy([0.0, 1.0], [5.0, 1.0])).is_ok());
    /// assert!(map.problem(&Query::from_xy([2.0, 1.0], [5.0, 1.0])).is_err()); // on the wall
    /// ```
    pub fn problem(&self, query: &Query) -> Result<Problem, PlanError> {
        let planning = self.planning();
        let problem = Problem::new(query.start, query.goal, planning.bounds())?;
        problem.check_valid(&self.raw)?;
        for (which, p) in [("start", query.start), ("goal", query.goal)] {
            if !planning.is_valid_point(&p) {
                return Err(ProblemError::InMargin {
                    which,
                    point: [p.x, p.y],
                    margin: self.margin,
                }
                .into());
            }
        }
        Ok(problem)
    }
}

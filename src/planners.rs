//! One call from a map to a path: pick a planner by name, give it the query (and, for the
//! learned planners, a predicted region), get the common [`Solution`].
use crate::core::{
    ConfigError, ConvexHybrid, CornerSets, Informed, Neural, NeuralInformed, Point, Problem,
    ProblemError, RrtStar, RrtStarConfig, Solution, Uniform,
};
use crate::corners::{convex_corners, partition_corners};
use crate::grid::{GridError, Mask, OccupancyGrid};
use std::fmt;
use std::str::FromStr;
use std::time::Instant;

/// The planners of the paper (and Informed RRT*), by their SPEC names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum PlannerKind {
    /// Classical RRT* (uniform sampling).
    RrtStar,
    /// Informed RRT* (Gammell et al.): uniform in the informed ellipse once solved.
    InformedRrtStar,
    /// Neural RRT*: predicted path region with probability α, else uniform.
    NeuralRrtStar,
    /// Neural Informed RRT*: Neural RRT* restricted to the informed ellipse once solved.
    NeuralInformedRrtStar,
    /// Convex-Neural RRT*: corners only, by the paper's three-set rule, with early stop.
    ConvexNeuralRrtStar,
    /// LTA*: exact shortest path over convex corners.
    LtaStar,
}

impl PlannerKind {
    /// Every planner, in the paper's table order (plus Informed RRT* after RRT*).
    pub const ALL: [PlannerKind; 6] = [
        PlannerKind::RrtStar,
        PlannerKind::InformedRrtStar,
        PlannerKind::NeuralRrtStar,
        PlannerKind::NeuralInformedRrtStar,
        PlannerKind::ConvexNeuralRrtStar,
        PlannerKind::LtaStar,
    ];

    /// The SPEC name (`rrt-star`, `convex-neural-rrt-star`, …).
    pub fn name(self) -> &'static str {
        match self {
            PlannerKind::RrtStar => "rrt-star",
            PlannerKind::InformedRrtStar => "informed-rrt-star",
            PlannerKind::NeuralRrtStar => "neural-rrt-star",
            PlannerKind::NeuralInformedRrtStar => "neural-informed-rrt-star",
            PlannerKind::ConvexNeuralRrtStar => "convex-neural-rrt-star",
            PlannerKind::LtaStar => "lta-star",
        }
    }

    /// Whether the planner needs a predicted region.
    pub fn needs_prediction(self) -> bool {
        matches!(
            self,
            PlannerKind::NeuralRrtStar
                | PlannerKind::NeuralInformedRrtStar
                | PlannerKind::ConvexNeuralRrtStar
        )
    }

    /// The RRT* settings the paper uses for this planner (§4.1): [`RrtStarConfig::paper`],
    /// with the early stop for Convex-Neural RRT*.
    pub fn paper_config(self) -> RrtStarConfig {
        match self {
            PlannerKind::ConvexNeuralRrtStar => RrtStarConfig::paper_convex_neural(),
            _ => RrtStarConfig::paper(),
        }
    }
}

impl fmt::Display for PlannerKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for PlannerKind {
    type Err = PlanError;
    fn from_str(s: &str) -> Result<Self, PlanError> {
        PlannerKind::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| PlanError::UnknownPlanner(s.to_string()))
    }
}

/// Why a query could not be planned (an unreachable goal is not an error: it is a
/// [`Solution`] without a path).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PlanError {
    /// No planner has this name.
    #[error(
        "unknown planner {0:?}; expected one of rrt-star, informed-rrt-star, neural-rrt-star, neural-informed-rrt-star, convex-neural-rrt-star, lta-star"
    )]
    UnknownPlanner(String),
    /// Start or goal outside the map, not finite, or not valid on the planning grid.
    #[error(transparent)]
    Problem(#[from] ProblemError),
    /// A planner setting is out of range.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// The margin is unusable.
    #[error(transparent)]
    Grid(#[from] GridError),
    /// A learned planner was called without a predicted region.
    #[error("{0} needs a predicted region; pass a mask (or use the facade's predictor)")]
    MissingPrediction(PlannerKind),
    /// The predicted region's size differs from the map's.
    #[error(
        "mask is {mask_width}x{mask_height} but the map is {width}x{height}; expected the same size"
    )]
    MaskSize {
        /// Mask columns.
        mask_width: usize,
        /// Mask rows.
        mask_height: usize,
        /// Map columns.
        width: usize,
        /// Map rows.
        height: usize,
    },
    /// The planner is not built into this binary yet.
    #[error("{0} is not available in this build")]
    Unavailable(PlannerKind),
}

/// A planning query on a grid: the raw map, its planning grid (inflated by the margin) and
/// the start and goal, checked.
///
/// ```
/// use cnrrt::{Query, grid::OccupancyGrid, core::Point};
/// let raw = OccupancyGrid::from_ascii("......\n..##..\n......").unwrap();
/// let q = Query::new(raw, 0.0, Point::new(0.0, 1.0), Point::new(5.0, 1.0)).unwrap();
/// assert_eq!(q.problem.start, Point::new(0.0, 1.0));
/// assert!(Query::new(q.raw.clone(), 0.0, Point::new(2.0, 1.0), Point::new(5.0, 1.0)).is_err());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Query {
    /// The map as loaded.
    pub raw: OccupancyGrid,
    /// `raw` inflated by `margin`: the grid every planner checks against.
    pub planning: OccupancyGrid,
    /// Safety margin `r_c` in cells.
    pub margin: f64,
    /// Start, goal and bounds.
    pub problem: Problem,
}

impl Query {
    /// Inflates `raw` by `margin` and checks that start and goal are valid on the result.
    pub fn new(
        raw: OccupancyGrid,
        margin: f64,
        start: Point,
        goal: Point,
    ) -> Result<Self, PlanError> {
        let planning = raw.inflate(margin)?;
        let problem = Problem::new(start, goal, planning.bounds())?;
        problem.check_valid(&planning)?;
        Ok(Self {
            raw,
            planning,
            margin,
            problem,
        })
    }
}

/// Plans `query` with planner `kind`, settings `config`, and the stream of `seed`.
///
/// The learned planners take the predicted region `prediction` (the path-region mask for
/// Neural and Neural Informed RRT*, the waypoint-region mask for Convex-Neural RRT*); the
/// others ignore it. The returned [`Solution::elapsed`] covers the whole query after the map
/// is loaded and inflated: corner extraction, partition and sampler construction included.
///
/// ```
/// use cnrrt::{plan, PlannerKind, Query, grid::OccupancyGrid, core::Point};
/// let raw = OccupancyGrid::from_fn(60, 40, |r, c| (25..35).contains(&c) && r < 30).unwrap();
/// let q = Query::new(raw, 1.0, Point::new(5.0, 5.0), Point::new(55.0, 5.0)).unwrap();
/// let config = PlannerKind::RrtStar.paper_config();
/// let s = plan(PlannerKind::RrtStar, &q, None, &config, 1).unwrap();
/// assert!(s.is_success());
/// assert!(q.planning.is_valid_path(&s.path));
/// # use cnrrt::core::Validity;
/// ```
pub fn plan(
    kind: PlannerKind,
    query: &Query,
    prediction: Option<&Mask>,
    config: &RrtStarConfig,
    seed: u64,
) -> Result<Solution, PlanError> {
    let started = Instant::now();
    let planner = RrtStar::new(config.clone())?;
    let grid = &query.planning;
    let predicted_points = |mask: &Mask| -> Result<Vec<Point>, PlanError> {
        if !mask.fits(grid) {
            return Err(PlanError::MaskSize {
                mask_width: mask.width(),
                mask_height: mask.height(),
                width: grid.width(),
                height: grid.height(),
            });
        }
        // Only free cells are useful targets.
        Ok(mask
            .cells()
            .filter(|&(r, c)| grid.get(r, c) == Some(false))
            .map(|(r, c)| OccupancyGrid::cell_center(r, c))
            .collect())
    };
    let mut solution = match kind {
        PlannerKind::RrtStar => planner.plan(&query.problem, grid, &Uniform, seed)?,
        PlannerKind::InformedRrtStar => planner.plan(&query.problem, grid, &Informed, seed)?,
        PlannerKind::NeuralRrtStar => {
            let sampler = Neural::paper(predicted_points(
                prediction.ok_or(PlanError::MissingPrediction(kind))?,
            )?);
            planner.plan(&query.problem, grid, &sampler, seed)?
        }
        PlannerKind::NeuralInformedRrtStar => {
            let sampler = NeuralInformed::paper(predicted_points(
                prediction.ok_or(PlanError::MissingPrediction(kind))?,
            )?);
            planner.plan(&query.problem, grid, &sampler, seed)?
        }
        PlannerKind::ConvexNeuralRrtStar => {
            let mask = prediction.ok_or(PlanError::MissingPrediction(kind))?;
            predicted_points(mask)?; // size check
            let corners = convex_corners(grid);
            let parts = partition_corners(
                &corners,
                |c| mask.get(c.row, c.col) == Some(true),
                &query.problem,
            );
            let sampler = ConvexHybrid::paper(CornerSets::from(parts));
            planner.plan(&query.problem, grid, &sampler, seed)?
        }
        PlannerKind::LtaStar => cnrrt_lta::lta_star(grid, &query.problem)?.solution,
    };
    solution.elapsed = started.elapsed();
    Ok(solution)
}

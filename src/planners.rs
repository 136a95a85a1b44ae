//! One call from a map to a path: pick a planner by name, give it the query (and, for the
//! learned planners, a predicted region), get the common [`Solution`].
use crate::core::{
    ConfigError, ConvexHybrid, CornerSets, Informed, Jitter, Mixture, Neural, NeuralInformed,
    Point, Problem, ProblemError, Rescue, RrtStar, RrtStarConfig, Sampler, Solution, Uniform,
    Validity,
};
use crate::corners::{CornerPartition, convex_corners, partition_corners};
use crate::grid::{GridError, Mask, OccupancyGrid};
use std::fmt;
use std::str::FromStr;
use std::time::Instant;

/// The planners of the paper (and Informed RRT*), by their names in docs/conventions.md
/// ("The command-line contract").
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

    /// The planner's name in docs/conventions.md (`rrt-star`, `convex-neural-rrt-star`, …).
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
#[derive(Debug, Clone, thiserror::Error)]
#[non_exhaustive]
pub enum PlanError {
    /// No profile has this name.
    #[error("unknown profile {0:?}; expected paper or practical")]
    UnknownProfile(String),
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
    /// The planner is not built into this binary.
    #[error(
        "{0} is not available in this build; rebuild with the `neural` feature (on by default)"
    )]
    Unavailable(PlannerKind),
    /// No guidance model at any of the places looked.
    #[error("no guidance model found; looked at {}; pass a model path (--model FILE) or set CNRRT_MODEL", .0.iter().map(|p| p.display().to_string()).collect::<Vec<_>>().join(", "))]
    ModelNotFound(Vec<std::path::PathBuf>),
    /// The model could not be loaded or run.
    #[cfg(feature = "neural")]
    #[error(transparent)]
    Predict(std::sync::Arc<cnrrt_predict::PredictError>),
    /// A noise setting is out of range.
    #[cfg(feature = "neural")]
    #[error(transparent)]
    Noise(#[from] cnrrt_predict::noise::NoiseError),
}

#[cfg(feature = "neural")]
impl From<cnrrt_predict::PredictError> for PlanError {
    fn from(e: cnrrt_predict::PredictError) -> Self {
        PlanError::Predict(std::sync::Arc::new(e))
    }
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
        problem.check_valid(&raw)?;
        // Free on the map but not on the planning grid: say it is the margin.
        for (which, p) in [("start", start), ("goal", goal)] {
            if !planning.is_valid_point(&p) {
                return Err(ProblemError::InMargin {
                    which,
                    point: [p.x, p.y],
                    margin,
                }
                .into());
            }
        }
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
    plan_with_options(
        kind,
        query,
        prediction,
        &SamplerOptions::default(),
        config,
        seed,
    )
}

/// The sampling probabilities of the learned planners (paper §4.1 and §4.3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SamplerOptions {
    /// Neural and Neural Informed RRT*: probability of sampling the predicted region (0.5).
    pub neural_alpha: f64,
    /// Convex-Neural RRT*: probability of sampling a corner outside the hull (0.2).
    pub alpha_explore: f64,
    /// Convex-Neural RRT*: inside the hull, probability of a predicted corner (0.5).
    pub alpha_pred: f64,
    /// Convex-Neural RRT*: iterations without a path after which rescue samples (from
    /// [`SamplerOptions::rescue_region`]) are mixed in ([`cnrrt_core::Rescue`]); `None`
    /// samples corners only, as the paper.
    pub rescue_after: Option<usize>,
    /// Convex-Neural RRT*: share of rescue samples once the rescue is on.
    pub rescue_share: f64,
    /// Convex-Neural RRT*: what the rescue samples.
    pub rescue_region: RescueRegion,
    /// Convex-Neural RRT*: probability of a uniform sample instead of a corner (0 in the
    /// paper; the practical profile's completeness share).
    pub uniform_share: f64,
    /// Convex-Neural RRT*: a drawn corner is moved by a whole-cell offset in a disc of this
    /// radius, in cells ([`cnrrt_core::Jitter`]; 0 in the paper).
    pub corner_jitter: f64,
}

/// What Convex-Neural RRT*'s rescue ([`SamplerOptions::rescue_after`]) draws from.
///
/// ```
/// use cnrrt::{RescueRegion, SamplerOptions};
/// assert_eq!(SamplerOptions::default().rescue_region, RescueRegion::Uniform);
/// assert_eq!("path-region".parse::<RescueRegion>().unwrap(), RescueRegion::PathRegion);
/// assert!("sideways".parse::<RescueRegion>().is_err());
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum RescueRegion {
    /// Uniformly over the map: RRT*'s own sampling.
    #[default]
    Uniform,
    /// Neural RRT*'s sampler (`neural_alpha` from the region, the rest uniform) on the
    /// predicted path region: [`crate::plan_with_prediction`] takes the model's path channel,
    /// which the same inference already computed; [`plan_with_options`] takes the mask given.
    PathRegion,
}

impl FromStr for RescueRegion {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "uniform" => Ok(RescueRegion::Uniform),
            "path-region" => Ok(RescueRegion::PathRegion),
            _ => Err(format!(
                "unknown rescue region {s:?}; expected uniform or path-region"
            )),
        }
    }
}

impl Default for SamplerOptions {
    /// The paper's values.
    fn default() -> Self {
        Self {
            neural_alpha: 0.5,
            alpha_explore: 0.2,
            alpha_pred: 0.5,
            rescue_after: None,
            rescue_share: 0.5,
            rescue_region: RescueRegion::Uniform,
            uniform_share: 0.0,
            corner_jitter: 0.0,
        }
    }
}

impl SamplerOptions {
    /// Checks every probability is in `[0, 1]` (the planners check again; this lets a caller
    /// reject bad settings before loading a mask or a model).
    ///
    /// ```
    /// use cnrrt::SamplerOptions;
    /// assert!(SamplerOptions::default().validate().is_ok());
    /// let bad = SamplerOptions { alpha_explore: -0.1, ..SamplerOptions::default() };
    /// assert!(bad.validate().unwrap_err().to_string().contains("alpha_explore"));
    /// ```
    pub fn validate(&self) -> Result<(), ConfigError> {
        for (name, value) in [
            ("neural_alpha", self.neural_alpha),
            ("alpha_explore", self.alpha_explore),
            ("alpha_pred", self.alpha_pred),
            ("rescue_share", self.rescue_share),
            ("uniform_share", self.uniform_share),
        ] {
            if !(0.0..=1.0).contains(&value) {
                return Err(ConfigError::Probability { name, value });
            }
        }
        if !(self.corner_jitter.is_finite() && self.corner_jitter >= 0.0) {
            return Err(ConfigError::NonNegative {
                name: "corner_jitter",
                value: self.corner_jitter,
            });
        }
        Ok(())
    }
}

/// [`plan`] with other sampling probabilities (the sensitivity study of paper §4.3). A
/// probability outside `[0, 1]` is a [`PlanError::Config`].
///
/// ```
/// use cnrrt::{plan_with_options, PlannerKind, Query, SamplerOptions};
/// use cnrrt::{core::Point, grid::{Mask, OccupancyGrid}};
/// let raw = OccupancyGrid::from_fn(60, 40, |r, c| (25..35).contains(&c) && r < 30).unwrap();
/// let q = Query::new(raw, 1.0, Point::new(5.0, 5.0), Point::new(55.0, 5.0)).unwrap();
/// let mask = Mask::from_fn(60, 40, |r, c| r >= 30 && (20..40).contains(&c)).unwrap();
/// let kind = PlannerKind::ConvexNeuralRrtStar;
/// let options = SamplerOptions { alpha_explore: 0.1, alpha_pred: 0.9, ..SamplerOptions::default() };
/// assert!(plan_with_options(kind, &q, Some(&mask), &options, &kind.paper_config(), 2).unwrap().is_success());
/// let bad = SamplerOptions { alpha_pred: 1.5, ..options };
/// assert!(plan_with_options(kind, &q, Some(&mask), &bad, &kind.paper_config(), 2).is_err());
/// ```
pub fn plan_with_options(
    kind: PlannerKind,
    query: &Query,
    prediction: Option<&Mask>,
    options: &SamplerOptions,
    config: &RrtStarConfig,
    seed: u64,
) -> Result<Solution, PlanError> {
    plan_inner(
        kind,
        query,
        prediction,
        None,
        options,
        config,
        seed,
        &|parts| Ok(parts),
    )
}

/// Turns the partition made from the predicted mask into the one the sampler uses (the
/// identity, or the noise of the robustness experiment).
pub(crate) type Perturb<'a> = dyn Fn(CornerPartition) -> Result<CornerPartition, PlanError> + 'a;

/// `path_region` is what [`RescueRegion::PathRegion`] samples; without one, `prediction`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn plan_inner(
    kind: PlannerKind,
    query: &Query,
    prediction: Option<&Mask>,
    path_region: Option<&Mask>,
    options: &SamplerOptions,
    config: &RrtStarConfig,
    seed: u64,
    perturb: &Perturb<'_>,
) -> Result<Solution, PlanError> {
    let started = Instant::now();
    options.validate()?;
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
            let sampler = Neural::new(
                predicted_points(prediction.ok_or(PlanError::MissingPrediction(kind))?)?,
                options.neural_alpha,
            )?;
            planner.plan(&query.problem, grid, &sampler, seed)?
        }
        PlannerKind::NeuralInformedRrtStar => {
            let sampler = NeuralInformed::new(
                predicted_points(prediction.ok_or(PlanError::MissingPrediction(kind))?)?,
                options.neural_alpha,
            )?;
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
            let hybrid = ConvexHybrid::new(
                CornerSets::from(perturb(parts)?),
                options.alpha_explore,
                options.alpha_pred,
            )?;
            // The paper's sampler is used bare, so its random stream (and every paper
            // figure) is unchanged when the practical ingredients are off.
            let mut sampler: Box<dyn Sampler + '_> = Box::new(hybrid);
            if options.corner_jitter > 0.0 {
                sampler = Box::new(Jitter::new(sampler, options.corner_jitter)?);
            }
            if options.uniform_share > 0.0 {
                sampler = Box::new(Mixture::new(Uniform, sampler, options.uniform_share)?);
            }
            match (options.rescue_after, options.rescue_region) {
                (Some(after), RescueRegion::Uniform) => {
                    let rescued = Rescue::new(sampler, Uniform, after, options.rescue_share)?;
                    planner.plan(&query.problem, grid, &rescued, seed)?
                }
                (Some(after), RescueRegion::PathRegion) => {
                    let region = path_region.unwrap_or(mask);
                    let fallback = Neural::new(predicted_points(region)?, options.neural_alpha)?;
                    let rescued = Rescue::new(sampler, fallback, after, options.rescue_share)?;
                    planner.plan(&query.problem, grid, &rescued, seed)?
                }
                (None, _) => planner.plan(&query.problem, grid, &sampler, seed)?,
            }
        }
        PlannerKind::LtaStar => cnrrt_lta::lta_star(grid, &query.problem)?.solution,
    };
    solution.elapsed = started.elapsed();
    Ok(solution)
}

//! The two named configurations of every sampling planner: the paper's, exactly, and the
//! practical one that the CLI, the facade and the examples use when none is named.
use crate::core::{EarlyStop, Problem, RrtStarConfig};
use crate::grid::OccupancyGrid;
use crate::{PlanError, PlannerKind, RescueRegion, SamplerOptions};
use std::fmt;
use std::str::FromStr;

/// RRT* settings a caller sets over a profile's: each `Some` replaces the profile's value,
/// `shortcut` turns path shortcutting on. The `cnrrt plan` flags and the Python keywords
/// (`--iterations`, `--step`, `--radius`, `--shortcut`) are these.
///
/// ```
/// use cnrrt::{ConfigOverrides, PlannerKind};
/// let base = PlannerKind::RrtStar.paper_config();
/// let set = ConfigOverrides { max_iterations: Some(5000), step: Some(3.0), ..Default::default() };
/// let config = set.apply(base.clone());
/// assert_eq!((config.max_iterations, config.step), (5000, 3.0));
/// assert_eq!((config.radius, config.shortcut), (base.radius, base.shortcut));
/// assert_eq!(ConfigOverrides::default().apply(base.clone()), base);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ConfigOverrides {
    /// RRT*'s iteration budget.
    pub max_iterations: Option<usize>,
    /// Steering step `η`, in cells.
    pub step: Option<f64>,
    /// Neighbour radius `r_near`, in cells.
    pub radius: Option<f64>,
    /// Shorten the returned path (on in the practical profile already).
    pub shortcut: bool,
}

impl ConfigOverrides {
    /// `config` with these settings over it.
    pub fn apply(&self, mut config: RrtStarConfig) -> RrtStarConfig {
        config.max_iterations = self.max_iterations.unwrap_or(config.max_iterations);
        config.step = self.step.unwrap_or(config.step);
        config.radius = self.radius.unwrap_or(config.radius);
        config.shortcut |= self.shortcut;
        config
    }
}

/// Which settings a plan uses.
///
/// - [`Profile::Paper`]: the paper's algorithm and numbers (§4.1): `η = 5`, `r_near = 7`,
///   1 000 iterations whatever the map, corner-only sampling for Convex-Neural RRT*, no
///   post-processing. Every reproduction table uses it.
/// - [`Profile::Practical`] (the default): what makes the planners succeed and stay fast on
///   any map; each ingredient and its measured effect is in docs/decisions.md
///   ("Practical profile"). It is still sampling: it never calls LTA* or a graph search.
///
/// ```
/// use cnrrt::{PlannerKind, PreparedMap, Profile, Query, grid::OccupancyGrid};
/// assert_eq!(Profile::default(), Profile::Practical);
/// assert_eq!("paper".parse::<Profile>().unwrap(), Profile::Paper);
/// let map = PreparedMap::new(OccupancyGrid::new(224, 224).unwrap(), 2.0).unwrap();
/// let problem = map.problem(&Query::from_xy([5.0, 5.0], [200.0, 200.0])).unwrap();
/// let kind = PlannerKind::ConvexNeuralRrtStar;
/// assert_eq!(Profile::Paper.config(kind, &problem, map.planning()), kind.paper_config());
/// assert!(Profile::Practical.config(kind, &problem, map.planning()).tighten);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Profile {
    /// The paper's configuration, exactly.
    Paper,
    /// Reliable and fast on any map (docs/decisions.md).
    #[default]
    Practical,
}

/// The practical profile's numbers, all in one place so the harness can print and ablate
/// them. [`Default`] is what [`Profile::Practical`] uses.
///
/// ```
/// let k = cnrrt::PracticalSettings::default();
/// assert!(k.uniform_share > 0.0 && k.uniform_share < 1.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PracticalSettings {
    /// Step `η` per cell of the map's diagonal (the step is at least the paper's 5).
    pub step_per_diagonal: f64,
    /// `r_near` as a multiple of the step (its largest value, see `shrink_factor`).
    pub radius_per_step: f64,
    /// Shrink `r_near` as `min(r_near, γ·√(ln n / n))` (Karaman and Frazzoli) with
    /// `γ = shrink_factor · 2·√(3/2)·√(area / π)`, the asymptotic-optimality bound for the
    /// map's area; `None` keeps `r_near` fixed. It keeps the near sets at `O(log n)` nodes, so
    /// a query whose goal is unreachable ends in milliseconds, not seconds.
    pub shrink_factor: Option<f64>,
    /// Iterations per [`REFERENCE_DIAGONAL`] of the query's reach: the start–goal
    /// distance, or `route_weight` times the fewest free-cell steps between them
    /// ([`crate::grid::grid_steps`]) when that is longer, and at least half the map's
    /// diagonal (so at least this many iterations).
    pub iterations_per_reference: f64,
    /// The weight of the free-cell walk in the reach. The walk is at least the shortest
    /// path's length and at most `√2` times it, so with 1 a maze gets a budget that follows
    /// its corridors, where the straight distance would give it a fraction; 0 uses the
    /// distance alone (the earlier rule; docs/decisions.md, "Maps of any size").
    pub route_weight: f64,
    /// Early stop: the window in iterations (plateau test of the paper, §3.6.1).
    pub plateau_window: usize,
    /// Early stop: the improvement below which the cost has levelled off, relative to the
    /// start–goal distance.
    pub plateau_relative: f64,
    /// Convex-Neural RRT*: probability of a uniform sample instead of a corner (keeps
    /// probabilistic completeness, as Neural RRT*'s uniform half does).
    pub uniform_share: f64,
    /// Convex-Neural RRT*: radius in cells of the disc around a drawn corner.
    pub corner_jitter: f64,
    /// Keep the reachable part of a blocked step ([`RrtStarConfig::extend_to_reachable`]).
    pub extend_to_reachable: bool,
    /// Shortcut the path ([`RrtStarConfig::shortcut`]).
    pub shortcut: bool,
    /// Pull the path taut ([`RrtStarConfig::tighten`]).
    pub tighten: bool,
    /// Convex-Neural RRT*: the rescue after this many iterations without a path.
    pub rescue_after: Option<usize>,
}

/// The diagonal of the paper's 224×224 maps, in cells: budgets scale from it.
pub const REFERENCE_DIAGONAL: f64 = 316.783_837_972_700_6; // 224·√2

impl Default for PracticalSettings {
    fn default() -> Self {
        Self {
            step_per_diagonal: 0.1,
            radius_per_step: 1.5,
            shrink_factor: Some(1.0),
            iterations_per_reference: 32000.0,
            route_weight: 1.0,
            plateau_window: 150,
            plateau_relative: 1e-4,
            uniform_share: 0.3,
            corner_jitter: 2.0,
            extend_to_reachable: false,
            shortcut: true,
            tighten: true,
            rescue_after: Some(50),
        }
    }
}

impl PracticalSettings {
    /// The RRT* settings for `problem` on `grid`, the grid it is planned on: step and radius
    /// follow the map's diagonal, the iteration budget the query's reach (the start–goal
    /// distance, or the free-cell walk between them when that is longer), the plateau test
    /// the distance.
    ///
    /// ```
    /// use cnrrt::{PracticalSettings, PreparedMap, Query, grid::OccupancyGrid};
    /// // Walls across the map from alternate sides: the way from top to bottom zigzags.
    /// let zigzag = OccupancyGrid::from_fn(300, 300, |r, c| {
    ///     r % 30 == 15 && if (r / 30) % 2 == 0 { c < 280 } else { c >= 20 }
    /// }).unwrap();
    /// let open = OccupancyGrid::new(300, 300).unwrap();
    /// let query = Query::from_xy([150.0, 2.0], [150.0, 297.0]);
    /// let budget = |raw: OccupancyGrid| {
    ///     let map = PreparedMap::new(raw, 1.0).unwrap();
    ///     let problem = map.problem(&query).unwrap();
    ///     PracticalSettings::default().config(&problem, map.planning()).max_iterations
    /// };
    /// // The walk is about ten widths long: the budget follows it, not the distance.
    /// assert!(budget(zigzag) > 5 * budget(open));
    /// ```
    pub fn config(&self, problem: &Problem, grid: &OccupancyGrid) -> RrtStarConfig {
        let walk = if self.route_weight > 0.0 {
            walk_steps(grid, problem).unwrap_or(0)
        } else {
            0
        };
        self.config_with_walk(problem, walk)
    }

    /// [`PracticalSettings::config`] with the free-cell walk already known (so a plan that
    /// has searched it for its unreachable-goal answer does not search it again).
    pub(crate) fn config_with_walk(&self, problem: &Problem, walk: usize) -> RrtStarConfig {
        let b = &problem.bounds;
        let diagonal = (b.max.x - b.min.x).hypot(b.max.y - b.min.y);
        let distance = (problem.goal - problem.start).norm();
        let step = (self.step_per_diagonal * diagonal).max(5.0);
        let reach = distance.max(self.route_weight * walk as f64);
        let scale = (reach.max(diagonal * 0.5) / REFERENCE_DIAGONAL).max(1.0);
        RrtStarConfig {
            step,
            radius: self.radius_per_step * step,
            shrinking_radius: self.shrink_factor.map(|f| {
                let area = (b.max.x - b.min.x) * (b.max.y - b.min.y);
                f * 2.0 * 1.5f64.sqrt() * (area / std::f64::consts::PI).sqrt()
            }),
            max_iterations: (self.iterations_per_reference * scale).ceil() as usize,
            early_stop: Some(EarlyStop {
                window: self.plateau_window,
                epsilon: self.plateau_relative * distance.max(1.0),
            }),
            shortcut: self.shortcut,
            tighten: self.tighten,
            extend_to_reachable: self.extend_to_reachable,
            ..RrtStarConfig::paper()
        }
    }

    /// The sampling probabilities: the paper's, plus the uniform share, the corner jitter and
    /// the rescue on the predicted path region.
    pub fn sampler_options(&self) -> SamplerOptions {
        SamplerOptions {
            uniform_share: self.uniform_share,
            corner_jitter: self.corner_jitter,
            rescue_after: self.rescue_after,
            rescue_region: RescueRegion::PathRegion,
            ..SamplerOptions::default()
        }
    }
}

/// The fewest free-cell steps from the start's cell to the goal's on `grid`
/// ([`crate::grid::grid_steps`]); `None` when no valid path joins them.
pub(crate) fn walk_steps(grid: &OccupancyGrid, problem: &Problem) -> Option<usize> {
    let cell = |p| grid.cell_of(p);
    crate::grid::grid_steps(grid, cell(&problem.start)?, cell(&problem.goal)?)
}

impl Profile {
    /// Both, paper first.
    pub const ALL: [Profile; 2] = [Profile::Paper, Profile::Practical];

    /// `paper` or `practical`.
    pub fn name(self) -> &'static str {
        match self {
            Profile::Paper => "paper",
            Profile::Practical => "practical",
        }
    }

    /// The RRT* settings of `kind` under this profile for `problem` on `grid`, the grid it
    /// is planned on (LTA* ignores them).
    pub fn config(
        self,
        kind: PlannerKind,
        problem: &Problem,
        grid: &OccupancyGrid,
    ) -> RrtStarConfig {
        match self {
            Profile::Paper => kind.paper_config(),
            // LTA* plans without RRT*: its settings are only checked, so skip the walk.
            Profile::Practical if kind == PlannerKind::LtaStar => PracticalSettings {
                route_weight: 0.0,
                ..PracticalSettings::default()
            }
            .config(problem, grid),
            Profile::Practical => PracticalSettings::default().config(problem, grid),
        }
    }

    /// The sampling probabilities of the learned planners under this profile.
    pub fn sampler_options(self) -> SamplerOptions {
        match self {
            Profile::Paper => SamplerOptions::default(),
            Profile::Practical => PracticalSettings::default().sampler_options(),
        }
    }
}

impl fmt::Display for Profile {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Profile {
    type Err = PlanError;
    fn from_str(s: &str) -> Result<Self, PlanError> {
        match s {
            "paper" => Ok(Profile::Paper),
            "practical" => Ok(Profile::Practical),
            _ => Err(PlanError::UnknownProfile(s.to_string())),
        }
    }
}

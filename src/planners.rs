//! The planners by name, the region each follows, the sampling probabilities, and the errors
//! of a plan call.
use crate::core::{ConfigError, ProblemError, RrtStarConfig};
use crate::grid::GridError;
use std::fmt;
use std::str::FromStr;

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

    /// The predicted region the planner follows: the path region for Neural and Neural
    /// Informed RRT*, the waypoint region for Convex-Neural RRT*, none for the others (the
    /// one place this is recorded).
    ///
    /// ```
    /// use cnrrt::{PlannerKind, Region};
    /// assert_eq!(PlannerKind::ConvexNeuralRrtStar.region(), Some(Region::Waypoint));
    /// assert_eq!(PlannerKind::NeuralRrtStar.region(), Some(Region::Path));
    /// assert_eq!(PlannerKind::LtaStar.region(), None);
    /// ```
    pub fn region(self) -> Option<Region> {
        match self {
            PlannerKind::NeuralRrtStar | PlannerKind::NeuralInformedRrtStar => Some(Region::Path),
            PlannerKind::ConvexNeuralRrtStar => Some(Region::Waypoint),
            PlannerKind::RrtStar | PlannerKind::InformedRrtStar | PlannerKind::LtaStar => None,
        }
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

/// A predicted region: the two output channels of the guidance model, and the two masks the
/// dataset labels (docs/dataset.md).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Region {
    /// Where the shortest path bends: the waypoint region (Convex-Neural RRT*).
    Waypoint,
    /// Where the shortest path runs: the path region (Neural and Neural Informed RRT*).
    Path,
}

#[cfg(feature = "neural")]
impl From<Region> for cnrrt_predict::MaskKind {
    fn from(region: Region) -> Self {
        match region {
            Region::Waypoint => cnrrt_predict::MaskKind::Waypoint,
            Region::Path => cnrrt_predict::MaskKind::Path,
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
/// [`Solution`](crate::core::Solution) without a path).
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
    /// predicted path region: a prediction's path channel (which the same inference already
    /// computed), or the mask given ([`crate::Guidance::Mask`]).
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

//! The learned planners with the shipped model: predict the regions, then plan.
use crate::core::{RrtStarConfig, Solution};
use crate::corners::partition_points;
use crate::grid::Mask;
use crate::planners::plan_inner;
use crate::{PlanError, PlannerKind, Query, SamplerOptions};
pub use cnrrt_predict::noise::Noise;
pub use cnrrt_predict::{FramePolicy, MaskKind, Prediction, Predictor};
use std::path::Path;

/// How a prediction becomes guidance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GuidedOptions {
    /// Probability at or above which a cell is in the predicted region (0.5; the paper states
    /// none).
    pub threshold: f32,
    /// Noise on the predicted corners of Convex-Neural RRT* (paper §4.5); drawn from the
    /// plan's seed, so a seed fixes the noise too.
    pub noise: Noise,
    /// The sampling probabilities.
    pub sampler: SamplerOptions,
    /// Convex-Neural RRT*: a corner is predicted when it lies within this many cells of the
    /// thresholded waypoint region (the paper's "expanded by a small radius to compensate for
    /// localization uncertainty", §3.6.1). 0 keeps only corners inside the region.
    pub corner_radius: f64,
    /// Neural Informed RRT*: join a disconnected path region by further model runs
    /// ([`crate::neural_connect`], part of the method as Huang et al. describe it); `None`
    /// samples the first prediction as it is (the variant this crate had before).
    pub neural_connect: Option<crate::NeuralConnect>,
}

impl Default for GuidedOptions {
    fn default() -> Self {
        Self {
            threshold: 0.5,
            noise: Noise::None,
            sampler: SamplerOptions::default(),
            corner_radius: DEFAULT_CORNER_RADIUS,
            neural_connect: Some(crate::NeuralConnect::default()),
        }
    }
}

impl crate::Profile {
    /// The guidance options of this profile: the paper's threshold, no noise, and
    /// [`crate::Profile::sampler_options`].
    ///
    /// ```
    /// use cnrrt::{GuidedOptions, Profile};
    /// assert_eq!(Profile::Paper.guided_options(), GuidedOptions::default());
    /// assert!(Profile::Practical.guided_options().sampler.uniform_share > 0.0);
    /// ```
    pub fn guided_options(self) -> GuidedOptions {
        GuidedOptions {
            sampler: self.sampler_options(),
            ..GuidedOptions::default()
        }
    }
}

/// The default [`GuidedOptions::corner_radius`], in cells (docs/decisions.md).
pub const DEFAULT_CORNER_RADIUS: f64 = 0.0;

/// `mask` grown by `radius` cells: every cell whose centre is within `radius` of a cell
/// centre in `mask` (exact, by the squared distance transform).
///
/// ```
/// use cnrrt::{dilate_mask, grid::Mask};
/// let m = Mask::from_fn(7, 7, |r, c| (r, c) == (3, 3)).unwrap();
/// let d = dilate_mask(&m, 2.0);
/// assert_eq!(d.count(), 13); // the cells within distance 2 of the centre
/// assert_eq!(dilate_mask(&m, 0.0), m);
/// ```
pub fn dilate_mask(mask: &Mask, radius: f64) -> Mask {
    if radius.is_nan() || radius <= 0.0 {
        return mask.clone();
    }
    let (w, h) = (mask.width(), mask.height());
    let as_grid = crate::grid::OccupancyGrid::from_fn(w, h, |r, c| mask.get(r, c) == Some(true))
        .expect("a mask's size is a valid grid size");
    let d2 = crate::grid::squared_distance_transform(&as_grid);
    let limit = radius * radius;
    Mask::from_values(w, h, d2.iter().map(|&d| (d as f64) <= limit).collect()).expect("sizes match")
}

/// Loads the model found by [`crate::models::find_model`] (`explicit` overrides the lookup).
///
/// ```no_run
/// let predictor = cnrrt::load_predictor(None)?;
/// # Ok::<(), cnrrt::PlanError>(())
/// ```
pub fn load_predictor(explicit: Option<&Path>) -> Result<Predictor, PlanError> {
    let path = crate::models::find_model(explicit)?;
    Ok(Predictor::load(path)?)
}

/// Predicts both regions for `query` on its planning grid.
pub fn predict(predictor: &Predictor, query: &Query) -> Result<Prediction, PlanError> {
    Ok(predictor.predict(&query.planning, &query.problem.start, &query.problem.goal)?)
}

/// Plans `query` with a prediction already made (by [`predict`], or by hand with
/// [`Prediction::from_probabilities`]). The learned planners threshold their region (the path
/// region for Neural and Neural Informed RRT*, the waypoint region for Convex-Neural RRT*);
/// the others ignore it. For the learned planners [`Solution::elapsed`] includes the
/// prediction's time and [`Solution::inference`] reports it.
///
/// ```
/// use cnrrt::{plan_with_prediction, GuidedOptions, PlannerKind, Prediction, Query};
/// use cnrrt::{core::Point, grid::OccupancyGrid};
/// let raw = OccupancyGrid::from_fn(60, 40, |r, c| (25..35).contains(&c) && r < 30).unwrap();
/// let q = Query::new(raw, 1.0, Point::new(5.0, 5.0), Point::new(55.0, 5.0)).unwrap();
/// // A hand-made prediction: waypoints near the wall's free end, the path along the bottom.
/// let near = |i: usize, cx: f64, cy: f64, r: f64| {
///     let (x, y) = ((i % 60) as f64, (i / 60) as f64);
///     if (x - cx).hypot(y - cy) <= r { 1.0 } else { 0.0 }
/// };
/// let waypoint = (0..2400).map(|i| near(i, 30.0, 33.0, 6.0)).collect();
/// let path = (0..2400).map(|i| if i / 60 >= 30 { 1.0 } else { 0.0 }).collect();
/// let p = Prediction::from_probabilities(60, 40, waypoint, path).unwrap();
/// let kind = PlannerKind::ConvexNeuralRrtStar;
/// let s = plan_with_prediction(kind, &q, &p, &GuidedOptions::default(), &kind.paper_config(), 1).unwrap();
/// assert!(s.is_success() && s.inference.is_some());
/// ```
pub fn plan_with_prediction(
    kind: PlannerKind,
    query: &Query,
    prediction: &Prediction,
    options: &GuidedOptions,
    config: &RrtStarConfig,
    seed: u64,
) -> Result<Solution, PlanError> {
    options.noise.validate()?;
    let Some(region) = region_of(kind) else {
        return crate::plan_with_options(kind, query, None, &options.sampler, config, seed);
    };
    if !(options.corner_radius >= 0.0 && options.corner_radius.is_finite()) {
        return Err(PlanError::Config(crate::core::ConfigError::NonNegative {
            name: "corner_radius",
            value: options.corner_radius,
        }));
    }
    let mut mask = prediction.mask(region, options.threshold);
    if kind == PlannerKind::ConvexNeuralRrtStar {
        mask = dilate_mask(&mask, options.corner_radius);
    }
    let noise_seed = seed ^ 0x6E6F_6973_655F_7365; // independent of the planner's stream
    let problem = &query.problem;
    let perturb = |parts: crate::corners::CornerPartition| {
        if options.noise == Noise::None {
            return Ok(parts);
        }
        let (kept, dropped) = cnrrt_predict::noise::perturb(
            &parts.predicted,
            options.noise,
            &problem.bounds,
            noise_seed,
        )?;
        let mut rest = parts.inside;
        rest.extend(parts.outside);
        rest.extend(dropped);
        Ok(partition_points(kept, rest, problem))
    };
    let path_region = (kind == PlannerKind::ConvexNeuralRrtStar
        && options.sampler.rescue_region == crate::RescueRegion::PathRegion)
        .then(|| prediction.mask(MaskKind::Path, options.threshold));
    let mut solution = plan_inner(
        kind,
        query,
        Some(&mask),
        path_region.as_ref(),
        &options.sampler,
        config,
        seed,
        &perturb,
    )?;
    solution.elapsed += prediction.elapsed;
    solution.inference = Some(prediction.elapsed);
    Ok(solution)
}

/// Predicts with `predictor` and plans: the one call for the learned planners. Other planners
/// skip the model.
///
/// ```no_run
/// use cnrrt::{plan_guided, load_predictor, GuidedOptions, PlannerKind, Query};
/// use cnrrt::{core::Point, grid::io};
/// let raw = io::load_map("fixtures/maps/hard/map1.png")?;
/// let q = Query::new(raw, 2.0, Point::new(12.0, 20.0), Point::new(200.0, 190.0))?;
/// let predictor = load_predictor(None)?;
/// let kind = PlannerKind::ConvexNeuralRrtStar;
/// let s = plan_guided(kind, &q, &predictor, &GuidedOptions::default(), &kind.paper_config(), 1)?;
/// println!("{} cells, {:?} ({:?} inference)", s.length, s.elapsed, s.inference);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn plan_guided(
    kind: PlannerKind,
    query: &Query,
    predictor: &Predictor,
    options: &GuidedOptions,
    config: &RrtStarConfig,
    seed: u64,
) -> Result<Solution, PlanError> {
    if region_of(kind).is_none() {
        return crate::plan(kind, query, None, config, seed);
    }
    let prediction = predict_for(kind, predictor, query, options)?;
    plan_with_prediction(kind, query, &prediction, options, config, seed)
}

/// The regions `kind` plans with: the model's prediction, joined by Neural Connect for Neural
/// Informed RRT* when `options.neural_connect` asks for it ([`connect_for`]).
pub fn predict_for(
    kind: PlannerKind,
    predictor: &Predictor,
    query: &Query,
    options: &GuidedOptions,
) -> Result<Prediction, PlanError> {
    connect_for(kind, predictor, query, predict(predictor, query)?, options)
}

/// `first` joined by [`crate::neural_connect`] when `kind` is Neural Informed RRT* and
/// `options.neural_connect` is set; `first` unchanged otherwise.
pub fn connect_for(
    kind: PlannerKind,
    predictor: &Predictor,
    query: &Query,
    first: Prediction,
    options: &GuidedOptions,
) -> Result<Prediction, PlanError> {
    match (kind, &options.neural_connect) {
        (PlannerKind::NeuralInformedRrtStar, Some(connect)) => {
            let (s, g) = (query.problem.start, query.problem.goal);
            Ok(
                crate::neural_connect(predictor, &query.planning, &s, &g, first, connect)?
                    .prediction,
            )
        }
        _ => Ok(first),
    }
}

/// The region a learned planner follows.
pub fn region_of(kind: PlannerKind) -> Option<MaskKind> {
    match kind {
        PlannerKind::NeuralRrtStar | PlannerKind::NeuralInformedRrtStar => Some(MaskKind::Path),
        PlannerKind::ConvexNeuralRrtStar => Some(MaskKind::Waypoint),
        _ => None,
    }
}

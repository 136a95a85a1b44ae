//! The one plan call: a planner, a query, its guidance and one options value, on a
//! [`PreparedMap`]; the answer carries what the planner planned with.
use crate::SamplerOptions;
use crate::core::{
    ConfigError, ConvexHybrid, CornerSets, Informed, Jitter, Mixture, Neural, NeuralInformed,
    Point, Problem, Rescue, RrtStar, RrtStarConfig, Sampler, Solution, StopReason, Uniform,
};
use crate::corners::{CornerPartition, partition_corners};
#[cfg(feature = "neural")]
use crate::dilate_mask;
use crate::grid::{Mask, OccupancyGrid};
#[cfg(feature = "neural")]
use crate::{NeuralConnect, Noise, Prediction, Predictor};
use crate::{PlanError, PlannerKind, PracticalSettings, Profile, Region, RescueRegion};
use crate::{PreparedMap, Query};
use std::time::{Duration, Instant};

/// Where a learned planner's predicted region comes from ([`PlannerKind::region`] says which
/// region each planner follows; the other planners ignore the guidance).
#[derive(Clone, Copy, Debug, Default)]
pub enum Guidance<'a> {
    /// No guidance: fine for RRT*, Informed RRT* and LTA*; a learned planner answers
    /// [`PlanError::MissingPrediction`].
    #[default]
    None,
    /// The region itself, as a mask the size of the map, used as given (no threshold, no
    /// dilation): the LTA* label, a hand-drawn region, another model's output.
    Mask(&'a Mask),
    /// A prediction already made (both channels), thresholded by
    /// [`PlanOptions::threshold`]; its time counts as the plan's inference.
    #[cfg(feature = "neural")]
    Prediction(&'a Prediction),
    /// The model, run on this query (and, for Neural Informed RRT*, joined by
    /// [`PlanOptions::neural_connect`]). Load it once and share it: it is `Send + Sync`.
    #[cfg(feature = "neural")]
    Model(&'a Predictor),
}

/// Everything a plan call can be told besides planner, query and guidance. [`Default`] is the
/// practical profile with seed 0 and the profile's settings for everything else.
///
/// ```
/// use cnrrt::{PlanOptions, Profile};
/// let paper = PlanOptions::paper(7);
/// assert_eq!((paper.profile, paper.seed), (Profile::Paper, 7));
/// assert_eq!(PlanOptions::default().profile, Profile::Practical);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct PlanOptions {
    /// The paper's settings or the practical ones (the default).
    pub profile: Profile,
    /// Seed of the random stream: the same seed gives the same result on any machine.
    pub seed: u64,
    /// RRT*'s settings; `None` takes [`Profile::config`] for the planner and the query.
    /// LTA* uses none.
    pub config: Option<RrtStarConfig>,
    /// The learned planners' sampling probabilities; `None` takes
    /// [`Profile::sampler_options`].
    pub sampler: Option<SamplerOptions>,
    /// Keep RRT*'s tree in the solution (for pictures), whatever `config` says.
    pub record_tree: bool,
    /// Probability at or above which a predicted cell is in the region (0.5; the paper states
    /// none). Masks given as [`Guidance::Mask`] are not thresholded.
    pub threshold: f32,
    /// Convex-Neural RRT*: a corner is predicted when it lies within this many cells of the
    /// thresholded waypoint region (the paper's "expanded by a small radius", §3.6.1); 0 keeps
    /// only corners inside it ([`crate::DEFAULT_CORNER_RADIUS`]).
    pub corner_radius: f64,
    /// Convex-Neural RRT*: noise on the predicted corners (paper §4.5), drawn from a stream
    /// of the seed independent of the planner's.
    #[cfg(feature = "neural")]
    pub noise: Noise,
    /// Neural Informed RRT* with [`Guidance::Model`]: join a disconnected path region by
    /// further model runs ([`crate::neural_connect`]); `None` keeps the first prediction.
    #[cfg(feature = "neural")]
    pub neural_connect: Option<NeuralConnect>,
}

impl Default for PlanOptions {
    fn default() -> Self {
        Self::with_profile(Profile::Practical, 0)
    }
}

impl PlanOptions {
    /// The profile's settings with `seed`.
    pub fn with_profile(profile: Profile, seed: u64) -> Self {
        Self {
            profile,
            seed,
            config: None,
            sampler: None,
            record_tree: false,
            threshold: 0.5,
            corner_radius: crate::DEFAULT_CORNER_RADIUS,
            #[cfg(feature = "neural")]
            noise: Noise::None,
            #[cfg(feature = "neural")]
            neural_connect: Some(NeuralConnect::default()),
        }
    }

    /// The paper's settings with `seed` ([`Profile::Paper`]).
    pub fn paper(seed: u64) -> Self {
        Self::with_profile(Profile::Paper, seed)
    }

    /// The practical settings with `seed` ([`Profile::Practical`]).
    pub fn practical(seed: u64) -> Self {
        Self::with_profile(Profile::Practical, seed)
    }

    /// The RRT* settings a plan of `planner` on `problem` runs with, on `grid`, the grid it
    /// is planned on.
    pub fn config_for(
        &self,
        planner: PlannerKind,
        problem: &Problem,
        grid: &OccupancyGrid,
    ) -> RrtStarConfig {
        let mut config = self
            .config
            .clone()
            .unwrap_or_else(|| self.profile.config(planner, problem, grid));
        config.record_tree |= self.record_tree;
        config
    }

    /// The sampling probabilities a plan runs with.
    pub fn sampler_options(&self) -> SamplerOptions {
        self.sampler
            .unwrap_or_else(|| self.profile.sampler_options())
    }

    /// Checks every setting that does not depend on the map, so a caller can reject bad
    /// options before loading a mask or a model.
    ///
    /// ```
    /// let mut o = cnrrt::PlanOptions::default();
    /// assert!(o.validate().is_ok());
    /// o.corner_radius = -1.0;
    /// assert!(o.validate().unwrap_err().to_string().contains("corner_radius"));
    /// ```
    pub fn validate(&self) -> Result<(), PlanError> {
        self.sampler_options().validate()?;
        if !(self.corner_radius >= 0.0 && self.corner_radius.is_finite()) {
            return Err(ConfigError::NonNegative {
                name: "corner_radius",
                value: self.corner_radius,
            }
            .into());
        }
        if !(0.0..=1.0).contains(&self.threshold) {
            return Err(ConfigError::Probability {
                name: "threshold",
                value: f64::from(self.threshold),
            }
            .into());
        }
        #[cfg(feature = "neural")]
        self.noise.validate()?;
        if let Some(config) = &self.config {
            RrtStar::new(config.clone())?;
        }
        Ok(())
    }
}

/// One plan's answer: the solution and what the planner planned with, so pictures and
/// reports never compute it again.
#[derive(Clone, Debug)]
pub struct Plan {
    /// The planner that ran.
    pub planner: PlannerKind,
    /// The query, checked on the map.
    pub problem: Problem,
    /// Path, length, smoothness, iterations, time (`elapsed` covers the query on the
    /// prepared map, inference included; `inference` is the model's part).
    pub solution: Solution,
    /// The RRT* settings used (`None` for LTA*).
    pub config: Option<RrtStarConfig>,
    /// The prediction the region was thresholded from (given, or run by the model).
    #[cfg(feature = "neural")]
    pub prediction: Option<Prediction>,
    /// The region the learned planner followed (the path region for Neural and Neural
    /// Informed RRT*, the waypoint region for Convex-Neural RRT*).
    pub mask: Option<Mask>,
    /// Convex-Neural RRT*: the corners split into predicted, inside and outside the hull, and
    /// the hull, as sampled (after any noise).
    pub partition: Option<CornerPartition>,
    /// LTA*: the corners did not join start and goal and the path follows the grid
    /// ([`crate::lta::LtaSolution::grid_fallback`]).
    pub grid_fallback: bool,
}

/// The region a learned planner follows, ready to sample.
struct Guide {
    mask: Mask,
    /// What Convex-Neural RRT*'s path-region rescue samples, when not `mask` itself.
    rescue_region: Option<Mask>,
    #[cfg(feature = "neural")]
    prediction: Option<Prediction>,
    inference: Option<Duration>,
    /// Inference that ran before the call (a given prediction), so outside its clock.
    earlier: Duration,
}

impl PreparedMap {
    /// Plans `query` with `planner`, the `guidance` its region comes from, and `options`.
    ///
    /// - LTA* runs its exact search on the prepared structures; RRT* settings and the seed do
    ///   not apply to it.
    /// - The sampling planners run RRT* with [`PlanOptions::config_for`]; the learned ones
    ///   sample their region of `guidance` ([`PlannerKind::region`]).
    /// - An unreachable goal is a solution without a path, not an error; a bad query, option,
    ///   mask size or model is a [`PlanError`]. Under [`Profile::Practical`] it is answered
    ///   at once, with no iterations ([`StopReason::SearchComplete`]), when the start's and
    ///   the goal's cells lie in different free regions ([`PreparedMap::reaches`]); the
    ///   paper profile spends its budget first, as the paper's planner would.
    ///
    /// ```
    /// use cnrrt::{Guidance, PlanOptions, PlannerKind, PreparedMap, Query};
    /// use cnrrt::{core::Validity, grid::{Mask, OccupancyGrid}};
    /// let raw = OccupancyGrid::from_fn(60, 40, |r, c| (25..35).contains(&c) && r < 30).unwrap();
    /// let map = PreparedMap::new(raw, 1.0).unwrap();
    /// let query = Query::from_xy([5.0, 5.0], [55.0, 5.0]);
    /// // A waypoint region below the wall's free end, as the LTA* label would mark it.
    /// let region = Mask::from_fn(60, 40, |r, c| r >= 30 && (20..40).contains(&c)).unwrap();
    /// let kind = PlannerKind::ConvexNeuralRrtStar;
    /// let plan = map.plan(kind, &query, Guidance::Mask(&region), &PlanOptions::paper(1)).unwrap();
    /// assert!(plan.solution.is_success() && map.planning().is_valid_path(&plan.solution.path));
    /// assert!(!plan.partition.unwrap().predicted.is_empty());
    /// assert!(map.plan(kind, &query, Guidance::None, &PlanOptions::paper(1)).is_err());
    /// ```
    pub fn plan(
        &self,
        planner: PlannerKind,
        query: &Query,
        guidance: Guidance<'_>,
        options: &PlanOptions,
    ) -> Result<Plan, PlanError> {
        let started = Instant::now();
        options.validate()?;
        let problem = self.problem(query)?;
        let mut plan = Plan {
            planner,
            problem,
            solution: Solution::no_path(0, Duration::ZERO),
            config: None,
            #[cfg(feature = "neural")]
            prediction: None,
            mask: None,
            partition: None,
            grid_fallback: false,
        };
        if planner == PlannerKind::LtaStar {
            let found = self.lta().search(&plan.problem)?;
            plan.solution = found.solution;
            plan.grid_fallback = found.grid_fallback;
            plan.solution.elapsed = started.elapsed();
            return Ok(plan);
        }
        // The practical profile searches the free-cell walk once: it proves an unreachable
        // goal has no path (answered now rather than after the whole budget; the paper
        // profile runs its budget, as the paper does) and sets the profile's own budget.
        let walk = (options.profile == Profile::Practical)
            .then(|| crate::profile::walk_steps(self.planning(), &plan.problem));
        let config = match (&options.config, walk) {
            (None, Some(steps)) => {
                let settings = PracticalSettings::default();
                let mut c = settings.config_with_walk(&plan.problem, steps.unwrap_or(0));
                c.record_tree |= options.record_tree;
                c
            }
            _ => options.config_for(planner, &plan.problem, self.planning()),
        };
        let rrt = RrtStar::new(config.clone())?;
        if walk == Some(None) {
            plan.solution = Solution::no_path(0, started.elapsed())
                .with_stop_reason(StopReason::SearchComplete);
            plan.config = Some(config);
            return Ok(plan);
        }
        let sampler = options.sampler_options();
        let guide = match planner.region() {
            Some(region) => Some(self.guide(planner, region, &plan.problem, guidance, options)?),
            None => None,
        };
        let grid = self.planning();
        let problem = &plan.problem;
        let seed = options.seed;
        let mut solution = match (planner, &guide) {
            (PlannerKind::RrtStar, _) => rrt.plan(problem, grid, &Uniform, seed)?,
            (PlannerKind::InformedRrtStar, _) => rrt.plan(problem, grid, &Informed, seed)?,
            (PlannerKind::NeuralRrtStar, Some(g)) => {
                let s = Neural::new(free_centres(grid, &g.mask), sampler.neural_alpha)?;
                rrt.plan(problem, grid, &s, seed)?
            }
            (PlannerKind::NeuralInformedRrtStar, Some(g)) => {
                let s = NeuralInformed::new(free_centres(grid, &g.mask), sampler.neural_alpha)?;
                rrt.plan(problem, grid, &s, seed)?
            }
            (PlannerKind::ConvexNeuralRrtStar, Some(g)) => {
                let parts = self.partition(&g.mask, problem, options)?;
                let rescue_region = g.rescue_region.as_ref().unwrap_or(&g.mask);
                let solution =
                    self.convex_neural(&rrt, problem, &parts, rescue_region, &sampler, seed)?;
                plan.partition = Some(parts);
                solution
            }
            // Every learned planner has a region, so a guide; LTA* returned above.
            _ => unreachable!("{planner} has no sampler"),
        };
        if let Some(g) = guide {
            solution.inference = g.inference;
            solution.elapsed = started.elapsed() + g.earlier;
            plan.mask = Some(g.mask);
            #[cfg(feature = "neural")]
            {
                plan.prediction = g.prediction;
            }
        } else {
            solution.elapsed = started.elapsed();
        }
        plan.solution = solution;
        plan.config = Some(config);
        Ok(plan)
    }

    /// The model's prediction for `query` on the planning grid (both regions), for callers
    /// that plan several planners with one prediction ([`Guidance::Prediction`]) or look at it.
    ///
    /// ```no_run
    /// use cnrrt::{Guidance, PlanOptions, PlannerKind, PreparedMap, Query};
    /// let map = PreparedMap::new(cnrrt::grid::io::load_map("fixtures/maps/hard/map1.png")?, 2.0)?;
    /// let predictor = cnrrt::load_predictor(None)?;
    /// let query = Query::from_xy([82.0, 26.0], [206.0, 116.0]);
    /// let prediction = map.predict(&predictor, &query)?;
    /// for kind in [PlannerKind::NeuralRrtStar, PlannerKind::ConvexNeuralRrtStar] {
    ///     let plan = map.plan(kind, &query, Guidance::Prediction(&prediction), &PlanOptions::default())?;
    ///     println!("{kind}: {}", plan.solution.length);
    /// }
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[cfg(feature = "neural")]
    pub fn predict(&self, predictor: &Predictor, query: &Query) -> Result<Prediction, PlanError> {
        let problem = self.problem(query)?;
        Ok(predictor.predict(self.planning(), &problem.start, &problem.goal)?)
    }

    /// The prediction a plan of `planner` with [`Guidance::Model`] follows: the model's, and
    /// for Neural Informed RRT* with [`PlanOptions::neural_connect`] set, joined by Neural
    /// Connect. Made once, it can guide many seeds as [`Guidance::Prediction`] with the same
    /// result as the model itself.
    ///
    /// ```no_run
    /// use cnrrt::{Guidance, PlanOptions, PlannerKind, PreparedMap, Query};
    /// let map = PreparedMap::new(cnrrt::grid::io::load_map("fixtures/maps/hard/map1.png")?, 2.0)?;
    /// let predictor = cnrrt::load_predictor(None)?;
    /// let query = Query::from_xy([82.0, 26.0], [206.0, 116.0]);
    /// let kind = PlannerKind::NeuralInformedRrtStar;
    /// let joined = map.predict_for(kind, &predictor, &query, &PlanOptions::default())?;
    /// for seed in 0..10 {
    ///     let options = PlanOptions::practical(seed);
    ///     map.plan(kind, &query, Guidance::Prediction(&joined), &options)?;
    /// }
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    #[cfg(feature = "neural")]
    pub fn predict_for(
        &self,
        planner: PlannerKind,
        predictor: &Predictor,
        query: &Query,
        options: &PlanOptions,
    ) -> Result<Prediction, PlanError> {
        let problem = self.problem(query)?;
        self.guiding_prediction(planner, predictor, &problem, options)
    }

    #[cfg(feature = "neural")]
    fn guiding_prediction(
        &self,
        planner: PlannerKind,
        predictor: &Predictor,
        problem: &Problem,
        options: &PlanOptions,
    ) -> Result<Prediction, PlanError> {
        let grid = self.planning();
        let (s, g) = (problem.start, problem.goal);
        let first = predictor.predict(grid, &s, &g)?;
        Ok(match (planner, &options.neural_connect) {
            (PlannerKind::NeuralInformedRrtStar, Some(connect)) => {
                crate::neural_connect(predictor, grid, &s, &g, first, connect)?.prediction
            }
            _ => first,
        })
    }

    /// The region `planner` follows, from `guidance`.
    fn guide(
        &self,
        planner: PlannerKind,
        region: Region,
        problem: &Problem,
        guidance: Guidance<'_>,
        options: &PlanOptions,
    ) -> Result<Guide, PlanError> {
        let grid = self.planning();
        let fits = |width: usize, height: usize| {
            if width == grid.width() && height == grid.height() {
                Ok(())
            } else {
                Err(PlanError::MaskSize {
                    mask_width: width,
                    mask_height: height,
                    width: grid.width(),
                    height: grid.height(),
                })
            }
        };
        #[cfg(feature = "neural")]
        let prediction = match guidance {
            Guidance::None => return Err(PlanError::MissingPrediction(planner)),
            Guidance::Mask(mask) => {
                fits(mask.width(), mask.height())?;
                return Ok(Guide {
                    mask: mask.clone(),
                    rescue_region: None,
                    prediction: None,
                    inference: None,
                    earlier: Duration::ZERO,
                });
            }
            Guidance::Prediction(p) => (p.clone(), p.elapsed),
            Guidance::Model(predictor) => (
                self.guiding_prediction(planner, predictor, problem, options)?,
                Duration::ZERO,
            ),
        };
        #[cfg(not(feature = "neural"))]
        {
            let _ = (region, problem, options);
            match guidance {
                Guidance::None => Err(PlanError::MissingPrediction(planner)),
                Guidance::Mask(mask) => {
                    fits(mask.width(), mask.height())?;
                    Ok(Guide {
                        mask: mask.clone(),
                        rescue_region: None,
                        inference: None,
                        earlier: Duration::ZERO,
                    })
                }
            }
        }
        #[cfg(feature = "neural")]
        {
            let (prediction, earlier) = prediction;
            fits(prediction.width(), prediction.height())?;
            let mut mask = prediction.mask(region.into(), options.threshold);
            let mut rescue_region = None;
            if planner == PlannerKind::ConvexNeuralRrtStar {
                mask = dilate_mask(&mask, options.corner_radius);
                let sampler = options.sampler_options();
                if sampler.rescue_after.is_some()
                    && sampler.rescue_region == RescueRegion::PathRegion
                {
                    rescue_region = Some(prediction.mask(crate::MaskKind::Path, options.threshold));
                }
            }
            Ok(Guide {
                mask,
                rescue_region,
                inference: Some(prediction.elapsed),
                prediction: Some(prediction),
                earlier,
            })
        }
    }

    /// The prepared corners split by `mask` around the hull of the predicted ones, with the
    /// noise of the options applied to the predicted set.
    fn partition(
        &self,
        mask: &Mask,
        problem: &Problem,
        options: &PlanOptions,
    ) -> Result<CornerPartition, PlanError> {
        let parts = partition_corners(
            self.corners(),
            |c| mask.get(c.row, c.col) == Some(true),
            problem,
        );
        #[cfg(feature = "neural")]
        if options.noise != Noise::None {
            let noise_seed = options.seed ^ 0x6E6F_6973_655F_7365; // apart from the planner's
            let (kept, dropped) = cnrrt_predict::noise::perturb(
                &parts.predicted,
                options.noise,
                &problem.bounds,
                noise_seed,
            )?;
            let mut rest = parts.inside;
            rest.extend(parts.outside);
            rest.extend(dropped);
            return Ok(crate::corners::partition_points(kept, rest, problem));
        }
        let _ = options;
        Ok(parts)
    }

    /// Convex-Neural RRT*: the paper's three-set sampler, with the practical ingredients
    /// (jitter, uniform share, rescue) wrapped around it only when they are on, so the
    /// paper's random stream and figures are unchanged without them.
    fn convex_neural(
        &self,
        rrt: &RrtStar,
        problem: &Problem,
        parts: &CornerPartition,
        rescue_region: &Mask,
        options: &SamplerOptions,
        seed: u64,
    ) -> Result<Solution, PlanError> {
        let grid = self.planning();
        let hybrid = ConvexHybrid::new(
            CornerSets::from(parts.clone()),
            options.alpha_explore,
            options.alpha_pred,
        )?;
        let mut sampler: Box<dyn Sampler + '_> = Box::new(hybrid);
        if options.corner_jitter > 0.0 {
            sampler = Box::new(Jitter::new(sampler, options.corner_jitter)?);
        }
        if options.uniform_share > 0.0 {
            sampler = Box::new(Mixture::new(Uniform, sampler, options.uniform_share)?);
        }
        Ok(match (options.rescue_after, options.rescue_region) {
            (Some(after), RescueRegion::Uniform) => {
                let rescued = Rescue::new(sampler, Uniform, after, options.rescue_share)?;
                rrt.plan(problem, grid, &rescued, seed)?
            }
            (Some(after), RescueRegion::PathRegion) => {
                let fallback =
                    Neural::new(free_centres(grid, rescue_region), options.neural_alpha)?;
                let rescued = Rescue::new(sampler, fallback, after, options.rescue_share)?;
                rrt.plan(problem, grid, &rescued, seed)?
            }
            (None, _) => rrt.plan(problem, grid, &sampler, seed)?,
        })
    }
}

/// The centres of `mask`'s cells that are free on `grid`: only they are useful targets.
fn free_centres(grid: &OccupancyGrid, mask: &Mask) -> Vec<Point> {
    mask.cells()
        .filter(|&(r, c)| grid.get(r, c) == Some(false))
        .map(|(r, c)| OccupancyGrid::cell_center(r, c))
        .collect()
}

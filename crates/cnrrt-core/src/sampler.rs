//! Where RRT* draws its next target from: the [`Sampler`] trait and the paper's samplers.
use crate::{ConfigError, Point, Problem, SeededRng, Validity};
use std::sync::Arc;

/// What a sampler may look at when it draws: the query, the validity oracle, the iteration
/// and the best cost found so far.
#[derive(Clone, Copy)]
pub struct SampleContext<'a> {
    /// The query being planned.
    pub problem: &'a Problem,
    /// The validity oracle the planner uses (samplers may reject invalid points with it).
    pub validity: &'a dyn Validity,
    /// The iteration about to run, from 0.
    pub iteration: usize,
    /// The best path cost so far, `None` before the first solution.
    pub best_cost: Option<f64>,
}

/// A source of RRT* targets. One required method; the planner owns the random stream, so a
/// sampler is plain data and can be shared between threads and runs.
///
/// ```
/// use cnrrt_core::{Point, SampleContext, Sampler, SeededRng};
/// /// Always the same point: a (useless) sampler in four lines.
/// struct Fixed(Point);
/// impl Sampler for Fixed {
///     fn sample(&self, _: &SampleContext<'_>, _: &mut SeededRng) -> Point { self.0 }
/// }
/// ```
pub trait Sampler {
    /// The next target point. Must return a finite point; need not be valid (the planner
    /// checks), and should not loop without bound.
    fn sample(&self, ctx: &SampleContext<'_>, rng: &mut SeededRng) -> Point;
}

impl<S: Sampler + ?Sized> Sampler for &S {
    fn sample(&self, ctx: &SampleContext<'_>, rng: &mut SeededRng) -> Point {
        (**self).sample(ctx, rng)
    }
}

impl<S: Sampler + ?Sized> Sampler for Box<S> {
    fn sample(&self, ctx: &SampleContext<'_>, rng: &mut SeededRng) -> Point {
        (**self).sample(ctx, rng)
    }
}

impl<S: Sampler + ?Sized> Sampler for Arc<S> {
    fn sample(&self, ctx: &SampleContext<'_>, rng: &mut SeededRng) -> Point {
        (**self).sample(ctx, rng)
    }
}

/// How many draws a rejection loop makes before it falls back; bounds every sampler's work.
pub const MAX_TRIES: usize = 32;

fn check_probability(name: &'static str, value: f64) -> Result<f64, ConfigError> {
    if (0.0..=1.0).contains(&value) {
        Ok(value)
    } else {
        Err(ConfigError::Probability { name, value })
    }
}

/// Uniform over the free space: uniform in the problem's bounds, redrawn (up to
/// [`MAX_TRIES`] times) while the point is invalid; the last draw is returned when every try
/// was invalid, and the planner discards it.
///
/// ```
/// use cnrrt_core::{Bounds, Point, Problem, SampleContext, Sampler, SeededRng, Uniform, Validity};
/// struct Open;
/// impl Validity for Open {
///     fn is_valid_point(&self, _: &Point) -> bool { true }
///     fn is_valid_segment(&self, _: &Point, _: &Point) -> bool { true }
/// }
/// let bounds = Bounds::new(Point::new(0.0, 0.0), Point::new(10.0, 5.0)).unwrap();
/// let problem = Problem::new(Point::new(1.0, 1.0), Point::new(9.0, 4.0), bounds).unwrap();
/// let ctx = SampleContext { problem: &problem, validity: &Open, iteration: 0, best_cost: None };
/// let p = Uniform.sample(&ctx, &mut SeededRng::new(1));
/// assert!(bounds.contains(&p));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Uniform;

impl Uniform {
    fn draw(problem: &Problem, rng: &mut SeededRng) -> Point {
        let b = &problem.bounds;
        Point::new(rng.uniform(b.min.x, b.max.x), rng.uniform(b.min.y, b.max.y))
    }
}

impl Sampler for Uniform {
    fn sample(&self, ctx: &SampleContext<'_>, rng: &mut SeededRng) -> Point {
        let mut p = Self::draw(ctx.problem, rng);
        for _ in 1..MAX_TRIES {
            if ctx.validity.is_valid_point(&p) {
                break;
            }
            p = Self::draw(ctx.problem, rng);
        }
        p
    }
}

/// The informed set of Gammell et al. (2014): points `p` with
/// `‖p − start‖ + ‖p − goal‖ ≤ cost`, an ellipse with foci start and goal.
///
/// ```
/// use cnrrt_core::{Ellipse, Point};
/// let e = Ellipse::new(Point::new(0.0, 0.0), Point::new(4.0, 0.0), 5.0).unwrap();
/// assert!(e.contains(&Point::new(2.0, 1.5)));  // 2.5 + 2.5 = 5
/// assert!(!e.contains(&Point::new(2.0, 1.6)));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ellipse {
    start: Point,
    goal: Point,
    cost: f64,
    centre: Point,
    /// Unit vector from start to goal (`(1, 0)` when they coincide).
    axis: (f64, f64),
    semi_major: f64,
    semi_minor: f64,
}

impl Ellipse {
    /// The ellipse of `cost` (at least the start–goal distance); `None` when `cost` is not
    /// finite or too small to reach the goal.
    pub fn new(start: Point, goal: Point, cost: f64) -> Option<Self> {
        let c_min = nalgebra::distance(&start, &goal);
        // A path along the start–goal line can sum a few ulps below c_min: treat it as c_min.
        if !cost.is_finite() || cost < c_min * (1.0 - 1e-12) {
            return None;
        }
        let cost = cost.max(c_min);
        let axis = if c_min > 0.0 {
            ((goal.x - start.x) / c_min, (goal.y - start.y) / c_min)
        } else {
            (1.0, 0.0)
        };
        Some(Self {
            start,
            goal,
            cost,
            centre: nalgebra::center(&start, &goal),
            axis,
            semi_major: cost / 2.0,
            semi_minor: (cost * cost - c_min * c_min).max(0.0).sqrt() / 2.0,
        })
    }

    /// Whether `p` is in the closed ellipse.
    pub fn contains(&self, p: &Point) -> bool {
        nalgebra::distance(p, &self.start) + nalgebra::distance(p, &self.goal) <= self.cost
    }

    /// A uniform point in the ellipse: a uniform point of the unit disc (by rejection from
    /// the square, no trigonometry), stretched and rotated onto the ellipse. Rounding can put
    /// it a hair outside; such draws are redrawn, and the centre is returned if all tries are.
    pub fn sample(&self, rng: &mut SeededRng) -> Point {
        for _ in 0..MAX_TRIES {
            let (x, y) = (rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
            if x * x + y * y > 1.0 {
                continue;
            }
            let (u, v) = (x * self.semi_major, y * self.semi_minor);
            let (cx, sx) = self.axis;
            let p = Point::new(
                self.centre.x + cx * u - sx * v,
                self.centre.y + sx * u + cx * v,
            );
            if self.contains(&p) {
                return p;
            }
        }
        self.centre
    }
}

/// Informed RRT*'s sampler (Gammell et al. 2014): [`Uniform`] until a solution exists, then
/// uniform in the informed ellipse of the best cost, intersected with the bounds and redrawn
/// while invalid (up to [`MAX_TRIES`]); a point of the ellipse is always returned.
///
/// ```
/// use cnrrt_core::{Bounds, Ellipse, Informed, Point, Problem, SampleContext, Sampler, SeededRng, Validity};
/// # struct Open;
/// # impl Validity for Open {
/// #     fn is_valid_point(&self, _: &Point) -> bool { true }
/// #     fn is_valid_segment(&self, _: &Point, _: &Point) -> bool { true }
/// # }
/// let bounds = Bounds::new(Point::new(0.0, 0.0), Point::new(100.0, 100.0)).unwrap();
/// let problem = Problem::new(Point::new(10.0, 50.0), Point::new(90.0, 50.0), bounds).unwrap();
/// let ctx = SampleContext { problem: &problem, validity: &Open, iteration: 10, best_cost: Some(100.0) };
/// let p = Informed.sample(&ctx, &mut SeededRng::new(3));
/// assert!(Ellipse::new(problem.start, problem.goal, 100.0).unwrap().contains(&p));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Informed;

impl Informed {
    fn ellipse(ctx: &SampleContext<'_>) -> Option<Ellipse> {
        Ellipse::new(ctx.problem.start, ctx.problem.goal, ctx.best_cost?)
    }
}

impl Sampler for Informed {
    fn sample(&self, ctx: &SampleContext<'_>, rng: &mut SeededRng) -> Point {
        let Some(ellipse) = Self::ellipse(ctx) else {
            return Uniform.sample(ctx, rng);
        };
        let mut fallback = None;
        for _ in 0..MAX_TRIES {
            let p = ellipse.sample(rng);
            if ctx.problem.bounds.contains(&p) {
                if ctx.validity.is_valid_point(&p) {
                    return p;
                }
                fallback.get_or_insert(p);
            }
        }
        // The start–goal segment lies in both the ellipse and the bounds.
        fallback.unwrap_or_else(|| {
            let t = rng.unit_f64();
            ctx.problem.start + (ctx.problem.goal - ctx.problem.start) * t
        })
    }
}

/// Uniform over a finite set of points (a predicted region's cells, a set of corners);
/// [`Uniform`] when the set is empty.
///
/// ```
/// use cnrrt_core::{PointSet, Point};
/// let set = PointSet::new(vec![Point::new(1.0, 2.0), Point::new(3.0, 4.0)]);
/// assert_eq!(set.points().len(), 2);
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PointSet {
    points: Vec<Point>,
}

impl PointSet {
    /// The set of `points` (non-finite points are dropped).
    pub fn new(mut points: Vec<Point>) -> Self {
        points.retain(|p| p.x.is_finite() && p.y.is_finite());
        Self { points }
    }

    /// The points, in the order given.
    pub fn points(&self) -> &[Point] {
        &self.points
    }

    /// Whether the set has no points.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    fn pick(&self, rng: &mut SeededRng) -> Point {
        self.points[rng.index(self.points.len())]
    }
}

impl Sampler for PointSet {
    fn sample(&self, ctx: &SampleContext<'_>, rng: &mut SeededRng) -> Point {
        if self.points.is_empty() {
            return Uniform.sample(ctx, rng);
        }
        self.pick(rng)
    }
}

/// `first` with probability `p`, else `second`: samplers compose.
///
/// ```
/// use cnrrt_core::{Informed, Mixture, PointSet, Point, Uniform};
/// let guided = Mixture::new(PointSet::new(vec![Point::new(5.0, 5.0)]), Uniform, 0.3).unwrap();
/// assert!(Mixture::new(Uniform, Informed, 1.5).is_err());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Mixture<A, B> {
    first: A,
    second: B,
    p: f64,
}

impl<A: Sampler, B: Sampler> Mixture<A, B> {
    /// Draw from `first` with probability `p ∈ [0, 1]`; any other `p` (or NaN) is an error.
    pub fn new(first: A, second: B, p: f64) -> Result<Self, ConfigError> {
        Ok(Self {
            first,
            second,
            p: check_probability("mixture probability", p)?,
        })
    }
}

impl<A: Sampler, B: Sampler> Sampler for Mixture<A, B> {
    fn sample(&self, ctx: &SampleContext<'_>, rng: &mut SeededRng) -> Point {
        if rng.chance(self.p) {
            self.first.sample(ctx, rng)
        } else {
            self.second.sample(ctx, rng)
        }
    }
}

/// `primary` until it has run `after` iterations without a path; from then on, until the first
/// path, a draw comes from `fallback` with probability `share`. After a path exists only
/// `primary` samples.
///
/// This rescues samplers that draw from a fixed point set (Convex-Neural RRT*'s corners):
/// when the set misses a passage, or the goal hides behind an obstacle tip that no corner in
/// the set sees, the tree can stall for the whole budget; a share of uniform samples restores
/// RRT*'s exploration only in that case (docs/decisions.md).
///
/// ```
/// use cnrrt_core::{PointSet, Point, Rescue, Uniform};
/// let s = Rescue::new(PointSet::new(vec![Point::new(1.0, 1.0)]), Uniform, 200, 0.5).unwrap();
/// assert!(Rescue::new(Uniform, Uniform, 0, 1.5).is_err());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Rescue<A, B> {
    primary: A,
    fallback: B,
    after: usize,
    share: f64,
}

impl<A: Sampler, B: Sampler> Rescue<A, B> {
    /// `share` must be a probability.
    pub fn new(primary: A, fallback: B, after: usize, share: f64) -> Result<Self, ConfigError> {
        Ok(Self {
            primary,
            fallback,
            after,
            share: check_probability("rescue share", share)?,
        })
    }
}

impl<A: Sampler, B: Sampler> Sampler for Rescue<A, B> {
    fn sample(&self, ctx: &SampleContext<'_>, rng: &mut SeededRng) -> Point {
        if ctx.best_cost.is_none() && ctx.iteration >= self.after && rng.chance(self.share) {
            self.fallback.sample(ctx, rng)
        } else {
            self.primary.sample(ctx, rng)
        }
    }
}

/// Neural RRT* (Wang et al. 2020): with probability `α` a point of the predicted region,
/// otherwise [`Uniform`]. An empty prediction makes it uniform.
///
/// ```
/// use cnrrt_core::{Neural, Point};
/// let s = Neural::paper(vec![Point::new(4.0, 4.0)]); // α = 0.5, paper §4.1
/// assert!(Neural::new(vec![], -0.1).is_err());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Neural {
    inner: Mixture<PointSet, Uniform>,
}

impl Neural {
    /// `α` is the probability of drawing from `predicted`.
    pub fn new(predicted: Vec<Point>, alpha: f64) -> Result<Self, ConfigError> {
        check_probability("alpha", alpha)?;
        Ok(Self {
            inner: Mixture::new(PointSet::new(predicted), Uniform, alpha)?,
        })
    }

    /// The paper's setting, `α = 0.5`.
    pub fn paper(predicted: Vec<Point>) -> Self {
        Self::new(predicted, 0.5).expect("0.5 is a probability")
    }
}

impl Sampler for Neural {
    fn sample(&self, ctx: &SampleContext<'_>, rng: &mut SeededRng) -> Point {
        self.inner.sample(ctx, rng)
    }
}

/// Neural Informed RRT* (Huang et al. 2024): like [`Neural`] before the first solution;
/// afterwards both parts are restricted to the informed ellipse — with probability `α` a
/// predicted point inside the ellipse (redrawn up to [`MAX_TRIES`] times, then the informed
/// uniform draw), otherwise [`Informed`].
///
/// ```
/// use cnrrt_core::{NeuralInformed, Point};
/// let s = NeuralInformed::paper(vec![Point::new(4.0, 4.0)]);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct NeuralInformed {
    predicted: PointSet,
    alpha: f64,
}

impl NeuralInformed {
    /// `α` is the probability of drawing from `predicted`.
    pub fn new(predicted: Vec<Point>, alpha: f64) -> Result<Self, ConfigError> {
        Ok(Self {
            predicted: PointSet::new(predicted),
            alpha: check_probability("alpha", alpha)?,
        })
    }

    /// The paper's setting, `α = 0.5`.
    pub fn paper(predicted: Vec<Point>) -> Self {
        Self::new(predicted, 0.5).expect("0.5 is a probability")
    }
}

impl Sampler for NeuralInformed {
    fn sample(&self, ctx: &SampleContext<'_>, rng: &mut SeededRng) -> Point {
        let guided = rng.chance(self.alpha);
        let Some(ellipse) = Informed::ellipse(ctx) else {
            return if guided && !self.predicted.is_empty() {
                self.predicted.pick(rng)
            } else {
                Uniform.sample(ctx, rng)
            };
        };
        if guided && !self.predicted.is_empty() {
            for _ in 0..MAX_TRIES {
                let p = self.predicted.pick(rng);
                if ellipse.contains(&p) {
                    return p;
                }
            }
        }
        Informed.sample(ctx, rng)
    }
}

/// The sets Convex-Neural RRT* samples from (paper §3.6.1), as points.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CornerSets {
    /// `C_p`: predicted corners.
    pub predicted: Vec<Point>,
    /// `C_ri`: the other corners inside the hull.
    pub inside: Vec<Point>,
    /// `C_ro`: the corners outside the hull.
    pub outside: Vec<Point>,
}

/// Convex-Neural RRT*'s sampler (paper eq. in §3.6.1): a corner of `C_ro` with probability
/// `α_explore`, of `C_p` with `(1 − α_explore)·α_pred`, of `C_ri` otherwise.
///
/// **Empty sets.** The probabilities of empty sets are shared out over the non-empty ones in
/// proportion to their own probabilities; when every set with a positive probability is
/// empty, a corner of any non-empty set is drawn uniformly; with no corners at all the
/// sampler is [`Uniform`]. It never loops.
///
/// ```
/// use cnrrt_core::{ConvexHybrid, CornerSets, Point};
/// let sets = CornerSets {
///     predicted: vec![Point::new(10.0, 10.0)],
///     inside: vec![Point::new(12.0, 9.0)],
///     outside: vec![Point::new(50.0, 3.0)],
/// };
/// let s = ConvexHybrid::paper(sets.clone()); // α_explore = 0.2, α_pred = 0.5
/// let [ro, p, ri] = s.probabilities();
/// assert!((ro - 0.2).abs() < 1e-12 && (p - 0.4).abs() < 1e-12 && (ri - 0.4).abs() < 1e-12);
/// assert!(ConvexHybrid::new(sets, 0.2, f64::NAN).is_err());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct ConvexHybrid {
    sets: [PointSet; 3],
    /// Cumulative probabilities for `[outside, predicted, inside]`, after renormalising.
    cumulative: [f64; 3],
    alpha_explore: f64,
    alpha_pred: f64,
}

impl ConvexHybrid {
    /// The sampler over `sets` with the two probabilities of the paper.
    pub fn new(sets: CornerSets, alpha_explore: f64, alpha_pred: f64) -> Result<Self, ConfigError> {
        let alpha_explore = check_probability("alpha_explore", alpha_explore)?;
        let alpha_pred = check_probability("alpha_pred", alpha_pred)?;
        let sets = [
            PointSet::new(sets.outside),
            PointSet::new(sets.predicted),
            PointSet::new(sets.inside),
        ];
        let nominal = [
            alpha_explore,
            (1.0 - alpha_explore) * alpha_pred,
            (1.0 - alpha_explore) * (1.0 - alpha_pred),
        ];
        let mut weights = [0.0; 3];
        for i in 0..3 {
            if !sets[i].is_empty() {
                weights[i] = nominal[i];
            }
        }
        if weights.iter().sum::<f64>() <= 0.0 {
            // Every set with probability is empty: draw from whatever corners exist.
            for i in 0..3 {
                weights[i] = if sets[i].is_empty() {
                    0.0
                } else {
                    sets[i].points().len() as f64
                };
            }
        }
        let total: f64 = weights.iter().sum();
        let mut cumulative = [0.0; 3];
        let mut acc = 0.0;
        for i in 0..3 {
            acc += if total > 0.0 { weights[i] / total } else { 0.0 };
            cumulative[i] = acc;
        }
        Ok(Self {
            sets,
            cumulative,
            alpha_explore,
            alpha_pred,
        })
    }

    /// The paper's setting, `α_explore = 0.2`, `α_pred = 0.5` (§4.1).
    pub fn paper(sets: CornerSets) -> Self {
        Self::new(sets, 0.2, 0.5).expect("paper probabilities are valid")
    }

    /// The effective probabilities of drawing from `[C_ro, C_p, C_ri]` (after empty sets are
    /// shared out; all zero when there are no corners and the sampler is uniform).
    pub fn probabilities(&self) -> [f64; 3] {
        let c = self.cumulative;
        [c[0], c[1] - c[0], c[2] - c[1]]
    }

    /// `(α_explore, α_pred)` as given.
    pub fn alphas(&self) -> (f64, f64) {
        (self.alpha_explore, self.alpha_pred)
    }

    /// The sets `[C_ro, C_p, C_ri]`.
    pub fn sets(&self) -> [&[Point]; 3] {
        [
            self.sets[0].points(),
            self.sets[1].points(),
            self.sets[2].points(),
        ]
    }
}

impl Sampler for ConvexHybrid {
    fn sample(&self, ctx: &SampleContext<'_>, rng: &mut SeededRng) -> Point {
        if self.cumulative[2] <= 0.0 {
            return Uniform.sample(ctx, rng);
        }
        let r = rng.unit_f64() * self.cumulative[2];
        let k = self.cumulative.iter().position(|&c| r < c).unwrap_or(2);
        // A set reached by rounding at a boundary may still be empty: use the last non-empty.
        let k = if self.sets[k].is_empty() {
            (0..3)
                .rev()
                .find(|&i| !self.sets[i].is_empty())
                .unwrap_or(k)
        } else {
            k
        };
        self.sets[k].sample(ctx, rng)
    }
}

/// `inner`'s point moved by a whole-cell offset drawn uniformly from the disc of `radius`
/// (each coordinate of the offset rounded to an integer), redrawn (up to 4 times)
/// while the moved point is outside the bounds or invalid; `inner`'s own point when every
/// try fails. With `radius = 0` it is `inner`.
///
/// Why: a sampler over a finite set (corners) draws the same points again and again, and
/// RRT*'s extension toward a fixed point from a fixed tree is deterministic, so a blocked
/// draw stays blocked. A little spread around each point changes the nearest node and the
/// direction of the step (docs/decisions.md, "Practical profile").
///
/// ```
/// use cnrrt_core::{Bounds, Jitter, Point, PointSet, Problem, SampleContext, Sampler, SeededRng, Validity};
/// # struct Open;
/// # impl Validity for Open {
/// #     fn is_valid_point(&self, _: &Point) -> bool { true }
/// #     fn is_valid_segment(&self, _: &Point, _: &Point) -> bool { true }
/// # }
/// let bounds = Bounds::new(Point::new(0.0, 0.0), Point::new(20.0, 20.0)).unwrap();
/// let problem = Problem::new(Point::new(1.0, 1.0), Point::new(19.0, 19.0), bounds).unwrap();
/// let ctx = SampleContext { problem: &problem, validity: &Open, iteration: 0, best_cost: None };
/// let corner = Point::new(10.0, 10.0);
/// let s = Jitter::new(PointSet::new(vec![corner]), 2.0).unwrap();
/// let p = s.sample(&ctx, &mut SeededRng::new(4));
/// assert!(nalgebra::distance(&p, &corner) <= 2.0);
/// assert!(Jitter::new(PointSet::new(vec![corner]), -1.0).is_err());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Jitter<S> {
    inner: S,
    radius: f64,
}

impl<S: Sampler> Jitter<S> {
    /// `radius` must be finite and non-negative.
    pub fn new(inner: S, radius: f64) -> Result<Self, ConfigError> {
        if !(radius.is_finite() && radius >= 0.0) {
            return Err(ConfigError::NonNegative {
                name: "jitter radius",
                value: radius,
            });
        }
        Ok(Self { inner, radius })
    }
}

impl<S: Sampler> Sampler for Jitter<S> {
    fn sample(&self, ctx: &SampleContext<'_>, rng: &mut SeededRng) -> Point {
        let p = self.inner.sample(ctx, rng);
        if self.radius == 0.0 {
            return p;
        }
        for _ in 0..4 {
            let (x, y) = (rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
            if x * x + y * y > 1.0 {
                continue;
            }
            // Whole-cell offsets: a corner (a cell centre) moves to another cell centre, so
            // axis-aligned moves through one-cell passages stay possible.
            let q = Point::new(
                p.x + (x * self.radius).round(),
                p.y + (y * self.radius).round(),
            );
            if ctx.problem.bounds.contains(&q) && ctx.validity.is_valid_point(&q) {
                return q;
            }
        }
        p
    }
}

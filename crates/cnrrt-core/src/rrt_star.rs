//! RRT* (Karaman & Frazzoli 2011) as the paper runs it (§3.2, §3.6.1, §4.1), generic over
//! the validity oracle and the sampler.
use crate::index::NodeIndex;
use crate::smooth::{TIGHTEN_ROUNDS, reachable_prefix, shortcut_path, tighten_path};
use crate::{
    ConfigError, Point, Problem, SampleContext, Sampler, SeededRng, Solution, StopReason, Validity,
};
use std::time::{Duration, Instant};

/// The paper's early stopping (§3.6.1): stop once a solution exists and
/// `|c_k − c_{k−window}| < epsilon`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct EarlyStop {
    /// `t_s`, in iterations (≥ 1).
    pub window: usize,
    /// `ε`, in cost units (cells), ≥ 0.
    pub epsilon: f64,
}

impl EarlyStop {
    /// The setting this workspace uses for Convex-Neural RRT*: `t_s = 100`, `ε = 0.01`
    /// (the paper gives neither; see `docs/decisions.md`).
    pub const PAPER: EarlyStop = EarlyStop {
        window: 100,
        epsilon: 0.01,
    };
}

/// RRT* settings. [`Default`] is [`RrtStarConfig::paper`].
///
/// ```
/// use cnrrt_core::RrtStarConfig;
/// let c = RrtStarConfig::paper();
/// assert_eq!((c.step, c.radius, c.max_iterations), (5.0, 7.0, 1000));
/// let bad = RrtStarConfig { step: -1.0, ..RrtStarConfig::paper() };
/// assert!(bad.validate().is_err());
/// ```
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RrtStarConfig {
    /// `η` (`δ`): the longest extension toward a sample.
    pub step: f64,
    /// `r_near`: the choose-parent and rewiring radius; also the distance within which a new
    /// node tries to connect to the goal.
    pub radius: f64,
    /// `N_iter`: samples drawn (every sample is one iteration, also when it is discarded).
    pub max_iterations: usize,
    /// Stop after this much wall-clock time.
    pub time_limit: Option<Duration>,
    /// Stop when the cost plateaus (paper §3.6.1).
    pub early_stop: Option<EarlyStop>,
    /// Stop as soon as the first path to the goal exists.
    pub stop_at_first_solution: bool,
    /// Probability of targeting the goal itself instead of calling the sampler (0.05). The
    /// paper does not say; without it a corner-only sampler reaches the goal only by chance.
    pub goal_bias: f64,
    /// Shrink the radius as `min(radius, γ·√(ln n / n))` with this `γ` (asymptotic
    /// optimality of Karaman & Frazzoli); `None` keeps the paper's fixed radius.
    pub shrinking_radius: Option<f64>,
    /// Shortcut the final path (see [`shortcut_path`]); off for the paper's figures.
    pub shortcut: bool,
    /// Pull the final path taut after shortcutting (see [`tighten_path`]); off for the
    /// paper's figures.
    pub tighten: bool,
    /// When the step toward a sample is blocked, keep its reachable part (the longest valid
    /// prefix, found by bisection) instead of discarding the sample. The paper discards it;
    /// with a finite sample set (corners) that freezes the tree behind long walls
    /// (docs/decisions.md, "Practical profile").
    pub extend_to_reachable: bool,
    /// Keep the tree's edges in [`Solution::tree`] (for pictures).
    pub record_tree: bool,
}

impl Default for RrtStarConfig {
    fn default() -> Self {
        Self::paper()
    }
}

impl RrtStarConfig {
    /// The paper's settings (§4.1): `η = 5`, `r_near = 7`, `N_iter = 1000`, no early stop.
    pub fn paper() -> Self {
        Self {
            step: 5.0,
            radius: 7.0,
            max_iterations: 1000,
            time_limit: None,
            early_stop: None,
            stop_at_first_solution: false,
            goal_bias: 0.05,
            shrinking_radius: None,
            shortcut: false,
            tighten: false,
            extend_to_reachable: false,
            record_tree: false,
        }
    }

    /// [`paper`](Self::paper) plus the early stop of Convex-Neural RRT* ([`EarlyStop::PAPER`]).
    pub fn paper_convex_neural() -> Self {
        Self {
            early_stop: Some(EarlyStop::PAPER),
            ..Self::paper()
        }
    }

    /// Every setting checked; the first bad one is the error.
    pub fn validate(&self) -> Result<(), ConfigError> {
        for (name, value) in [("step", self.step), ("radius", self.radius)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(ConfigError::Positive { name, value });
            }
        }
        if self.max_iterations == 0 {
            return Err(ConfigError::Zero {
                name: "max_iterations",
            });
        }
        if let Some(e) = self.early_stop {
            if e.window == 0 {
                return Err(ConfigError::Zero {
                    name: "early_stop.window",
                });
            }
            if !(e.epsilon.is_finite() && e.epsilon >= 0.0) {
                return Err(ConfigError::Epsilon(e.epsilon));
            }
        }
        if !(0.0..=1.0).contains(&self.goal_bias) {
            return Err(ConfigError::Probability {
                name: "goal_bias",
                value: self.goal_bias,
            });
        }
        if let Some(gamma) = self.shrinking_radius
            && !(gamma.is_finite() && gamma > 0.0)
        {
            return Err(ConfigError::Positive {
                name: "shrinking_radius",
                value: gamma,
            });
        }
        Ok(())
    }
}

/// What a progress callback sees after each iteration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Progress {
    /// Iterations completed.
    pub iteration: usize,
    /// Nodes in the tree.
    pub nodes: usize,
    /// Best cost so far.
    pub best_cost: Option<f64>,
    /// Time since the query started.
    pub elapsed: Duration,
}

/// A progress callback's answer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Control {
    /// Keep planning.
    Continue,
    /// Stop now and return the best path so far.
    Stop,
}

/// The RRT* planner: a validated [`RrtStarConfig`]. Plain data: share it across threads.
///
/// ```
/// use cnrrt_core::{Bounds, Point, Problem, RrtStar, RrtStarConfig, Uniform, Validity};
/// /// A 100×100 square with a wall at 45 ≤ x ≤ 55 for y < 80.
/// struct Wall;
/// impl Validity for Wall {
///     fn is_valid_point(&self, p: &Point) -> bool {
///         (0.0..100.0).contains(&p.x) && (0.0..100.0).contains(&p.y)
///             && !((45.0..=55.0).contains(&p.x) && p.y < 80.0)
///     }
///     fn is_valid_segment(&self, a: &Point, b: &Point) -> bool {
///         (0..=64).all(|i| self.is_valid_point(&(a + (b - a) * (i as f64 / 64.0))))
///     }
/// }
/// let bounds = Bounds::new(Point::new(0.0, 0.0), Point::new(100.0, 100.0)).unwrap();
/// let problem = Problem::new(Point::new(10.0, 10.0), Point::new(90.0, 10.0), bounds).unwrap();
/// let config = RrtStarConfig { max_iterations: 3000, ..RrtStarConfig::paper() };
/// let planner = RrtStar::new(config).unwrap();
/// let solution = planner.plan(&problem, &Wall, &Uniform, 42).unwrap();
/// assert!(solution.is_success());
/// assert_eq!(solution.path.first(), Some(&problem.start));
/// assert_eq!(solution.path.last(), Some(&problem.goal));
/// assert!(solution.length > 2.0 * 70.0_f64.hypot(35.0)); // around the wall's end
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct RrtStar {
    config: RrtStarConfig,
}

const NO_NODE: u32 = u32::MAX;

/// The search tree: positions, costs, parents and an intrusive child list (so a cost change
/// reaches every descendant without allocating per node), plus the spatial index.
struct Tree {
    points: Vec<Point>,
    cost: Vec<f64>,
    parent: Vec<u32>,
    first_child: Vec<u32>,
    next_sibling: Vec<u32>,
    index: NodeIndex,
}

impl Tree {
    fn new(root: Point, index: NodeIndex, capacity: usize) -> Self {
        let mut t = Self {
            points: Vec::with_capacity(capacity),
            cost: Vec::with_capacity(capacity),
            parent: Vec::with_capacity(capacity),
            first_child: Vec::with_capacity(capacity),
            next_sibling: Vec::with_capacity(capacity),
            index,
        };
        t.push(root, NO_NODE, 0.0);
        t
    }

    fn len(&self) -> usize {
        self.points.len()
    }

    fn push(&mut self, p: Point, parent: u32, cost: f64) -> u32 {
        let id = self.points.len() as u32;
        self.points.push(p);
        self.cost.push(cost);
        self.parent.push(parent);
        self.first_child.push(NO_NODE);
        self.next_sibling.push(NO_NODE);
        if parent != NO_NODE {
            self.next_sibling[id as usize] = self.first_child[parent as usize];
            self.first_child[parent as usize] = id;
        }
        self.index.insert(id, &p);
        id
    }

    fn nearest(&self, p: &Point) -> u32 {
        self.index.nearest(p).unwrap_or(0)
    }

    /// Ids within `r` of `p`, in ascending id order.
    fn near(&self, p: &Point, r: f64, out: &mut Vec<u32>) {
        self.index.near(p, r, out);
    }

    /// Moves `node` under `new_parent` with cost `new_cost`, and shifts every descendant's
    /// cost by the same amount.
    fn reparent(&mut self, node: u32, new_parent: u32, new_cost: f64, stack: &mut Vec<u32>) {
        let n = node as usize;
        let old = self.parent[n];
        // Unlink from the old parent's child list.
        let mut link = self.first_child[old as usize];
        if link == node {
            self.first_child[old as usize] = self.next_sibling[n];
        } else {
            while link != NO_NODE {
                let next = self.next_sibling[link as usize];
                if next == node {
                    self.next_sibling[link as usize] = self.next_sibling[n];
                    break;
                }
                link = next;
            }
        }
        self.parent[n] = new_parent;
        self.next_sibling[n] = self.first_child[new_parent as usize];
        self.first_child[new_parent as usize] = node;
        let delta = new_cost - self.cost[n];
        self.cost[n] = new_cost;
        stack.clear();
        let mut child = self.first_child[n];
        while child != NO_NODE {
            stack.push(child);
            child = self.next_sibling[child as usize];
        }
        while let Some(c) = stack.pop() {
            self.cost[c as usize] += delta;
            let mut child = self.first_child[c as usize];
            while child != NO_NODE {
                stack.push(child);
                child = self.next_sibling[child as usize];
            }
        }
    }

    /// Root-to-`node` positions.
    fn path_to(&self, node: u32) -> Vec<Point> {
        let mut path = Vec::new();
        let mut n = node;
        while n != NO_NODE {
            path.push(self.points[n as usize]);
            n = self.parent[n as usize];
        }
        path.reverse();
        path
    }

    fn edges(&self) -> Vec<[Point; 2]> {
        (1..self.len())
            .map(|i| [self.points[self.parent[i] as usize], self.points[i]])
            .collect()
    }
}

/// A cost improvement smaller than this (relative) is not an improvement: it keeps rounding
/// from rewiring a node under its own descendant.
const IMPROVEMENT: f64 = 1e-9;

impl RrtStar {
    /// A planner with `config`, checked.
    pub fn new(config: RrtStarConfig) -> Result<Self, ConfigError> {
        config.validate()?;
        Ok(Self { config })
    }

    /// The settings.
    pub fn config(&self) -> &RrtStarConfig {
        &self.config
    }

    /// Plans from `problem.start` to `problem.goal` with the stream of `seed`. An unreachable
    /// goal is a successful call returning [`Solution::no_path`] after the iteration budget; a
    /// start or goal that is not valid is an error.
    pub fn plan<V, S>(
        &self,
        problem: &Problem,
        validity: &V,
        sampler: &S,
        seed: u64,
    ) -> Result<Solution, ConfigError>
    where
        V: Validity + ?Sized,
        S: Sampler + ?Sized,
    {
        self.plan_with(
            problem,
            validity,
            sampler,
            &mut SeededRng::new(seed),
            |_| Control::Continue,
        )
    }

    /// [`plan`](Self::plan) with a caller's random stream and a progress callback, called
    /// after every iteration; [`Control::Stop`] ends the run with the best path so far.
    ///
    /// ```
    /// use cnrrt_core::{Bounds, Control, Point, Problem, RrtStar, RrtStarConfig, SeededRng, StopReason, Uniform, Validity};
    /// # struct Open;
    /// # impl Validity for Open {
    /// #     fn is_valid_point(&self, _: &Point) -> bool { true }
    /// #     fn is_valid_segment(&self, _: &Point, _: &Point) -> bool { true }
    /// # }
    /// let bounds = Bounds::new(Point::new(0.0, 0.0), Point::new(50.0, 50.0)).unwrap();
    /// let problem = Problem::new(Point::new(1.0, 1.0), Point::new(45.0, 45.0), bounds).unwrap();
    /// let planner = RrtStar::new(RrtStarConfig::paper()).unwrap();
    /// let s = planner
    ///     .plan_with(&problem, &Open, &Uniform, &mut SeededRng::new(1), |p| {
    ///         if p.iteration >= 10 { Control::Stop } else { Control::Continue }
    ///     })
    ///     .unwrap();
    /// assert_eq!((s.iterations, s.stop_reason), (10, StopReason::Callback));
    /// ```
    pub fn plan_with<V, S, F>(
        &self,
        problem: &Problem,
        validity: &V,
        sampler: &S,
        rng: &mut SeededRng,
        mut on_progress: F,
    ) -> Result<Solution, ConfigError>
    where
        V: Validity + ?Sized,
        S: Sampler + ?Sized,
        F: FnMut(&Progress) -> Control,
    {
        let started = Instant::now();
        let cfg = &self.config;
        let (start, goal) = (problem.start, problem.goal);
        problem.check_valid(validity)?;
        if start == goal {
            let mut s = Solution::from_path(vec![start, goal], 0, started.elapsed());
            s.first_solution_iteration = Some(0);
            return Ok(s.with_stop_reason(StopReason::FirstSolution));
        }

        let capacity = cfg.max_iterations.min(1 << 20) + 1;
        let index = NodeIndex::new(&problem.bounds, cfg.radius, capacity);
        let mut tree = Tree::new(start, index, capacity);
        let mut goal_parents: Vec<u32> = Vec::new();
        if nalgebra::distance(&start, &goal) <= cfg.radius
            && validity.is_valid_segment(&start, &goal)
        {
            goal_parents.push(0);
        }
        let best_of = |tree: &Tree, parents: &[u32]| -> Option<(f64, u32)> {
            parents
                .iter()
                .map(|&n| {
                    (
                        tree.cost[n as usize] + nalgebra::distance(&tree.points[n as usize], &goal),
                        n,
                    )
                })
                .min_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)))
        };
        let mut best = best_of(&tree, &goal_parents);
        let mut first_solution = best.map(|_| 0);
        let mut trace: Vec<f64> = Vec::with_capacity(cfg.max_iterations.min(1 << 20));
        let mut scratch = Scratch::default();
        let dyn_validity: &dyn Validity = &DynValidity(validity);
        let mut stop = StopReason::MaxIterations;

        // Solved before the first iteration (the start sees the goal within r_near).
        let iterations_to_run = if cfg.stop_at_first_solution && best.is_some() {
            stop = StopReason::FirstSolution;
            0
        } else {
            cfg.max_iterations
        };
        for k in 0..iterations_to_run {
            if let Some(limit) = cfg.time_limit
                && started.elapsed() >= limit
            {
                stop = StopReason::TimeLimit;
                break;
            }
            let ctx = SampleContext {
                problem,
                validity: dyn_validity,
                iteration: k,
                best_cost: best.map(|b| b.0),
            };
            let target = if cfg.goal_bias > 0.0 && rng.chance(cfg.goal_bias) {
                goal
            } else {
                sampler.sample(&ctx, rng)
            };
            if target.x.is_finite() && target.y.is_finite() {
                self.extend(
                    &mut tree,
                    target,
                    validity,
                    &mut scratch,
                    &mut goal_parents,
                    &goal,
                );
            }
            best = best_of(&tree, &goal_parents);
            let cost = best.map_or(f64::INFINITY, |b| b.0);
            trace.push(cost);
            if best.is_some() && first_solution.is_none() {
                first_solution = Some(k + 1);
                if cfg.stop_at_first_solution {
                    stop = StopReason::FirstSolution;
                    break;
                }
            }
            if let Some(e) = cfg.early_stop
                && cost.is_finite()
                && k >= e.window
                && (cost - trace[k - e.window]).abs() < e.epsilon
            {
                stop = StopReason::CostPlateau;
                break;
            }
            let progress = Progress {
                iteration: k + 1,
                nodes: tree.len(),
                best_cost: best.map(|b| b.0),
                elapsed: started.elapsed(),
            };
            if on_progress(&progress) == Control::Stop {
                stop = StopReason::Callback;
                break;
            }
        }

        let iterations = trace.len();
        let mut solution = match best {
            Some((_, node)) => {
                let mut path = tree.path_to(node);
                // A node steered exactly onto the goal is already the path's last point.
                if path.last() != Some(&goal) {
                    path.push(goal);
                }
                let raw_length = crate::path_length(&path);
                if cfg.shortcut {
                    path = shortcut_path(&path, validity);
                }
                if cfg.tighten {
                    path = tighten_path(&path, validity, TIGHTEN_ROUNDS);
                }
                let mut s = Solution::from_path(path, iterations, Duration::ZERO);
                if cfg.shortcut || cfg.tighten {
                    s.unshortened_length = Some(raw_length);
                }
                s
            }
            None => Solution::no_path(iterations, Duration::ZERO),
        };
        solution.first_solution_iteration = first_solution;
        solution.cost_trace = trace;
        solution.stop_reason = stop;
        if cfg.record_tree {
            solution.tree = tree.edges();
        }
        solution.elapsed = started.elapsed();
        Ok(solution)
    }

    /// One extension toward `target`: steer, choose the cheapest valid parent among the near
    /// nodes, insert, rewire, and try the goal. With [`RrtStarConfig::extend_to_reachable`],
    /// a blocked step is not the end: the sample itself is tried (with the near nodes around
    /// it as parents), then the reachable part of the step.
    #[allow(clippy::too_many_arguments)]
    fn extend<V: Validity + ?Sized>(
        &self,
        tree: &mut Tree,
        target: Point,
        validity: &V,
        scratch: &mut Scratch,
        goal_parents: &mut Vec<u32>,
        goal: &Point,
    ) -> Option<Point> {
        let cfg = &self.config;
        let nearest = tree.nearest(&target);
        let from = tree.points[nearest as usize];
        let d = nalgebra::distance(&from, &target);
        if d == 0.0 {
            return None; // already in the tree
        }
        let step = if d <= cfg.step {
            target
        } else {
            from + (target - from) * (cfg.step / d)
        };
        let mut insert = |p: Point, with: Option<u32>| {
            self.insert(tree, p, with, validity, scratch, goal_parents, goal)
        };
        if let Some(p) = insert(step, Some(nearest)) {
            return Some(p);
        }
        if !cfg.extend_to_reachable {
            return None;
        }
        if step != target
            && let Some(p) = insert(target, None)
        {
            return Some(p);
        }
        let prefix = reachable_prefix(&from, &step, validity)?;
        insert(prefix, Some(nearest))
    }

    /// Inserts `new` under the cheapest near node that sees it (`also` is a candidate too),
    /// rewires, and records a goal connection; `None` when `new` is invalid, already a node, or
    /// seen by no candidate.
    #[allow(clippy::too_many_arguments)]
    fn insert<V: Validity + ?Sized>(
        &self,
        tree: &mut Tree,
        new: Point,
        also: Option<u32>,
        validity: &V,
        scratch: &mut Scratch,
        goal_parents: &mut Vec<u32>,
        goal: &Point,
    ) -> Option<Point> {
        let cfg = &self.config;
        if also.is_some_and(|n| tree.points[n as usize] == new) || !validity.is_valid_point(&new) {
            return None;
        }
        let radius = match cfg.shrinking_radius {
            Some(gamma) => {
                let n = tree.len() as f64 + 1.0;
                cfg.radius.min(gamma * libm::sqrt(libm::log(n) / n))
            }
            None => cfg.radius,
        };
        let Scratch {
            near,
            candidates,
            stack,
        } = scratch;
        tree.near(&new, radius, near);
        if let Some(n) = also
            && !near.contains(&n)
        {
            near.push(n);
        }
        // Choose parent: cheapest first, the first valid edge wins.
        candidates.clear();
        candidates.extend(near.iter().map(|&n| {
            (
                tree.cost[n as usize] + nalgebra::distance(&tree.points[n as usize], &new),
                n,
            )
        }));
        candidates.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let &(new_cost, parent) = candidates.iter().find(|(_, n)| {
            let p = tree.points[*n as usize];
            p != new && validity.is_valid_segment(&p, &new)
        })?;
        let id = tree.push(new, parent, new_cost);
        // Rewire: near nodes that are cheaper through the new node.
        for &n in near.iter() {
            if n == parent {
                continue;
            }
            let p = tree.points[n as usize];
            let through = new_cost + nalgebra::distance(&new, &p);
            let current = tree.cost[n as usize];
            if through < current - IMPROVEMENT * (1.0 + current)
                && validity.is_valid_segment(&new, &p)
            {
                tree.reparent(n, id, through, stack);
            }
        }
        if nalgebra::distance(&new, goal) <= cfg.radius && validity.is_valid_segment(&new, goal) {
            goal_parents.push(id);
        }
        Some(new)
    }
}

/// The buffers one extension reuses.
#[derive(Default)]
struct Scratch {
    near: Vec<u32>,
    candidates: Vec<(f64, u32)>,
    stack: Vec<u32>,
}

/// Lets a generic `V: ?Sized` be seen as `&dyn Validity` by samplers.
struct DynValidity<'a, V: ?Sized>(&'a V);

impl<V: Validity + ?Sized> Validity for DynValidity<'_, V> {
    fn is_valid_point(&self, p: &Point) -> bool {
        self.0.is_valid_point(p)
    }
    fn is_valid_segment(&self, a: &Point, b: &Point) -> bool {
        self.0.is_valid_segment(a, b)
    }
}

use crate::{Point, path_length, path_smoothness};
use std::time::Duration;

/// Why a planner stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum StopReason {
    /// The iteration budget was spent.
    MaxIterations,
    /// The time limit was reached.
    TimeLimit,
    /// The best cost stopped improving (the paper's early stopping).
    CostPlateau,
    /// A first solution was found and the caller asked to stop there.
    FirstSolution,
    /// The caller's progress callback asked to stop.
    Callback,
    /// An exact search finished: the result is optimal, or there is provably no path.
    SearchComplete,
}

/// What every planner in the workspace returns, found or not.
///
/// A failed query is a `Solution` with an empty `path` (see [`Solution::is_success`]), never
/// an error: errors are for malformed input.
///
/// ```
/// use cnrrt_core::{Point, Solution};
/// use std::time::Duration;
/// let s = Solution::from_path(vec![Point::new(0.0, 0.0), Point::new(3.0, 4.0)], 10, Duration::ZERO);
/// assert!(s.is_success());
/// assert_eq!(s.length, 5.0);
/// assert_eq!(s.smoothness, 0.0);
/// let none = Solution::no_path(10, Duration::ZERO);
/// assert!(!none.is_success());
/// assert!(none.length.is_infinite());
/// ```
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[non_exhaustive]
pub struct Solution {
    /// The path from start to goal, both included exactly; empty when no path was found.
    pub path: Vec<Point>,
    /// [`path_length`] of `path`; `f64::INFINITY` when no path was found.
    pub length: f64,
    /// [`path_smoothness`] of `path`; `f64::INFINITY` when no path was found.
    pub smoothness: f64,
    /// Iterations run (for search-based planners: nodes expanded).
    pub iterations: usize,
    /// Wall-clock time of the query (for the learned planners, model inference included).
    pub elapsed: Duration,
    /// The part of `elapsed` spent predicting the guidance regions, for planners that ran a
    /// model; `None` otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inference: Option<Duration>,
    /// The iteration at which the first solution appeared, if any.
    pub first_solution_iteration: Option<usize>,
    /// Best cost after each iteration (`f64::INFINITY` before the first solution). Empty for
    /// planners that have no notion of iterations improving a cost.
    pub cost_trace: Vec<f64>,
    /// Why the planner stopped.
    pub stop_reason: StopReason,
    /// The length before shortcutting, when the planner shortcut the path.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub unshortened_length: Option<f64>,
    /// The search tree's edges, when the planner was asked to keep them (for pictures).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub tree: Vec<[Point; 2]>,
}

impl Solution {
    /// A solution made of `path`, with its length and smoothness computed from it.
    /// An empty `path` gives the same as [`Solution::no_path`].
    pub fn from_path(path: Vec<Point>, iterations: usize, elapsed: Duration) -> Self {
        if path.is_empty() {
            return Self::no_path(iterations, elapsed);
        }
        Self {
            length: path_length(&path),
            smoothness: path_smoothness(&path),
            path,
            iterations,
            elapsed,
            inference: None,
            first_solution_iteration: None,
            cost_trace: Vec::new(),
            stop_reason: StopReason::MaxIterations,
            unshortened_length: None,
            tree: Vec::new(),
        }
    }

    /// The result of a query that found no path.
    pub fn no_path(iterations: usize, elapsed: Duration) -> Self {
        Self {
            path: Vec::new(),
            length: f64::INFINITY,
            smoothness: f64::INFINITY,
            iterations,
            elapsed,
            inference: None,
            first_solution_iteration: None,
            cost_trace: Vec::new(),
            stop_reason: StopReason::MaxIterations,
            unshortened_length: None,
            tree: Vec::new(),
        }
    }

    /// Whether a path was found.
    pub fn is_success(&self) -> bool {
        !self.path.is_empty()
    }

    /// Sets [`Solution::stop_reason`], for planners building a solution.
    pub fn with_stop_reason(mut self, reason: StopReason) -> Self {
        self.stop_reason = reason;
        self
    }
}

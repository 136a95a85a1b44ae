//! What a plan and an LTA* labelling return to Python.
use crate::convert;
use cnrrt::core::{Point, Solution, StopReason};
use cnrrt::grid::Mask;
use numpy::{PyArray2, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::PyDict;

/// One plan's answer (``Map.plan``, ``cnrrt.plan``).
///
/// ``path`` is an ``(N, 2)`` float64 array of ``x, y`` rows (x along the columns, y along
/// the rows, docs/conventions.md), from the start to the goal exactly; it is empty, and
/// ``length`` and ``smoothness`` are ``inf``, when the planner found no path (an
/// unreachable goal is a result, not an error). ``time`` is the query's wall-clock seconds
/// in Rust, model inference included; ``inference_time`` is the model's part (``None``
/// without a model).
#[pyclass(module = "cnrrt", frozen)]
pub struct PlanResult {
    /// The planner's name, e.g. ``"convex-neural-rrt-star"``.
    #[pyo3(get)]
    planner: &'static str,
    /// ``"paper"`` or ``"practical"``.
    #[pyo3(get)]
    profile: &'static str,
    /// The seed of the random stream (the same seed gives the same path).
    #[pyo3(get)]
    seed: u64,
    /// The safety margin of the map, in cells.
    #[pyo3(get)]
    margin: f64,
    /// The start as ``(x, y)``.
    #[pyo3(get)]
    start: (f64, f64),
    /// The goal as ``(x, y)``.
    #[pyo3(get)]
    goal: (f64, f64),
    /// Whether a valid path was found.
    #[pyo3(get)]
    success: bool,
    /// The path's points; the ``path`` array is made from them on first access, so a call
    /// whose caller reads only ``success`` or ``length`` makes no NumPy array.
    points: Vec<Point>,
    path: PyOnceLock<Py<PyArray2<f64>>>,
    /// The path's length in cells (``inf`` without a path).
    #[pyo3(get)]
    length: f64,
    /// The sum of the heading changes in radians (``inf`` without a path).
    #[pyo3(get)]
    smoothness: f64,
    /// RRT* iterations run (LTA*: nodes expanded).
    #[pyo3(get)]
    iterations: usize,
    /// Seconds the query took in Rust, inference included.
    #[pyo3(get)]
    time: f64,
    /// Seconds the whole Rust call took: ``time`` plus the query check, the options, the
    /// model lookup and freeing what the result does not keep (the prediction). What a
    /// call costs beyond it is Python's: converting arguments and building the result.
    #[pyo3(get)]
    call_time: f64,
    /// Seconds of model inference, or ``None`` when no model ran.
    #[pyo3(get)]
    inference_time: Option<f64>,
    /// Why the planner stopped: ``"max-iterations"``, ``"cost-plateau"``,
    /// ``"search-complete"`` (LTA*), …
    #[pyo3(get)]
    stop_reason: String,
    /// LTA*: the corners did not join start and goal and the path follows the grid.
    #[pyo3(get)]
    grid_fallback: bool,
    mask: Option<Mask>,
}

/// The kebab-case name of a stop reason, as the library's serde names it.
fn stop_reason(reason: StopReason) -> String {
    match reason {
        StopReason::MaxIterations => "max-iterations".into(),
        StopReason::TimeLimit => "time-limit".into(),
        StopReason::CostPlateau => "cost-plateau".into(),
        StopReason::FirstSolution => "first-solution".into(),
        StopReason::Callback => "callback".into(),
        StopReason::SearchComplete => "search-complete".into(),
        other => format!("{other:?}"),
    }
}

fn xy(p: &Point) -> (f64, f64) {
    (p.x, p.y)
}

impl PlanResult {
    /// The result of `plan`: plain Rust data (the path array is made when read), so it can
    /// be built while detached.
    pub(crate) fn new(
        plan: cnrrt::Plan,
        call_time: std::time::Duration,
        margin: f64,
        profile: cnrrt::Profile,
        seed: u64,
    ) -> Self {
        let s: Solution = plan.solution;
        Self {
            planner: plan.planner.name(),
            profile: profile.name(),
            seed,
            margin,
            start: xy(&plan.problem.start),
            goal: xy(&plan.problem.goal),
            success: s.is_success(),
            points: s.path,
            path: PyOnceLock::new(),
            length: s.length,
            smoothness: s.smoothness,
            iterations: s.iterations,
            time: s.elapsed.as_secs_f64(),
            call_time: call_time.as_secs_f64(),
            inference_time: s.inference.map(|d| d.as_secs_f64()),
            stop_reason: stop_reason(s.stop_reason),
            grid_fallback: plan.grid_fallback,
            mask: plan.mask,
        }
    }

    /// The path array, made on the first call and kept (``r.path is r.path``).
    fn path_array(&self, py: Python<'_>) -> PyResult<&Py<PyArray2<f64>>> {
        self.path
            .get_or_try_init(py, || convert::points(py, &self.points).map(Bound::unbind))
    }
}

#[pymethods]
impl PlanResult {
    /// The path, ``(N, 2)`` float64, ``x, y`` per row (made on the first read and kept: a
    /// caller that reads only ``success`` or ``length`` pays for no array).
    #[getter]
    fn path<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        Ok(self.path_array(py)?.bind(py).clone())
    }

    /// The region the learned planner followed, ``(H, W)`` bool (the predicted or given
    /// path region for Neural and Neural Informed RRT*, the waypoint region widened by the
    /// corner radius for Convex-Neural RRT*), or ``None`` for the other planners.
    #[getter]
    fn region<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyArray2<bool>>>> {
        self.mask
            .as_ref()
            .map(|m| convert::mask_array(py, m))
            .transpose()
    }

    /// The fields of ``cnrrt plan --json`` (docs/conventions.md, "The command-line
    /// contract") but ``map``: ``path`` as a list of ``[x, y]``, ``length`` and
    /// ``smoothness`` ``None`` without a path, ``time_s`` and ``inference_s`` in seconds.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        let finite = |v: f64| v.is_finite().then_some(v);
        d.set_item("planner", self.planner)?;
        d.set_item("profile", self.profile)?;
        d.set_item("margin", self.margin)?;
        d.set_item("seed", self.seed)?;
        d.set_item("start", [self.start.0, self.start.1])?;
        d.set_item("goal", [self.goal.0, self.goal.1])?;
        d.set_item("success", self.success)?;
        let path: Vec<[f64; 2]> = self.points.iter().map(|p| [p.x, p.y]).collect();
        d.set_item("path", path)?;
        d.set_item("length", finite(self.length))?;
        d.set_item("smoothness", finite(self.smoothness))?;
        d.set_item("time_s", self.time)?;
        d.set_item("iterations", self.iterations)?;
        d.set_item("inference_s", self.inference_time)?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        let points = self.points.len();
        format!(
            "PlanResult(planner={:?}, success={}, length={:.3}, points={points}, iterations={}, time={:.6})",
            self.planner,
            if self.success { "True" } else { "False" },
            self.length,
            self.iterations,
            self.time
        )
    }
}

/// LTA*'s labels for one query, as ``cnrrt dataset`` writes them (docs/dataset.md): the
/// exact shortest path on the planning grid, its intermediate waypoints, and the two masks
/// (``(H, W)`` uint8, 1 inside) — discs of radius 6 cells around each waypoint, and every
/// cell the path touches widened by 3 cells. Without a path the masks are all 0 and
/// ``success`` is ``False``.
#[pyclass(module = "cnrrt", frozen)]
pub struct Labels {
    /// Whether start and goal are joined.
    #[pyo3(get)]
    success: bool,
    /// The optimal path, ``(N, 2)`` float64 ``x, y`` rows.
    #[pyo3(get)]
    path: Py<PyArray2<f64>>,
    /// Its length in cells (``inf`` without a path).
    #[pyo3(get)]
    length: f64,
    /// The intermediate waypoints (start and goal excluded), ``(K, 2)`` float64.
    #[pyo3(get)]
    waypoints: Py<PyArray2<f64>>,
    /// The waypoint-region mask, ``(H, W)`` uint8 (Convex-Neural RRT*'s label).
    #[pyo3(get)]
    waypoint_mask: Py<PyArray2<u8>>,
    /// The path-region mask, ``(H, W)`` uint8 (Neural and Neural Informed RRT*'s label).
    #[pyo3(get)]
    path_mask: Py<PyArray2<u8>>,
    /// The path follows the grid because the corners did not join start and goal.
    #[pyo3(get)]
    grid_fallback: bool,
    /// Seconds of the LTA* search in Rust (the masks excluded).
    #[pyo3(get)]
    time: f64,
}

/// Labels computed detached, turned into arrays once attached again.
pub(crate) struct RawLabels {
    pub solution: Solution,
    pub waypoints: Vec<Point>,
    pub waypoint_mask: Vec<u8>,
    pub path_mask: Vec<u8>,
    pub width: usize,
    pub grid_fallback: bool,
}

impl Labels {
    pub(crate) fn new(py: Python<'_>, raw: RawLabels) -> PyResult<Self> {
        Ok(Self {
            success: raw.solution.is_success(),
            path: convert::points(py, &raw.solution.path)?.unbind(),
            length: raw.solution.length,
            waypoints: convert::points(py, &raw.waypoints)?.unbind(),
            waypoint_mask: convert::rows(py, raw.waypoint_mask, raw.width)?.unbind(),
            path_mask: convert::rows(py, raw.path_mask, raw.width)?.unbind(),
            grid_fallback: raw.grid_fallback,
            time: raw.solution.elapsed.as_secs_f64(),
        })
    }
}

#[pymethods]
impl Labels {
    fn __repr__(&self, py: Python<'_>) -> String {
        let waypoints = self.waypoints.bind(py).shape()[0];
        format!(
            "Labels(success={}, length={:.3}, waypoints={waypoints})",
            if self.success { "True" } else { "False" },
            self.length
        )
    }
}

//! The prepared map (`cnrrt.Map`) and the module's one-call functions.
use crate::convert;
use crate::errors::{OrRaise, ToPyErr, type_error};
use crate::options::{Args, GuidanceArgs, Settings};
use crate::results::{Labels, PlanResult, RawLabels};
use cnrrt::grid::OccupancyGrid;
use cnrrt::{Guidance, PlanError, Preparation, PreparedMap, Query};
use numpy::{PyArray1, PyArray2, PyArray3, PyArrayMethods};
use pyo3::prelude::*;
use std::path::PathBuf;
use std::time::Instant;

/// A map prepared for planning: the raw grid, the planning grid (the raw grid inflated by
/// ``margin`` cells), its convex corners and LTA*'s structures, built once. Plan as many
/// queries on it as you like, from as many threads as you like: planning releases the GIL.
///
/// ``map`` is a file path (``.png``, ``.pgm``, ``.yaml`` of ROS map_server, Moving AI
/// ``.map``; docs/conventions.md) or a 2-D NumPy array, rows by columns, of dtype bool or an
/// integer type where true or non-zero means occupied, or another ``Map`` (its raw grid,
/// prepared again with this margin). ``margin`` is the safety margin ``r_c`` in cells (a
/// finite number >= 0). ``preparation`` is ``"full"`` (the default: LTA*'s corner
/// visibility graph and landmark heuristic too, worth it from a few dozen queries on) or
/// ``"light"`` (inflation and corners only; LTA* runs its one-shot search, with the same
/// answers).
///
/// Raises ``MapError`` for a file that cannot be read or an unusable array, ``PlanError``
/// for a bad margin, ``TypeError`` for anything else.
#[pyclass(module = "cnrrt", frozen)]
pub struct Map {
    inner: PreparedMap,
}

/// The raw grid of a map argument: a `Map`'s, a file's or an array's.
fn raw_grid(py: Python<'_>, map: &Bound<'_, PyAny>) -> PyResult<OccupancyGrid> {
    if let Ok(prepared) = map.cast::<Map>() {
        return Ok(prepared.get().inner.raw().clone());
    }
    convert::grid(py, convert::source(map, "map")?)
}

/// Prepares `raw` with the interpreter detached (inflation and corners take milliseconds
/// on large maps, LTA*'s full preparation up to seconds).
fn prepare_grid(
    py: Python<'_>,
    raw: OccupancyGrid,
    margin: f64,
    preparation: Preparation,
) -> PyResult<Map> {
    let inner = py
        .detach(move || PreparedMap::with_preparation(raw, margin, preparation))
        .or_raise()?;
    Ok(Map { inner })
}

/// A preparation by its Python name.
fn preparation(name: &str) -> PyResult<Preparation> {
    match name {
        "full" => Ok(Preparation::Full),
        "light" => Ok(Preparation::Light),
        other => Err(crate::errors::plan_error(format!(
            "unknown preparation '{other}'; expected 'full' (many queries) or 'light' (a few)"
        ))),
    }
}

/// A query from two Python pairs.
fn query(start: &Bound<'_, PyAny>, goal: &Bound<'_, PyAny>) -> PyResult<Query> {
    Ok(Query::from_xy(
        convert::xy(start, "start")?,
        convert::xy(goal, "goal")?,
    ))
}

/// One query's result, with the whole Rust call's time (query check, options, model lookup,
/// the plan, freeing the prediction) as its `call_time`, made without the interpreter.
fn plan_detached(
    map: &PreparedMap,
    query: &Query,
    settings: &Settings,
    guidance: &GuidanceArgs,
) -> Result<PlanResult, PlanError> {
    let started = Instant::now();
    let problem = map.problem(query)?;
    let options = settings.options(Some((&problem, map.planning())));
    let planner = settings.planner;
    let mut plan = if let Some(mask) = &guidance.mask {
        map.plan(planner, query, Guidance::Mask(mask), &options)?
    } else if planner.region().is_none() {
        map.plan(planner, query, Guidance::None, &options)?
    } else {
        let predictor = guidance.model.predictor(guidance.frame)?;
        map.plan(planner, query, Guidance::Model(&predictor), &options)?
    };
    // Freed here, without the GIL: the result keeps the path and the region only. A
    // practical plan's cost trace holds one number per iteration (up to 256 KB on a large map).
    plan.prediction = None;
    plan.partition = None;
    plan.config = None;
    plan.solution.cost_trace = Vec::new();
    plan.solution.tree = Vec::new();
    let call_time = started.elapsed();
    Ok(PlanResult::new(
        plan,
        call_time,
        map.margin(),
        settings.profile,
        settings.seed,
    ))
}

/// The queries of `plan_many`: an iterable of `(start, goal)` pairs.
fn queries(value: &Bound<'_, PyAny>) -> PyResult<Vec<Query>> {
    let mut out = Vec::new();
    let items = value.try_iter().map_err(|_| {
        type_error(format!(
            "queries must be an iterable of (start, goal) pairs; got {}",
            convert::type_name(value)
        ))
    })?;
    for (i, item) in items.enumerate() {
        let item = item?;
        // By length and index, so tuples, lists and rows of an (N, 2, 2) array all work.
        if item.len().ok() != Some(2) {
            return Err(type_error(format!(
                "query {i} must be a (start, goal) pair of (x, y) points; got {}",
                convert::type_name(&item)
            )));
        }
        let (start, goal) = (item.get_item(0)?, item.get_item(1)?);
        out.push(query(&start, &goal).map_err(|e| prefix_error(item.py(), e, i))?);
    }
    Ok(out)
}

/// `error` with "query i: " before its message, of the same exception type.
fn prefix_error(py: Python<'_>, error: PyErr, index: usize) -> PyErr {
    let message = format!("query {index}: {}", error.value(py));
    let kind = error.get_type(py);
    match kind.call1((message,)) {
        Ok(raised) => PyErr::from_value(raised),
        Err(_) => error,
    }
}

impl Map {
    /// Plans `query` with the interpreter detached.
    fn plan_query(
        &self,
        py: Python<'_>,
        query: Query,
        settings: &Settings,
        guidance: &GuidanceArgs,
    ) -> PyResult<PlanResult> {
        let map = &self.inner;
        py.detach(|| plan_detached(map, &query, settings, guidance))
            .or_raise()
    }

    /// LTA*'s labels for `query`, with the interpreter detached.
    fn labels(&self, py: Python<'_>, query: Query) -> PyResult<Labels> {
        let map = &self.inner;
        let raw = py
            .detach(|| -> Result<RawLabels, PlanError> {
                let problem = map.problem(&query)?;
                let found = map.lta().search(&problem)?;
                let grid = map.planning();
                Ok(RawLabels {
                    waypoint_mask: cnrrt_dataset::waypoint_mask(grid, found.waypoints()),
                    path_mask: cnrrt_dataset::path_mask(grid, &found.solution.path),
                    waypoints: found.waypoints().to_vec(),
                    width: grid.width(),
                    grid_fallback: found.grid_fallback,
                    solution: found.solution,
                })
            })
            .or_raise()?;
        Labels::new(py, raw)
    }

    /// The dataset's input encoding of `query`, `(3, H, W)` float32, `(4, H, W)` with the
    /// walk channel, `(5, H, W)` with the octile walk channel too.
    fn encoding<'py>(
        &self,
        py: Python<'py>,
        query: Query,
        walk: bool,
        octile: bool,
    ) -> PyResult<Bound<'py, PyArray3<f32>>> {
        let map = &self.inner;
        let (encode, channels): (fn(&_, &_, &_) -> Vec<f32>, usize) = if octile {
            (
                cnrrt_dataset::encode_input_with_octile_walk,
                cnrrt_dataset::OCTILE_WALK_CHANNELS,
            )
        } else if walk {
            (
                cnrrt_dataset::encode_input_with_walk,
                cnrrt_dataset::WALK_CHANNELS,
            )
        } else {
            (cnrrt_dataset::encode_input, cnrrt_dataset::CHANNELS)
        };
        let x = py
            .detach(|| -> Result<Vec<f32>, PlanError> {
                let problem = map.problem(&query)?;
                Ok(encode(map.planning(), &problem.start, &problem.goal))
            })
            .or_raise()?;
        let grid = map.planning();
        PyArray1::from_vec(py, x).reshape([channels, grid.height(), grid.width()])
    }
}

#[pymethods]
impl Map {
    #[new]
    #[pyo3(signature = (map, margin = cnrrt::grid::DEFAULT_MARGIN, *, preparation = "full"))]
    fn new(
        py: Python<'_>,
        map: &Bound<'_, PyAny>,
        margin: f64,
        preparation: &str,
    ) -> PyResult<Self> {
        let preparation = self::preparation(preparation)?;
        let raw = raw_grid(py, map)?;
        prepare_grid(py, raw, margin, preparation)
    }

    /// Columns of the map.
    #[getter]
    fn width(&self) -> usize {
        self.inner.raw().width()
    }

    /// Rows of the map.
    #[getter]
    fn height(&self) -> usize {
        self.inner.raw().height()
    }

    /// The safety margin ``r_c`` in cells.
    #[getter]
    fn margin(&self) -> f64 {
        self.inner.margin()
    }

    /// Seconds the preparation took (inflation, corners, LTA*'s structures).
    #[getter]
    fn prepare_time(&self) -> f64 {
        self.inner.prepare_time().as_secs_f64()
    }

    /// The map as loaded, ``(height, width)`` bool, ``True`` = occupied (a new array each
    /// time).
    #[getter]
    fn raw<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<bool>>> {
        convert::grid_array(py, self.inner.raw())
    }

    /// The planning grid: the raw map inflated by the margin, ``(height, width)`` bool,
    /// ``True`` = occupied. Every planner checks paths against it.
    #[getter]
    fn planning<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<bool>>> {
        convert::grid_array(py, self.inner.planning())
    }

    /// The convex corners of the planning grid, ``(K, 2)`` int64 ``x, y`` rows (column,
    /// row: a corner's point is its cell centre), in row-major order.
    #[getter]
    fn corners<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<i64>>> {
        let flat: Vec<i64> = self
            .inner
            .corners()
            .iter()
            .flat_map(|c| [c.col as i64, c.row as i64])
            .collect();
        convert::rows(py, flat, 2)
    }

    /// Plans from ``start`` to ``goal`` (each ``(x, y)`` in cells, x along the columns, y
    /// along the rows) with ``planner``, one of ``cnrrt.PLANNERS``, and returns a
    /// ``PlanResult``. The same seed gives the same path.
    ///
    /// Keyword arguments, as ``cnrrt plan``'s flags: ``profile`` (``"practical"`` or
    /// ``"paper"``); ``iterations``, ``step``, ``radius``, ``shortcut`` (RRT*'s budget and
    /// settings over the profile's); ``neural_alpha``, ``alpha_explore``, ``alpha_pred``,
    /// ``rescue_after``, ``rescue_region`` (the learned planners' sampling); ``mask``, the
    /// region for a learned planner (an ``(H, W)`` bool/integer array, non-zero inside, or a
    /// PNG/PGM whose light pixels are inside), used as given; without it a learned planner
    /// runs ``model`` (a ``Model``, a path, or ``None`` for the shipped model, found as the
    /// command finds it) with ``frame`` (``"squash"``, ``"native"``, ``"native:N"``, ``"auto"``, ``"detail"``; see ``Model``).
    ///
    /// An unreachable goal is a result with ``success`` false. A bad query, option, name or
    /// mask raises ``PlanError``; a missing model ``ModelError``. The GIL is released while
    /// planning.
    #[pyo3(signature = (
        start, goal, planner = "convex-neural-rrt-star", seed = 0, *, profile = "practical",
        mask = None, model = None, frame = None, iterations = None, step = None, radius = None,
        shortcut = false, neural_alpha = None, alpha_explore = None, alpha_pred = None,
        rescue_after = None, rescue_region = None
    ))]
    #[allow(clippy::too_many_arguments)]
    fn plan(
        &self,
        py: Python<'_>,
        start: &Bound<'_, PyAny>,
        goal: &Bound<'_, PyAny>,
        planner: &str,
        seed: u64,
        profile: &str,
        mask: Option<&Bound<'_, PyAny>>,
        model: Option<&Bound<'_, PyAny>>,
        frame: Option<&str>,
        iterations: Option<i64>,
        step: Option<f64>,
        radius: Option<f64>,
        shortcut: bool,
        neural_alpha: Option<f64>,
        alpha_explore: Option<f64>,
        alpha_pred: Option<f64>,
        rescue_after: Option<i64>,
        rescue_region: Option<&str>,
    ) -> PyResult<PlanResult> {
        let query = query(start, goal)?;
        let (settings, guidance) = Args {
            planner,
            seed,
            profile,
            iterations,
            step,
            radius,
            shortcut,
            neural_alpha,
            alpha_explore,
            alpha_pred,
            rescue_after,
            rescue_region,
            mask,
            model,
            frame,
        }
        .parse()?;
        self.plan_query(py, query, &settings, &guidance)
    }

    /// Plans many queries in one call: ``queries`` is an iterable of ``(start, goal)`` pairs,
    /// and the rest is as for ``plan``, which each query's result equals (every query is
    /// planned with ``seed``). Returns a list of ``PlanResult`` in the order of ``queries``.
    ///
    /// The loop runs in Rust with the GIL released throughout, so it costs no Python work per
    /// query (the Python analogue of ``cnrrt batch``); ``plan`` from a thread pool is the way to
    /// use both cores. Every query is checked before any is planned: a bad one raises the
    /// error ``plan`` would, its message starting with ``query i:``.
    #[pyo3(signature = (
        queries, planner = "convex-neural-rrt-star", seed = 0, *, profile = "practical",
        mask = None, model = None, frame = None, iterations = None, step = None, radius = None,
        shortcut = false, neural_alpha = None, alpha_explore = None, alpha_pred = None,
        rescue_after = None, rescue_region = None
    ))]
    #[allow(clippy::too_many_arguments)]
    fn plan_many(
        &self,
        py: Python<'_>,
        queries: &Bound<'_, PyAny>,
        planner: &str,
        seed: u64,
        profile: &str,
        mask: Option<&Bound<'_, PyAny>>,
        model: Option<&Bound<'_, PyAny>>,
        frame: Option<&str>,
        iterations: Option<i64>,
        step: Option<f64>,
        radius: Option<f64>,
        shortcut: bool,
        neural_alpha: Option<f64>,
        alpha_explore: Option<f64>,
        alpha_pred: Option<f64>,
        rescue_after: Option<i64>,
        rescue_region: Option<&str>,
    ) -> PyResult<Vec<PlanResult>> {
        let queries = self::queries(queries)?;
        let (settings, guidance) = Args {
            planner,
            seed,
            profile,
            iterations,
            step,
            radius,
            shortcut,
            neural_alpha,
            alpha_explore,
            alpha_pred,
            rescue_after,
            rescue_region,
            mask,
            model,
            frame,
        }
        .parse()?;
        let map = &self.inner;
        let results = py.detach(|| -> Result<Vec<PlanResult>, (usize, PlanError)> {
            for (i, query) in queries.iter().enumerate() {
                map.problem(query).map_err(|e| (i, e))?;
            }
            queries
                .iter()
                .enumerate()
                .map(|(i, query)| {
                    plan_detached(map, query, &settings, &guidance).map_err(|e| (i, e))
                })
                .collect()
        });
        results.map_err(|(i, e)| prefix_error(py, e.to_py(), i))
    }

    /// LTA*'s labels for the query ``start`` → ``goal``, as ``cnrrt dataset`` writes them:
    /// a ``Labels`` with the optimal path, its waypoints and the waypoint and path masks.
    /// Raises ``PlanError`` for a bad query.
    fn lta_star(
        &self,
        py: Python<'_>,
        start: &Bound<'_, PyAny>,
        goal: &Bound<'_, PyAny>,
    ) -> PyResult<Labels> {
        self.labels(py, query(start, goal)?)
    }

    /// The network input for the query, as the dataset and the predictor encode it:
    /// ``(3, H, W)`` float32 — 1 where the planning grid is free, 1 where it is occupied, 1
    /// within 3 cells of the start or the goal. With ``walk=True``, ``(4, H, W)``: channel 3
    /// is the walk channel (docs/dataset.md), what a four-channel model reads and
    /// ``walks.npy`` stores as bytes. With ``octile=True``, ``(5, H, W)``: those four and
    /// channel 4, the octile walk channel (``octile_walks.npy``), what a five-channel model
    /// reads. Raises ``PlanError`` for a bad query.
    #[pyo3(signature = (start, goal, walk = false, *, octile = false))]
    fn encode<'py>(
        &self,
        py: Python<'py>,
        start: &Bound<'_, PyAny>,
        goal: &Bound<'_, PyAny>,
        walk: bool,
        octile: bool,
    ) -> PyResult<Bound<'py, PyArray3<f32>>> {
        self.encoding(py, query(start, goal)?, walk, octile)
    }

    fn __repr__(&self) -> String {
        format!(
            "Map(width={}, height={}, margin={}, corners={})",
            self.width(),
            self.height(),
            self.margin(),
            self.inner.corners().len()
        )
    }
}

/// Reads a map file in any format the library reads (``.png``, ``.pgm``/``.pnm``, ROS
/// map_server ``.yaml``, Moving AI ``.map``) and returns its raw occupancy, ``(height,
/// width)`` bool, ``True`` = occupied. Raises ``MapError`` naming the file.
#[pyfunction]
pub fn load_map<'py>(py: Python<'py>, path: PathBuf) -> PyResult<Bound<'py, PyArray2<bool>>> {
    let grid = convert::grid(py, convert::Source::File(path))?;
    convert::grid_array(py, &grid)
}

/// ``Map(map, margin, preparation=...)``: the map prepared once for many queries.
#[pyfunction]
#[pyo3(signature = (map, margin = cnrrt::grid::DEFAULT_MARGIN, *, preparation = "full"))]
pub fn prepare(
    py: Python<'_>,
    map: &Bound<'_, PyAny>,
    margin: f64,
    preparation: &str,
) -> PyResult<Map> {
    Map::new(py, map, margin, preparation)
}

/// A map argument of the one-call functions: a path or an array, prepared lightly with
/// `margin` (one query: no quadratic LTA* step, as `cnrrt plan`). A `Map` is refused: it has its own margin, so its methods are the way to use it.
fn one_call_map(py: Python<'_>, map: &Bound<'_, PyAny>, margin: f64, call: &str) -> PyResult<Map> {
    if let Ok(prepared) = map.cast::<Map>() {
        return Err(type_error(format!(
            "map is a prepared cnrrt.Map (margin {}); call map.{call}(...) on it instead",
            prepared.get().margin()
        )));
    }
    let raw = convert::grid(py, convert::source(map, "map")?)?;
    prepare_grid(py, raw, margin, Preparation::Light)
}

/// Plans one query on a map given as a file path or a 2-D array (true or non-zero =
/// occupied), prepared with ``margin``: ``Map(map, margin).plan(start, goal, planner, seed,
/// **keywords)``, whose documentation lists the keywords. To plan several queries on one
/// map, prepare it once with ``Map``.
#[pyfunction]
#[pyo3(signature = (
    map, start, goal, planner = "convex-neural-rrt-star", margin = cnrrt::grid::DEFAULT_MARGIN,
    seed = 0, *, profile = "practical", mask = None, model = None, frame = None,
    iterations = None, step = None, radius = None, shortcut = false, neural_alpha = None,
    alpha_explore = None, alpha_pred = None, rescue_after = None, rescue_region = None
))]
#[allow(clippy::too_many_arguments)]
pub fn plan(
    py: Python<'_>,
    map: &Bound<'_, PyAny>,
    start: &Bound<'_, PyAny>,
    goal: &Bound<'_, PyAny>,
    planner: &str,
    margin: f64,
    seed: u64,
    profile: &str,
    mask: Option<&Bound<'_, PyAny>>,
    model: Option<&Bound<'_, PyAny>>,
    frame: Option<&str>,
    iterations: Option<i64>,
    step: Option<f64>,
    radius: Option<f64>,
    shortcut: bool,
    neural_alpha: Option<f64>,
    alpha_explore: Option<f64>,
    alpha_pred: Option<f64>,
    rescue_after: Option<i64>,
    rescue_region: Option<&str>,
) -> PyResult<PlanResult> {
    // Names and options first (cheap), then the map (a file read), then the query.
    let query = query(start, goal)?;
    let (settings, guidance) = Args {
        planner,
        seed,
        profile,
        iterations,
        step,
        radius,
        shortcut,
        neural_alpha,
        alpha_explore,
        alpha_pred,
        rescue_after,
        rescue_region,
        mask,
        model,
        frame,
    }
    .parse()?;
    let prepared = one_call_map(py, map, margin, "plan")?;
    prepared.plan_query(py, query, &settings, &guidance)
}

/// LTA*'s labels (``Labels``) for one query on a map given as a path or an array, prepared
/// with ``margin``: ``Map(map, margin).lta_star(start, goal)``.
#[pyfunction]
#[pyo3(signature = (map, start, goal, margin = cnrrt::grid::DEFAULT_MARGIN))]
pub fn lta_star(
    py: Python<'_>,
    map: &Bound<'_, PyAny>,
    start: &Bound<'_, PyAny>,
    goal: &Bound<'_, PyAny>,
    margin: f64,
) -> PyResult<Labels> {
    let query = query(start, goal)?;
    one_call_map(py, map, margin, "lta_star")?.labels(py, query)
}

/// The dataset's input encoding of one sample, ``(3, H, W)`` float32 (``(4, H, W)`` with
/// ``walk=True``, ``(5, H, W)`` with ``octile=True``), on a map given as a path or an array
/// prepared with ``margin``: ``Map(map, margin).encode(start, goal, walk, octile=octile)``.
#[pyfunction]
#[pyo3(signature = (map, start, goal, margin = cnrrt::grid::DEFAULT_MARGIN, walk = false, *, octile = false))]
pub fn encode<'py>(
    py: Python<'py>,
    map: &Bound<'_, PyAny>,
    start: &Bound<'_, PyAny>,
    goal: &Bound<'_, PyAny>,
    margin: f64,
    walk: bool,
    octile: bool,
) -> PyResult<Bound<'py, PyArray3<f32>>> {
    let query = query(start, goal)?;
    one_call_map(py, map, margin, "encode")?.encoding(py, query, walk, octile)
}

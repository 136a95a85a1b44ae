//! The guidance model: found as the CLI finds it (`cnrrt::models::find_model`), loaded once
//! per file and process, shared by every thread.
use crate::convert::type_name;
use crate::errors::{OrRaise, type_error};
use cnrrt::{FramePolicy, Predictor};
use pyo3::prelude::*;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Models loaded so far, by the path they were found at: a notebook or a training loop that
/// plans many queries pays for loading and optimising a model once.
static LOADED: Mutex<Vec<(PathBuf, Predictor)>> = Mutex::new(Vec::new());

/// The model at `explicit` (or found by the lookup), from the cache or loaded into it.
/// Call it detached: loading takes a moment and other threads go on meanwhile.
fn load(explicit: Option<&Path>) -> Result<Predictor, cnrrt::PlanError> {
    let found = cnrrt::models::find_model(explicit)?;
    // The cache is keyed by the absolute path: a relative one found before a `chdir`
    // would name another file after it.
    let path = std::fs::canonicalize(&found).unwrap_or(found);
    // A thread that panicked while holding the lock cannot have left a half-written entry
    // (entries are pushed whole), so a poisoned cache is still good.
    let mut loaded = LOADED.lock().unwrap_or_else(|e| e.into_inner());
    if let Some((_, p)) = loaded.iter().find(|(p, _)| *p == path) {
        return Ok(p.clone());
    }
    let predictor = Predictor::load(&path)?;
    loaded.push((path, predictor.clone()));
    Ok(predictor)
}

/// A frame policy by name (`squash`, `native`, `native:N`, `auto`, `auto:S`, `auto:S:N`,
/// `detail`, `detail:N`, `detail:N:B:T`) as a
/// `PlanError` when unknown.
pub(crate) fn frame_policy(name: &str) -> PyResult<FramePolicy> {
    name.parse::<FramePolicy>()
        .map_err(crate::errors::plan_error)
}

/// The guidance model of the learned planners (an ONNX file, run by tract).
///
/// ``Model()`` finds the shipped model as the ``cnrrt`` command does: ``$CNRRT_MODEL`` when
/// set, else ``fixtures/models/guidance.onnx`` under the current directory, or in the checkout
/// the package was built from (``pip install ./crates/cnrrt-py`` builds in place, so the
/// repository's shipped model is found from any directory). ``Model(path)`` loads that file. ``frame`` says how a map larger than 224
/// cells a side is shown to the model: ``"squash"`` (the default), ``"native"``,
/// ``"native:N"``, ``"auto"`` (squash up to 512 a side, native up to 1024 above;
/// ``"auto:S"`` squashes up to S), or ``"detail"`` (native up to 1024 where squashing would lose
/// detail the query needs: its shortest walks run in a narrow band, as through a maze, or the
/// obstacles are thin; squashed otherwise; ``"detail:N:B:T"`` up to N a side, a band of B
/// cells, obstacles of T squashed cells).
///
/// A file is loaded once per process; later ``Model`` objects and ``plan`` calls on the same
/// file share it. Raises ``ModelError`` when no model is found or it cannot be loaded.
#[pyclass(module = "cnrrt", frozen)]
pub struct Model {
    pub(crate) predictor: Predictor,
}

#[pymethods]
impl Model {
    #[new]
    #[pyo3(signature = (path = None, frame = None))]
    fn new(py: Python<'_>, path: Option<PathBuf>, frame: Option<&str>) -> PyResult<Self> {
        let frame = frame.map(frame_policy).transpose()?;
        let predictor = py.detach(|| load(path.as_deref())).or_raise()?;
        Ok(Self {
            predictor: match frame {
                Some(f) => predictor.with_frame_policy(f),
                None => predictor,
            },
        })
    }

    /// The file the model was loaded from.
    #[getter]
    fn path(&self) -> &str {
        self.predictor.name()
    }

    /// Seconds it took to load and optimise the model (at its first load in this process).
    #[getter]
    fn load_time(&self) -> f64 {
        self.predictor.load_time().as_secs_f64()
    }

    /// How maps larger than 224 cells a side are framed: ``"squash"``, ``"native:N"`` or
    /// ``"auto:S"`` / ``"auto:S:N"`` or ``"detail"`` / ``"detail:N"`` / ``"detail:N:B:T"``.
    #[getter]
    fn frame(&self) -> String {
        self.predictor.frame_policy().to_string()
    }

    fn __repr__(&self) -> String {
        format!(
            "Model({:?}, frame={:?})",
            self.predictor.name(),
            self.frame()
        )
    }
}

/// The `model` argument of a plan: a `Model`, a path, or `None` (the lookup).
pub(crate) enum ModelArg {
    /// Already loaded.
    Loaded(Predictor),
    /// Load this file, or the one the lookup finds, when a planner needs it.
    Find(Option<PathBuf>),
}

impl ModelArg {
    /// `value` as a model argument.
    pub(crate) fn from_py(value: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        let Some(value) = value.filter(|v| !v.is_none()) else {
            return Ok(ModelArg::Find(None));
        };
        if let Ok(model) = value.cast::<Model>() {
            return Ok(ModelArg::Loaded(model.get().predictor.clone()));
        }
        match value.extract::<PathBuf>() {
            Ok(path) => Ok(ModelArg::Find(Some(path))),
            Err(_) => Err(type_error(format!(
                "model must be a cnrrt.Model, a file path or None; got {}",
                type_name(value)
            ))),
        }
    }

    /// The predictor, loaded if need be (call it detached), with `frame` applied.
    pub(crate) fn predictor(
        &self,
        frame: Option<FramePolicy>,
    ) -> Result<Predictor, cnrrt::PlanError> {
        let predictor = match self {
            ModelArg::Loaded(p) => p.clone(),
            ModelArg::Find(path) => load(path.as_deref())?,
        };
        Ok(match frame {
            Some(f) => predictor.with_frame_policy(f),
            None => predictor,
        })
    }
}

/// The path of the guidance model the learned planners would use: ``path`` itself when
/// given and a file, else the first file of the lookup ``Model()`` describes. Raises
/// ``ModelError`` listing every place looked at when there is none.
#[pyfunction]
#[pyo3(signature = (path = None))]
pub fn find_model(path: Option<PathBuf>) -> PyResult<String> {
    cnrrt::models::find_model(path.as_deref())
        .map(|p| p.display().to_string())
        .or_raise()
}

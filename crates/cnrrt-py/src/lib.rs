//! # cnrrt-py
//!
//! The Python package `cnrrt` (PyO3, built with maturin): maps prepared once, every planner by
//! name, LTA*'s dataset labels and the dataset's input encoding, for code that lives in
//! Python (training loops, notebooks). The Python API is described in `cnrrt.pyi` beside this
//! crate's `Cargo.toml`; the choices are in docs/decisions.md ("The Python package
//! (cnrrt-py)").
//!
//! Every Rust error becomes a Python exception carrying the error's message
//! ([`errors`]); planning and preparation run with the interpreter detached (the GIL
//! released), so a thread pool of queries uses every core.
//!
//! The workspace forbids `unsafe_code`; this crate writes none. PyO3's macros expand to
//! unsafe code of their own, which rustc attributes to the macros' crate, so the lint stays
//! at `forbid` here too.
#![forbid(unsafe_code)]

mod convert;
pub mod errors;
mod map;
mod model;
mod options;
mod results;

use pyo3::prelude::*;

pub use map::Map;
pub use model::Model;
pub use results::{Labels, PlanResult};

/// Convex-Neural RRT*, its baselines and LTA* on 2-D occupancy grids.
///
/// ``Map(map, margin)`` prepares a map (a file path or a 2-D array, true or non-zero =
/// occupied) once; ``Map.plan(start, goal, planner, seed)`` plans with any planner of
/// ``PLANNERS``, ``Map.lta_star`` returns LTA*'s exact path and dataset labels,
/// ``Map.encode`` the network input. ``plan``, ``lta_star`` and ``encode`` do the same in one
/// call. Planning releases the GIL. Errors are ``MapError``, ``PlanError`` and
/// ``ModelError``, all ``CnrrtError`` (a ``ValueError``).
#[pymodule(name = "cnrrt", gil_used = false)]
pub mod cnrrt_module {
    #[pymodule_export]
    use super::errors::{CnrrtError, MapError, ModelError, PlanError};
    #[pymodule_export]
    use super::map::{Map, encode, load_map, lta_star, plan, prepare};
    #[pymodule_export]
    use super::model::{Model, find_model};
    #[pymodule_export]
    use super::results::{Labels, PlanResult};
    use pyo3::prelude::*;

    /// The module's constants: the version, the planner and profile names, the default
    /// margin.
    #[pymodule_init]
    fn init(m: &Bound<'_, PyModule>) -> PyResult<()> {
        m.add("__version__", env!("CARGO_PKG_VERSION"))?;
        let planners: Vec<&str> = cnrrt::PlannerKind::ALL.iter().map(|k| k.name()).collect();
        m.add("PLANNERS", pyo3::types::PyTuple::new(m.py(), planners)?)?;
        let profiles: Vec<&str> = cnrrt::Profile::ALL.iter().map(|p| p.name()).collect();
        m.add("PROFILES", pyo3::types::PyTuple::new(m.py(), profiles)?)?;
        m.add("DEFAULT_MARGIN", cnrrt::grid::DEFAULT_MARGIN)?;
        Ok(())
    }
}

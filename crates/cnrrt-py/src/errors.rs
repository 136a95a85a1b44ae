//! The exceptions of the `cnrrt` module and the one mapping from Rust errors to them.
//!
//! - `CnrrtError(ValueError)`: the base of every error the module raises for bad input.
//! - `MapError(CnrrtError)`: a map or mask that cannot be read (file) or used (array: not
//!   2-D, empty, over `MAX_CELLS` cells).
//! - `PlanError(CnrrtError)`: a query, margin, option or name the planners reject
//!   ([`cnrrt::PlanError`]).
//! - `ModelError(PlanError)`: no guidance model found, or it cannot be loaded or run.
//!
//! The message of each is the Rust error's `Display`, unchanged. Wrong Python types (a map
//! that is neither a path nor an array, a float array) are `TypeError`s.
use pyo3::create_exception;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

create_exception!(
    cnrrt,
    CnrrtError,
    PyValueError,
    "Base of the errors cnrrt raises for bad input; a ValueError. The message is the Rust error's."
);
create_exception!(
    cnrrt,
    MapError,
    CnrrtError,
    "A map or mask that cannot be read (a file) or used (an array that is not 2-D, empty or too large)."
);
create_exception!(
    cnrrt,
    PlanError,
    CnrrtError,
    "A query, margin, option, planner or profile name that the planners reject."
);
create_exception!(
    cnrrt,
    ModelError,
    PlanError,
    "No guidance model was found, or it could not be loaded or run."
);

/// A Rust error of the library as the Python exception of its kind.
pub(crate) trait ToPyErr {
    /// The exception, with the error's message.
    fn to_py(&self) -> PyErr;
}

impl ToPyErr for cnrrt::PlanError {
    fn to_py(&self) -> PyErr {
        let message = self.to_string();
        match self {
            cnrrt::PlanError::ModelNotFound(_) | cnrrt::PlanError::Predict(_) => {
                ModelError::new_err(message)
            }
            _ => PlanError::new_err(message),
        }
    }
}

impl ToPyErr for cnrrt::grid::MapError {
    fn to_py(&self) -> PyErr {
        MapError::new_err(self.to_string())
    }
}

impl ToPyErr for cnrrt::grid::GridError {
    fn to_py(&self) -> PyErr {
        MapError::new_err(self.to_string())
    }
}

impl ToPyErr for cnrrt::core::ConfigError {
    fn to_py(&self) -> PyErr {
        PlanError::new_err(self.to_string())
    }
}

/// `Result::map_err` with [`ToPyErr`].
pub(crate) trait OrRaise<T> {
    /// The value, or the error as its Python exception.
    fn or_raise(self) -> PyResult<T>;
}

impl<T, E: ToPyErr> OrRaise<T> for Result<T, E> {
    fn or_raise(self) -> PyResult<T> {
        self.map_err(|e| e.to_py())
    }
}

/// A `PlanError` with a message of this crate's (for checks Rust's types make impossible
/// to reach the library, like a negative iteration count).
pub(crate) fn plan_error(message: String) -> PyErr {
    PlanError::new_err(message)
}

/// A `TypeError`.
pub(crate) fn type_error(message: String) -> PyErr {
    PyTypeError::new_err(message)
}
